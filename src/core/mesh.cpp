#include "arap/mesh.h"

#include <stdexcept>
#include <string>

namespace arap {

Positions vertexPositions(const TriMesh& mesh) {
  Positions positions(static_cast<Eigen::Index>(mesh.n_vertices()), 3);
  for (const auto vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    positions.row(vh.idx()) << p[0], p[1], p[2];
  }
  return positions;
}

Triangles triangleIndices(const TriMesh& mesh) {
  Triangles triangles(static_cast<Eigen::Index>(mesh.n_faces()), 3);
  for (const auto fh : mesh.faces()) {
    int corner = 0;
    for (const auto vh : mesh.fv_range(fh)) triangles(fh.idx(), corner++) = vh.idx();
  }
  return triangles;
}

void setVertexPositions(TriMesh& mesh, const Positions& positions) {
  if (positions.rows() != static_cast<Eigen::Index>(mesh.n_vertices())) {
    throw std::invalid_argument("setVertexPositions: the mesh has " + std::to_string(mesh.n_vertices()) +
                                " vertices but " + std::to_string(positions.rows()) + " positions were given.");
  }
  for (const auto vh : mesh.vertices()) {
    const auto row = positions.row(vh.idx());
    mesh.set_point(vh, TriMesh::Point(row(0), row(1), row(2)));
  }
}

double boundingBoxDiagonal(const Positions& positions) {
  if (positions.rows() == 0) return 0.0;
  return (positions.colwise().maxCoeff() - positions.colwise().minCoeff()).norm();
}

}  // namespace arap
