#include "arap/cotan_weights.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace arap {
namespace {

// ½ cot of the three corners of triangle (p0, p1, p2). At corner k, with sides a and b, cot = a·b / |a×b|, and
// |a×b| is twice the area at every corner, so the three share one denominator. When a corner's |cot| would pass
// kMaxCotangent (a needle, or a flat triangle down to zero area), the three are scaled down together until it
// does not: each triangle's cotangent stiffness matrix is positive semidefinite (cot α cot β + cot β cot γ +
// cot γ cot α = 1 ≥ 0), and a common factor keeps it so, where capping each corner alone would make a flat
// triangle's matrix, and with it the Laplacian, indefinite.
Eigen::Vector3d halfCotangents(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  const Eigen::Vector3d corners[3] = {p0, p1, p2};
  Eigen::Vector3d dots;
  for (int k = 0; k < 3; ++k) {
    dots(k) = (corners[(k + 1) % 3] - corners[k]).dot(corners[(k + 2) % 3] - corners[k]);
  }
  const double twiceArea = (p1 - p0).cross(p2 - p0).norm();
  const double largest = dots.cwiseAbs().maxCoeff();
  if (!(largest > 0)) return Eigen::Vector3d::Zero();  // All three corners coincide.
  const double denominator = std::max(twiceArea, largest / kMaxCotangent);
  return 0.5 * dots / denominator;
}

std::uint64_t edgeKey(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (hi << 32) | lo;
}

// The six edge weights of tetrahedron p (edge e = kSimplexEdges[e]): the linear finite-element stiffness
// w_ab = −(N_a · N_b) / (36 |V|), N_a the outward normal of the face opposite corner a scaled to twice its area
// and V the volume; the same as (1/6) l_cd cot θ_cd for the opposite edge cd, whose cotangent is
// −(N_a · N_b) / (6 |V| l_cd). When some |cot θ| would pass kMaxCotangent (a sliver, or a flat tetrahedron down to
// zero volume), 6|V| is raised until none does: a common factor keeps the element's stiffness positive
// semidefinite, as for triangles.
Eigen::Matrix<double, 6, 1> stiffnessWeights(const std::array<Eigen::Vector3d, 4>& p) {
  // Face k's normal points away from corner k when the tetrahedron is positively oriented, and towards it
  // otherwise: the products below do not depend on that.
  std::array<Eigen::Vector3d, 4> normal;
  for (int k = 0; k < 4; ++k) {
    const int* face = kTetrahedronFaces[k];
    normal[k] = (p[face[1]] - p[face[0]]).cross(p[face[2]] - p[face[0]]);
  }
  const double sixVolume = (p[1] - p[0]).cross(p[2] - p[0]).dot(p[3] - p[0]);
  Eigen::Matrix<double, 6, 1> products;
  double largestCotangentNumerator = 0;  // max |N_a · N_b| / l_cd over the edges.
  for (int e = 0; e < 6; ++e) {
    const int a = kSimplexEdges[e][0], b = kSimplexEdges[e][1];
    const int c = kSimplexEdges[(e + 3) % 6][0], d = kSimplexEdges[(e + 3) % 6][1];
    products(e) = -normal[a].dot(normal[b]);
    const double opposite = (p[c] - p[d]).norm();
    if (opposite > 0) largestCotangentNumerator = std::max(largestCotangentNumerator, std::abs(products(e)) / opposite);
  }
  if (!(largestCotangentNumerator > 0)) return Eigen::Matrix<double, 6, 1>::Zero();
  const double denominator = std::max(std::abs(sixVolume), largestCotangentNumerator / kMaxCotangent);
  return products / (6.0 * denominator);
}

// Uniform weights of the first `Edges` edges (kSimplexEdges) of each of `simplices`: each edge's total is 1,
// whether it belongs to one simplex or to many.
template <int Edges, class Simplices>
Eigen::Matrix<double, Eigen::Dynamic, Edges> uniformEdgeWeights(const Simplices& simplices) {
  const Eigen::Index count = simplices.rows();
  const auto key = [&](Eigen::Index f, int e) {
    return edgeKey(simplices(f, kSimplexEdges[e][0]), simplices(f, kSimplexEdges[e][1]));
  };
  std::unordered_map<std::uint64_t, int> simplicesPerEdge;
  simplicesPerEdge.reserve(static_cast<std::size_t>(count) * (Edges + 1) / 2);
  for (Eigen::Index f = 0; f < count; ++f) {
    for (int e = 0; e < Edges; ++e) ++simplicesPerEdge[key(f, e)];
  }
  Eigen::Matrix<double, Eigen::Dynamic, Edges> weights(count, Edges);
  for (Eigen::Index f = 0; f < count; ++f) {
    for (int e = 0; e < Edges; ++e) weights(f, e) = 1.0 / simplicesPerEdge.at(key(f, e));
  }
  return weights;
}

}  // namespace

