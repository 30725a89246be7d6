#pragma once
/// Checking a polygon soup read from a file (finite points, manifold, consistently oriented, no duplicate faces) and
/// building the validated TriMesh from it; shared by every reader.

#include <array>
#include <string>
#include <vector>

#include "arap/mesh_io.h"

namespace arap {

/// Triangles as a reader found them, with where each came from so that messages can point into the file.
struct PolygonSoup {
  std::string fileName;  ///< The file as named in every message.
  int indexBase = 0;     ///< 0 for OFF, PLY and STL, 1 for OBJ: vertex and face numbers in messages match the file.
  std::vector<TriMesh::Point> points;            ///< #V points, in file order.
  std::vector<int> pointLines;                   ///< Line of each point (1-based), or empty when lines are unknown.
  std::vector<std::array<int, 3>> triangles;     ///< #T triangles of 0-based point indices, each in range.
  std::vector<int> triangleFaces;                ///< Face record (0-based, in file order) each triangle came from.
  std::vector<int> faceLines;                    ///< Line of each face record (1-based), or empty when unknown.
  int splitPolygonCount = 0;                     ///< Face records with more than 3 vertices that were fan-split.
  std::vector<std::string> readerWarnings;       ///< Sentences the reader itself wants passed on as warnings.
  std::vector<std::string> readerNotices;        ///< Sentences the reader itself wants passed on as notices.
};

/// Validates `soup` and builds the mesh, with warnings for zero-area faces, unreferenced vertices and several
/// connected components and a notice for split polygons. Throws InputError naming the file, the line where known and
/// the problem: a non-finite point, no faces, a degenerate or duplicate face, a non-manifold edge or vertex, or
/// inconsistently oriented neighbours. Linear in the size of the soup (plus a sort of the edges).
LoadedMesh buildMesh(const PolygonSoup& soup);

/// Appends the fan triangulation of `polygon` (0-based point indices, at least 3) as coming from face record `face`,
/// counting it in splitPolygonCount when it has more than 3 vertices.
void appendFan(PolygonSoup& soup, const std::vector<int>& polygon, int face);

}  // namespace arap
