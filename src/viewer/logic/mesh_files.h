#pragma once
/// Finding a mesh to open: the recent files (kept between sessions) and the listing of a folder for the panel's
/// file browser. GL-free so it is unit-tested.

#include <filesystem>
#include <string>
#include <vector>

namespace arap::viewer {

/// True for a name the viewer can open, in any case: a surface (.off, .obj, .ply, .stl) or a volume of tetrahedra
/// (.mesh, .msh, .node, .ele).
bool isMeshFile(const std::filesystem::path& path);

/// The recently opened meshes, newest first, at most kLimit, kept in a text file (one absolute path a line).
class RecentFiles {
 public:
  static constexpr std::size_t kLimit = 10;

  /// The list kept in `store` (read now; a missing or unreadable file is an empty list, and lines naming files that
  /// no longer exist are dropped).
  explicit RecentFiles(std::filesystem::path store);
  /// Where the viewer keeps it: $XDG_CONFIG_HOME/arap/recent_meshes.txt, else ~/.config/arap/...; empty when
  /// neither variable is set.
  static std::filesystem::path defaultStore();

  /// Puts `mesh` first (as an absolute path; once), drops the oldest beyond kLimit, and writes the store (through a
  /// temporary file and a rename). Returns an error sentence when the store cannot be written ("" on success).
  std::string add(const std::filesystem::path& mesh);
  const std::vector<std::filesystem::path>& files() const { return files_; }

 private:
  std::filesystem::path store_;
  std::vector<std::filesystem::path> files_;
};

/// What the file browser shows of a folder.
struct FolderListing {
  std::filesystem::path folder;                ///< Absolute, normalised.
  std::vector<std::filesystem::path> folders;  ///< Sub-folders, by name (hidden ones left out).
  std::vector<std::filesystem::path> meshes;   ///< Files isMeshFile accepts, by name.
  std::string error;                           ///< Why the folder could not be read ("" when it could).
};

/// Lists `folder` (empty: the working folder). Cost: one directory read.
FolderListing listFolder(const std::filesystem::path& folder);

}  // namespace arap::viewer
