// Both computations sum the same stored triangle normals in the same order (each vertex's triangles in increasing
// order), so a partial update gives bit for bit what a whole one would.

#include "vertex_normals.h"

#include <Eigen/Geometry>

namespace arap::viewer {

VertexNormals::VertexNormals(const Triangles& triangles, int vertexCount)
    : triangles_(triangles),
      firstTriangle_(static_cast<std::size_t>(vertexCount) + 1, 0),
      vertexTriangles_(static_cast<std::size_t>(3 * triangles.rows())),
      triangleNormals_(triangles.rows(), 3),
      values_(3 * static_cast<std::size_t>(vertexCount), 0.f),
      triangleMarked_(static_cast<std::size_t>(triangles.rows()), 0),
      vertexMarked_(static_cast<std::size_t>(vertexCount), 0) {
  triangleNormals_.setZero();
  // A counting sort of the corners by vertex; visiting the triangles in order keeps each vertex's list increasing.
  for (Eigen::Index t = 0; t < triangles_.rows(); ++t) {
    for (int k = 0; k < 3; ++k) ++firstTriangle_[triangles_(t, k) + 1];
  }
  for (int v = 0; v < vertexCount; ++v) firstTriangle_[v + 1] += firstTriangle_[v];
  std::vector<int> next(firstTriangle_.begin(), firstTriangle_.end() - 1);
  for (Eigen::Index t = 0; t < triangles_.rows(); ++t) {
    for (int k = 0; k < 3; ++k) vertexTriangles_[next[triangles_(t, k)]++] = static_cast<int>(t);
  }
}

void VertexNormals::computeAll(const Positions& positions) {
  for (Eigen::Index t = 0; t < triangles_.rows(); ++t) computeTriangleNormal(positions, static_cast<int>(t));
  const int vertexCount = static_cast<int>(firstTriangle_.size()) - 1;
  for (int v = 0; v < vertexCount; ++v) computeVertexNormal(v);
}

const std::vector<int>& VertexNormals::computeAround(const Positions& positions, const std::vector<int>& moved) {
  movedTriangles_.clear();
  for (const int v : moved) {
    for (int i = firstTriangle_[v]; i < firstTriangle_[v + 1]; ++i) {
      const int t = vertexTriangles_[i];
      if (triangleMarked_[t]) continue;
      triangleMarked_[t] = 1;
      movedTriangles_.push_back(t);
      computeTriangleNormal(positions, t);
    }
  }
  corners_.clear();
  for (const int t : movedTriangles_) {
    triangleMarked_[t] = 0;
    for (int k = 0; k < 3; ++k) {
      const int corner = triangles_(t, k);
      if (vertexMarked_[corner]) continue;
      vertexMarked_[corner] = 1;
      corners_.push_back(corner);
    }
  }
  for (const int v : corners_) {
    vertexMarked_[v] = 0;
    computeVertexNormal(v);
  }
  return corners_;
}

void VertexNormals::computeTriangleNormal(const Positions& positions, int t) {
  const Eigen::Vector3d a = positions.row(triangles_(t, 0));
  const Eigen::Vector3d b = positions.row(triangles_(t, 1));
  const Eigen::Vector3d c = positions.row(triangles_(t, 2));
  triangleNormals_.row(t) = (b - a).cross(c - a).transpose();  // Unnormalised: summing them weights each by its area.
}

void VertexNormals::computeVertexNormal(int v) {
  Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
  for (int i = firstTriangle_[v]; i < firstTriangle_[v + 1]; ++i) sum += triangleNormals_.row(vertexTriangles_[i]);
  const double length = sum.norm();
  for (int k = 0; k < 3; ++k) values_[3 * v + k] = length > 0 ? static_cast<float>(sum(k) / length) : 0.f;
}

}  // namespace arap::viewer
