// Recent meshes and folder listings.

#include "mesh_files.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>

#include "arap/atomic_file.h"
#include "arap/volume_mesh.h"

namespace arap::viewer {

namespace fs = std::filesystem;

bool isMeshFile(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".off" || extension == ".obj" || extension == ".ply" || extension == ".stl" ||
         isVolumeMeshPath(path);
}

RecentFiles::RecentFiles(fs::path store) : store_(std::move(store)) {
  if (store_.empty()) return;
  std::ifstream in(store_);
  std::string line;
  std::error_code error;
  while (std::getline(in, line) && files_.size() < kLimit) {
    if (!line.empty() && fs::is_regular_file(line, error)) files_.emplace_back(line);
  }
}

fs::path RecentFiles::defaultStore() {
  const char* config = std::getenv("XDG_CONFIG_HOME");
  if (config && *config) return fs::path(config) / "arap" / "recent_meshes.txt";
  const char* home = std::getenv("HOME");
  if (home && *home) return fs::path(home) / ".config" / "arap" / "recent_meshes.txt";
  return {};
}

std::string RecentFiles::add(const fs::path& mesh) {
  const fs::path absolute = fs::absolute(mesh).lexically_normal();
  files_.erase(std::remove(files_.begin(), files_.end(), absolute), files_.end());
  files_.insert(files_.begin(), absolute);
  if (files_.size() > kLimit) files_.resize(kLimit);
  if (store_.empty()) return "";
  try {
    std::error_code ignored;
    fs::create_directories(store_.parent_path(), ignored);
    std::string text;
    for (const fs::path& file : files_) text += file.string() + "\n";
    writeFileAtomically(store_, [&](std::ostream& out) { out << text; });
    return "";
  } catch (const std::exception& error) {
    return std::string("The list of recent meshes was not saved: ") + error.what();
  }
}

FolderListing listFolder(const fs::path& folder) {
  FolderListing listing;
  std::error_code error;
  listing.folder = fs::absolute(folder.empty() ? fs::path(".") : folder, error).lexically_normal();
  if (!listing.folder.has_filename() && listing.folder.has_parent_path() &&
      listing.folder != listing.folder.root_path()) {
    listing.folder = listing.folder.parent_path();  // "/a/b/" (from "/a/b/.") as "/a/b".
  }
  fs::directory_iterator entries(listing.folder, fs::directory_options::skip_permission_denied, error);
  if (error) {
    listing.error = "Cannot read the folder " + listing.folder.string() + ": " + error.message() + ".";
    return listing;
  }
  for (const fs::directory_entry& entry : entries) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code kind;
    if (entry.is_directory(kind)) {
      listing.folders.push_back(entry.path());
    } else if (isMeshFile(entry.path()) && entry.is_regular_file(kind)) {
      listing.meshes.push_back(entry.path());
    }
  }
  const auto byName = [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); };
  std::sort(listing.folders.begin(), listing.folders.end(), byName);
  std::sort(listing.meshes.begin(), listing.meshes.end(), byName);
  return listing;
}

}  // namespace arap::viewer
