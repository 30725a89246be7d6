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
/// one that is missing or unreadable is a warning, not an error. Throws InputError.
LoadedMesh readMesh(const std::filesystem::path& path);

/// Throws OutputError when writeMesh could not write `path` whatever the mesh: an extension other than .off, .obj,
/// .ply or .stl, a directory in the way, or a missing folder. Lets a command refuse a bad output before long work.
void checkMeshOutputPath(const std::filesystem::path& path);

/// Writes `document` as .off, .obj, .ply or .stl (by extension) with enough digits that reading back gives the same
/// doubles (where the format stores doubles), atomically (writeFileAtomically). To the format it was read from, the
/// file comes back as it was with the positions and normals of the document (OBJ and OFF comments dropped; an OBJ's
/// `mtllib` paths rewritten to resolve from the output's folder; a PLY's properties kept with their types, ASCII or
/// binary; an STL's facet normals recomputed). Returns the warnings of a conversion: one sentence saying what the target format cannot hold
/// ("the .off output drops 3,225 texture coordinates and 1 material"), or nothing. Throws OutputError (unknown
/// extension included).
std::vector<std::string> writeMesh(const std::filesystem::path& path, const MeshDocument& document);

/// Writes the triangle mesh `positions` (#V by 3) and `triangles` (#F by 3) as writeMesh does a document.
void writeMesh(const std::filesystem::path& path, const Positions& positions, const Triangles& triangles);

}  // namespace arap
