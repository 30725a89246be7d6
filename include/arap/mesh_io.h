#pragma once
/// Reading and writing triangle meshes: OFF and OBJ with the project's own parsers, PLY and STL through OpenMesh.
/// Every mesh read is validated (finite coordinates, manifold, consistently oriented, at least one face) so that the
/// rest of the library can rely on a clean TriMesh.

#include <filesystem>
#include <string>
#include <vector>

#include "arap/mesh.h"

namespace arap {

/// A mesh read from a file, and what the reader noticed about it.
struct LoadedMesh {
  TriMesh mesh;                       ///< Triangles (polygons fan-triangulated), double points, vertices in file order.
  std::vector<std::string> warnings;  ///< Accepted oddities, each a sentence naming the file.
  std::vector<std::string> notices;   ///< Informational sentences (e.g. polygons split into triangles).
};

/// Reads a mesh by its extension (case-insensitive): .off and .obj with the project's own parsers, .ply and .stl
/// through OpenMesh; every mesh is validated after loading. Throws InputError.
LoadedMesh readMesh(const std::filesystem::path& path);

/// Throws OutputError when writeMesh could not write `path` whatever the mesh: an extension other than .off, .obj
/// or .ply, a directory in the way, or a missing folder. Lets a command refuse a bad output before long work.
void checkMeshOutputPath(const std::filesystem::path& path);

/// Writes .off, .obj or .ply (by extension) with enough digits that reading back gives the same doubles, atomically
/// (writeFileAtomically). Throws OutputError (unknown extension included).
void writeMesh(const std::filesystem::path& path, const Positions& positions, const Triangles& triangles);

}  // namespace arap
