#pragma once
/// Reading an OBJ's material library (.mtl): the materials as far as the viewer draws them (names, diffuse colours and
/// textures), and the library's whole text, which an OBJ output carries into its own library.

#include <filesystem>
#include <string>
#include <vector>

#include "arap/mesh_document.h"

namespace arap {

/// A material library as read: where it is, its text, and its materials.
struct MaterialLibrary {
  std::filesystem::path path;       ///< Where it was looked for: the OBJ's folder joined with the `mtllib` name.
  bool readable = false;            ///< Whether it could be read; when not, `text` is empty and `materials` too.
  std::string text;                 ///< Its whole text, as read.
  std::vector<Material> materials;  ///< `newmtl`, `Kd`, `map_Kd` (textures resolved against its folder).
};

/// The library at `path`, which the statement `where` ("mesh.obj: line 3") names. A library that cannot be read, or
/// a statement in it that cannot be understood, is a sentence in `warnings` (naming the file and the line), never an
/// error: the mesh is usable without its materials.
MaterialLibrary readMaterialLibrary(const std::filesystem::path& path, const std::string& where,
                                    std::vector<std::string>& warnings);

/// Whether an .mtl statement's keyword names a texture file, which is then its last word after any options:
/// `map_Kd`, `map_Ks`, `map_bump` and every other `map_` statement, `bump`, `disp`, `decal`, `refl` and `norm`.
bool isTextureStatement(std::string_view keyword);

}  // namespace arap
