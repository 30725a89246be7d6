#include "output_path.h"

#include <algorithm>
#include <cctype>

#include "arap/errors.h"

namespace arap {

std::string lowercaseExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

void refuseToWrite(const std::filesystem::path& path, const std::string& why) {
  throw OutputError("Could not write " + path.string() + ": " + why + "; no file was changed.");
}

void checkOutputFolder(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) refuseToWrite(path, "it is a directory");
  const auto folder = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  if (!std::filesystem::is_directory(folder, error)) {
    refuseToWrite(path, "the folder " + folder.string() + " does not exist");
  }
}

}  // namespace arap
