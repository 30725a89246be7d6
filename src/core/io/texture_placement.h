#pragma once
// Where the textures of a written mesh go so that every program opens it whole: MeshLab resolves a texture against
// the mesh's folder and trimesh follows no `..`, so a texture is named by a path inside the output's folder, and one
// that lies elsewhere is copied beside the output (as MeshLab's exporter does). Internal to the core (mesh_io.cpp
// writes the copies, then the material library, then the mesh).

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace arap {

/// A file written beside a mesh: `text`, or the bytes of the file `copyOf` when that is set.
struct CompanionFile {
  std::filesystem::path target;
  std::string text;
  std::filesystem::path copyOf;
};

/// The textures of one mesh written to `output`, and the copies that makes them resolve from its folder.
class TexturePlacement {
 public:
  /// For a mesh to be written to `output`; the output itself is reserved (no copy takes its name).
  explicit TexturePlacement(const std::filesystem::path& output);

  /// Keeps `path`, a file this write creates (the .mtl), from being the name of a texture copy.
  void reserve(const std::filesystem::path& path);

  /// The name by which the output refers to the texture file `texture` (absolute, or relative to the working
  /// folder), relative to the output's folder with '/' separators. A texture in that folder or below it keeps its
  /// path from there; any other is copied beside the output under its file name, or, when a different file of that
  /// name is there, the first free `NAME-2.png`, `NAME-3.png` … (a file with the same bytes is used as it is). A
  /// texture that does not exist is named by its file name and adds a warning that `where` ("spot.mtl: line 6")
  /// begins. Several calls for the same texture give the same name and one copy.
  std::string place(const std::filesystem::path& texture, const std::string& where);

  /// The copies to write, in the order the textures were placed.
  const std::vector<CompanionFile>& copies() const { return copies_; }
  /// One sentence per missing texture, naming it.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// The output's folder, absolute and canonical where it exists.
  const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path folder_;
  std::set<std::filesystem::path> reserved_;               // Targets of this write: the mesh, its .mtl, copies.
  std::map<std::filesystem::path, std::string> placed_;  // Canonical texture -> its name from the output.
  std::vector<CompanionFile> copies_;
  std::vector<std::string> warnings_;
};

}  // namespace arap
