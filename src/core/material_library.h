#pragma once
/// Reading an OBJ's material library (.mtl) as far as the viewer draws it: names, diffuse colours and textures.

#include <filesystem>
#include <string>
#include <vector>

#include "arap/mesh_document.h"

namespace arap {

/// The materials of the library at `path` (`newmtl`, `Kd`, `map_Kd`, textures resolved against its folder), which
/// the statement `where` ("mesh.obj: line 3") names. A library that cannot be read, or a statement in it that cannot
/// be understood, is a sentence in `warnings` (naming the file and the line), never an error: the mesh is usable
/// without its materials.
std::vector<Material> readMaterialLibrary(const std::filesystem::path& path, const std::string& where,
                                          std::vector<std::string>& warnings);

}  // namespace arap
