#pragma once
/// Reading and writing mesh files: OFF, OBJ and PLY with the project's own parsers, STL through OpenMesh. Every
/// mesh read is validated (finite coordinates, manifold, consistently oriented, at least one face) so that the rest of
/// the library can rely on clean triangles. Written back to its own format, a document gives the same file with only
/// the vertices (and normals) moved; written to another format, it keeps what that format can hold and says what it
/// drops.

#include <filesystem>
#include <string>
#include <vector>

#include "arap/mesh_document.h"

namespace arap {

/// A mesh read from a file, and what the reader noticed about it.
struct LoadedMesh {
  MeshDocument mesh;                  ///< What the file holds; its triangles in file order of the polygons.
  std::vector<std::string> warnings;  ///< Accepted oddities, each a sentence naming the file.
  std::vector<std::string> notices;   ///< Informational sentences (e.g. polygons split into triangles).
};

/// Reads a mesh by its extension (case-insensitive): .off, .obj and .ply with the project's own parsers, .stl
/// through OpenMesh; every mesh is validated after loading. An OBJ's material libraries are read for the viewer;
/// one that is missing or unreadable is a warning, not an error. A PLY's `comment TextureFile NAME` lines (MeshLab's
/// convention) are white materials of those textures, named material_0, material_1 …, a face's being its
/// `texnumber` (or the first). Throws InputError.
LoadedMesh readMesh(const std::filesystem::path& path);

/// Throws OutputError when writeMesh could not write `path` whatever the mesh: an extension other than .off, .obj,
/// .ply or .stl, a directory in the way, or a missing folder. Lets a command refuse a bad output before long work.
void checkMeshOutputPath(const std::filesystem::path& path);

/// Writes `document` as .off, .obj, .ply or .stl (by extension) with enough digits that reading back gives the same
/// doubles (where the format stores doubles), atomically (writeFileAtomically). To the format it was read from, the
/// file comes back as it was with the positions and normals of the document (OBJ and OFF comments dropped; a PLY's
/// properties kept with their types, ASCII or binary; an STL's facet normals recomputed). An OBJ with materials gets
/// its own library beside it, named after it (`out/spot_def.obj` names `spot_def.mtl`), holding the input's
/// libraries statement for statement with every texture renamed to resolve from the output's folder; a PLY converted
/// from a textured OBJ keeps the corner texture coordinates (MeshLab's face `texcoord` list) and names its textures
/// with `comment TextureFile`. A texture in or below the output's folder is named by its path from there; any other
/// is copied beside the output under its file name, or `NAME-2.png`, `NAME-3.png` … when a different file has that
/// name (a file with the same bytes is used as it is). The input's own library is never rewritten: when the output's
/// library would be it, the output names it as it is. The textures, the library and the mesh are written in that
/// order, each atomically; when one fails, the files this call created are removed. Returns the warnings: a missing
/// texture (naming it), and one sentence saying what the target format cannot hold ("the .off output drops 3,225
/// texture coordinates and 1 material"). Throws OutputError (unknown extension included) naming the file that failed.
std::vector<std::string> writeMesh(const std::filesystem::path& path, const MeshDocument& document);

/// Writes the triangle mesh `positions` (#V by 3) and `triangles` (#F by 3) as writeMesh does a document.
void writeMesh(const std::filesystem::path& path, const Positions& positions, const Triangles& triangles);

}  // namespace arap
