#pragma once
/// Checking the polygons read from a file (finite points, manifold, consistently oriented, no duplicate faces) and
/// building the validated document from them, with its triangle view; shared by every reader.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "arap/mesh_io.h"

namespace arap {

/// Polygons as a reader found them, with where each came from so that messages can point into the file, and the
/// attributes and layout the reader filled in `document`.
struct PolygonSoup {
  std::string fileName;  ///< The file as named in every message.
  int indexBase = 0;     ///< 0 for OFF, PLY and STL, 1 for OBJ: vertex and face numbers in messages match the file.
  std::vector<Eigen::Vector3d> points;       ///< #V points, in file order.
  std::vector<int> pointLines;               ///< Line of each point (1-based), or empty when lines are unknown.
  std::vector<int> faceStarts{0};            ///< Polygon f has the corners faceStarts[f] .. faceStarts[f+1] - 1.
  std::vector<int> cornerVertices;           ///< 0-based point index of each corner, each in range.
  std::vector<int> faceLines;                ///< Line of each face record (1-based), or empty when unknown.
  std::vector<std::string> readerWarnings;   ///< Sentences the reader itself wants passed on as warnings.
  std::vector<std::string> readerNotices;    ///< Sentences the reader itself wants passed on as notices.
  /// The format, source, attributes, materials and layout; buildMesh sets its positions, faces and triangles.
  MeshDocument document;
};

/// Validates `soup` and builds the document, splitting each polygon into a fan of triangles from its first corner,
/// with warnings for zero-area faces, unreferenced vertices and several connected components and a notice for split
/// polygons. Throws InputError naming the file, the line where known and the problem: a non-finite point, no faces,
/// a degenerate or duplicate face, a non-manifold edge or vertex, or inconsistently oriented neighbours. Linear in the
/// size of the soup (plus a sort of the edges).
LoadedMesh buildMesh(PolygonSoup soup);

/// `rows` (fixed-size Eigen vectors) as the rows of a matrix: the attributes a reader gathers line by line.
template <typename Matrix, typename Vector>
Matrix stackedRows(const std::vector<Vector>& rows) {
  Matrix matrix(static_cast<Eigen::Index>(rows.size()), Vector::SizeAtCompileTime);
  for (std::size_t k = 0; k < rows.size(); ++k) matrix.row(static_cast<Eigen::Index>(k)) = rows[k].transpose();
  return matrix;
}

/// An empty soup for the file at `path`, read as `format` with indices from `indexBase` in its messages.
PolygonSoup startSoup(const std::filesystem::path& path, MeshFormat format, int indexBase);

/// Appends `polygon` (0-based point indices, at least 3) as the next face.
void appendPolygon(PolygonSoup& soup, const std::vector<int>& polygon);

}  // namespace arap