Eigen::MatrixX3d cornerWeights(const Positions& positions, const Triangles& triangles, Weighting weighting) {
  const Eigen::Index faceCount = triangles.rows();
  if (weighting == Weighting::Uniform) return uniformEdgeWeights<3>(triangles);
  Eigen::MatrixX3d corner(faceCount, 3);
  for (Eigen::Index f = 0; f < faceCount; ++f) {
    Eigen::Vector3d half =
        halfCotangents(positions.row(triangles(f, 0)).transpose(), positions.row(triangles(f, 1)).transpose(),
                       positions.row(triangles(f, 2)).transpose());
    if (weighting == Weighting::Clamped) half = half.cwiseMax(0.0);
    corner.row(f) = half.transpose();
  }
  return corner;
}

Eigen::MatrixXd tetrahedronEdgeWeights(const Positions& positions, const Tetrahedra& tetrahedra, Weighting weighting) {
  const Eigen::Index count = tetrahedra.rows();
  if (weighting == Weighting::Uniform) return uniformEdgeWeights<6>(tetrahedra);
  Eigen::MatrixXd weights(count, 6);
  for (Eigen::Index t = 0; t < count; ++t) {
    std::array<Eigen::Vector3d, 4> p;
    for (int k = 0; k < 4; ++k) p[k] = positions.row(tetrahedra(t, k)).transpose();
    Eigen::Matrix<double, 6, 1> w = stiffnessWeights(p);
    if (weighting == Weighting::Clamped) w = w.cwiseMax(0.0);
    weights.row(t) = w.transpose();
  }
  return weights;
}

Eigen::SparseMatrix<double> laplacian(const Triangles& triangles, const Eigen::MatrixX3d& corner, int vertexCount) {
  return laplacian(Eigen::MatrixXi(triangles), Eigen::MatrixXd(corner), vertexCount);
}

Eigen::SparseMatrix<double> laplacian(const Eigen::MatrixXi& elements, const Eigen::MatrixXd& edgeWeights,
                                      int vertexCount) {
  // Compressed columns built directly (setFromTriplets took 100 ms at 200K vertices): each column's entries are
  // bucketed in triangle order, then sorted by row (stably) and their duplicates summed in that order, the sums
  // setFromTriplets forms. The diagonal is summed apart, one entry per referenced vertex.
  const auto edgeCount = static_cast<int>(edgeWeights.cols());
  const auto forEachEdge = [&](auto&& visit) {
    for (Eigen::Index f = 0; f < elements.rows(); ++f) {
      for (int e = 0; e < edgeCount; ++e) {
        visit(elements(f, kSimplexEdges[e][0]), elements(f, kSimplexEdges[e][1]), edgeWeights(f, e));
      }
    }
  };
  std::vector<int> start(static_cast<std::size_t>(vertexCount) + 1, 0);
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(vertexCount);
  std::vector<char> referenced(static_cast<std::size_t>(vertexCount), 0);
  forEachEdge([&](int i, int j, double w) {
    ++start[i + 1];
    ++start[j + 1];
    diagonal(i) += w;
    diagonal(j) += w;
    referenced[i] = 1;
  });
  for (int v = 0; v < vertexCount; ++v) start[v + 1] += referenced[v];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::pair<int, double>> bucket(static_cast<std::size_t>(start[vertexCount]));
  std::vector<int> next(start.begin(), start.end() - 1);
  forEachEdge([&](int i, int j, double w) {
    bucket[next[j]++] = {i, -w};  // Entry (i, j), then (j, i): the triplets' order.
    bucket[next[i]++] = {j, -w};
  });
  for (int v = 0; v < vertexCount; ++v) {
    if (referenced[v]) bucket[next[v]++] = {v, diagonal(v)};
  }

  Eigen::SparseMatrix<double> L(vertexCount, vertexCount);
  L.reserve(start[vertexCount]);
  for (int column = 0; column < vertexCount; ++column) {
    const auto first = bucket.begin() + start[column], last = bucket.begin() + start[column + 1];
    // Insertion sort: stable, and a column holds a dozen entries or so (std::stable_sort allocated for each).
    for (auto entry = first + 1; entry < last; ++entry) {
      const auto moving = *entry;
      auto to = entry;
      for (; to != first && (to - 1)->first > moving.first; --to) *to = *(to - 1);
      *to = moving;
    }
    L.startVec(column);
    for (auto entry = first; entry != last;) {
      double sum = entry->second;
      const int row = entry->first;
      for (++entry; entry != last && entry->first == row; ++entry) sum += entry->second;
      L.insertBack(row, column) = sum;
    }
  }
  L.finalize();
  return L;
}

}  // namespace arap
