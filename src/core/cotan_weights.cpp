#include "arap/cotan_weights.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace arap {
namespace {

// ½ cot of the angle between sides a and b, computed as ½ a·b / |a×b| with the cap that keeps needles finite.
double halfCotangent(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double scale = a.norm() * b.norm();
  if (!(scale > 0)) return 0.0;
  const double cosine = a.dot(b);
  const double sine = a.cross(b).norm();
  const double cot = sine > std::abs(cosine) / kMaxCotangent ? cosine / sine : std::copysign(kMaxCotangent, cosine);
  return 0.5 * cot;
}

std::uint64_t edgeKey(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (hi << 32) | lo;
}

}  // namespace

Eigen::MatrixX3d cornerWeights(const Positions& positions, const Triangles& triangles, Weighting weighting) {
  const Eigen::Index faceCount = triangles.rows();
  Eigen::MatrixX3d corner(faceCount, 3);
  if (weighting == Weighting::Uniform) {
    // Each edge's total must be 1 whether it borders one triangle or two.
    std::unordered_map<std::uint64_t, int> facesPerEdge;
    facesPerEdge.reserve(static_cast<std::size_t>(faceCount) * 2);
    for (Eigen::Index f = 0; f < faceCount; ++f) {
      for (int k = 0; k < 3; ++k) ++facesPerEdge[edgeKey(triangles(f, (k + 1) % 3), triangles(f, (k + 2) % 3))];
    }
    for (Eigen::Index f = 0; f < faceCount; ++f) {
      for (int k = 0; k < 3; ++k) {
        corner(f, k) = 1.0 / facesPerEdge.at(edgeKey(triangles(f, (k + 1) % 3), triangles(f, (k + 2) % 3)));
      }
    }
    return corner;
  }
  for (Eigen::Index f = 0; f < faceCount; ++f) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = positions.row(triangles(f, k)).transpose();
      const Eigen::Vector3d a = positions.row(triangles(f, (k + 1) % 3)).transpose() - p;
      const Eigen::Vector3d b = positions.row(triangles(f, (k + 2) % 3)).transpose() - p;
      const double weight = halfCotangent(a, b);
      corner(f, k) = weighting == Weighting::Clamped ? std::max(weight, 0.0) : weight;
    }
  }
  return corner;
}

Eigen::SparseMatrix<double> laplacian(const Triangles& triangles, const Eigen::MatrixX3d& corner, int vertexCount) {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(triangles.rows()) * 12);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int i = triangles(f, (k + 1) % 3);
      const int j = triangles(f, (k + 2) % 3);
      const double w = corner(f, k);
      entries.emplace_back(i, j, -w);
      entries.emplace_back(j, i, -w);
      entries.emplace_back(i, i, w);
      entries.emplace_back(j, j, w);
    }
  }
  Eigen::SparseMatrix<double> L(vertexCount, vertexCount);
  L.setFromTriplets(entries.begin(), entries.end());
  return L;
}

}  // namespace arap
