#include "texture_placement.h"

#include <fstream>
#include <iterator>
#include <system_error>

namespace arap {
namespace {

namespace fs = std::filesystem;

fs::path canonicalPath(const fs::path& path) {
  std::error_code error;
  const fs::path absolute = fs::absolute(path, error);
  if (error) return path.lexically_normal();
  const fs::path canonical = fs::weakly_canonical(absolute, error);
  return error ? absolute.lexically_normal() : canonical;
}

bool sameBytes(const fs::path& a, const fs::path& b) {
  std::error_code error;
  if (!fs::is_regular_file(a, error) || fs::file_size(a, error) != fs::file_size(b, error) || error) return false;
  std::ifstream first(a, std::ios::binary), second(b, std::ios::binary);
  if (!first || !second) return false;
  return std::equal(std::istreambuf_iterator<char>(first), std::istreambuf_iterator<char>(),
                    std::istreambuf_iterator<char>(second), std::istreambuf_iterator<char>());
}

}  // namespace

TexturePlacement::TexturePlacement(const fs::path& output) : folder_(canonicalPath(output).parent_path()) {
  reserve(output);
}

void TexturePlacement::reserve(const fs::path& path) { reserved_.insert(canonicalPath(path)); }

std::string TexturePlacement::place(const fs::path& texture, const std::string& where) {
  const fs::path source = canonicalPath(texture);
  if (const auto known = placed_.find(source); known != placed_.end()) return known->second;
  std::error_code error;
  if (!fs::is_regular_file(source, error)) {
    const std::string name = texture.filename().generic_string();
    warnings_.push_back(where + ": the texture " + texture.string() + " does not exist; the output names it as " +
                        name + ", to be put beside the output.");
    return placed_[source] = name;
  }
  // Inside the output's folder: every program finds it by its path from there.
  const fs::path inside = source.lexically_relative(folder_);
  if (!inside.empty() && *inside.begin() != "..") return placed_[source] = inside.generic_string();
  const std::string stem = source.stem().string(), extension = source.extension().string();
  for (int k = 1;; ++k) {
    const fs::path name = k == 1 ? source.filename() : fs::path(stem + "-" + std::to_string(k) + extension);
    const fs::path target = folder_ / name;
    if (reserved_.count(target) > 0) continue;
    if (fs::exists(target, error)) {
      // Never overwrite another file: the same image already there is used, a different one keeps its name.
      if (!sameBytes(target, source)) continue;
    } else {
      copies_.push_back({target, {}, source});
    }
    reserved_.insert(target);
    return placed_[source] = name.generic_string();
  }
}

}  // namespace arap
