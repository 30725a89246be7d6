#pragma once
/// Reading STL through OpenMesh, refusing what OpenMesh only complains about on its error stream.

#include <filesystem>

#include "mesh_builder.h"

namespace arap {

/// Reads `path` with OpenMesh::IO::read_mesh into a polygon soup (double points, OpenMesh's triangles, no line
/// numbers) while capturing OpenMesh's error stream (omerr, which writes to std::cerr) off the console. Faces that
/// OpenMesh could add only by duplicating their vertices (non-manifold, misoriented or duplicate faces) are mapped back
/// to the original vertices and refused with the common checks' message. Throws InputError naming the file when the
/// read fails, a face refers to a missing vertex or repeats one, or the mesh is not manifold. Faces in messages are
/// numbered as OpenMesh's triangles (a PLY polygon counts once per triangle). Safe to call from several threads:
/// the use of the global omerr() and std::cerr is serialised.
PolygonSoup readWithOpenMesh(const std::filesystem::path& path);

}  // namespace arap
