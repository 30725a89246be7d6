#pragma once
// The material library an OBJ output carries, as Blender's and MeshLab's exporters write it: one .mtl beside the
// OBJ and named after it, holding the input's materials with every texture path resolving from the output's folder.
// Internal to the core (mesh_io.cpp writes it, obj_writer.cpp names it).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "arap/mesh_document.h"
#include "texture_placement.h"

namespace arap {

/// What an OBJ written to `output` names in its `mtllib` statement, and the library file to write for it.
struct ObjMaterialFiles {
  std::vector<std::string> libraryNames;  ///< Relative to the output's folder; empty when there are no materials.
  std::optional<CompanionFile> library;   ///< The .mtl to write beside the output, or none.
};

/// The material files of `document` written to `output` (its .mtl named after it: `out/spot_def.obj` gets
/// `out/spot_def.mtl`), placing every texture the libraries name (`map_Kd` and the other `map_*`, `bump`, `disp`,
/// `decal`, `refl`, `norm` statements, their options kept) with `textures`. The libraries the input read are
/// carried over statement for statement, texture names rewritten; one that could not be read is still named, by its
/// path from the output's folder. A document with materials but no library text (built in memory) gets a library of
/// their names, diffuse colours and diffuse textures. When the .mtl named after the output is the input's own library
/// (the output beside the input, with the library's name), the output names the input's libraries and none is
/// written: the input's library is never rewritten.
ObjMaterialFiles objMaterialFiles(const MeshDocument& document, const std::filesystem::path& output,
                                  TexturePlacement& textures);

}  // namespace arap
