// The right-hand side of the global step of ArapSolver::Impl, for the rotations of the latest local step (one per
// vertex, or for the elements energy one per element).

#include "arap/cotan_weights.h"
#include "solver_impl.h"
#include "vector_clones.h"

namespace arap {

namespace {

// An edge of a simplex at one of its corners: the edge (numbered as kSimplexEdges) and its other end.
struct Spoke {
  int edge;
  int other;
};

// The spokes of each corner of a triangle, then of a tetrahedron (a triangle's corner c: the edges facing corners
// c + 2 and c + 1, to c + 1 and c + 2).
constexpr Spoke kTriangleSpokes[3][2] = {{{2, 1}, {1, 2}}, {{0, 2}, {2, 0}}, {{1, 0}, {0, 1}}};
constexpr Spoke kTetrahedronSpokes[4][3] = {
    {{2, 1}, {1, 2}, {3, 3}}, {{0, 2}, {2, 0}, {4, 3}}, {{1, 0}, {0, 1}, {5, 3}}, {{3, 0}, {4, 1}, {5, 2}}};

// Calls visit(j, c) for each edge ij of element f of T at its corner i, c the edge's weight in `weights`.
template <int Corners, class Visit>
inline void forEachSpoke(const Elements& T, const Eigen::MatrixXd& weights, int f, int i, Visit&& visit) {
  int corner = 0;
  while (T(f, corner) != i) ++corner;
  if constexpr (Corners == 3) {
    for (const Spoke& spoke : kTriangleSpokes[corner]) visit(T(f, spoke.other), weights(f, spoke.edge));
  } else {
    for (const Spoke& spoke : kTetrahedronSpokes[corner]) visit(T(f, spoke.other), weights(f, spoke.edge));
  }
}

}  // namespace

// Inlined into formRightHandSide's vector clones, above (a template's own clones are not chosen alike by every
// build).
template <int Corners>
[[gnu::always_inline]] inline void ArapSolver::Impl::formRightHandSideOf(Energy energy, const Elements& T,
                                                                         const PointRows& rest) {
  const int freeCount = static_cast<int>(freeVertices.size());
  rhs.resize(freeCount, 3);
#pragma omp parallel for schedule(static) if (freeCount >= kParallelThreshold)
  for (int r = 0; r < freeCount; ++r) {
    const int i = freeVertices[r];
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    if (energy == Energy::Spokes || energy == Energy::SmoothedRotations) {
      // b_i = Σ_j ½ w_ij (R_i + R_j)(p_i − p_j)   (Sorkine & Alexa 2007, eq. 8)
      //     = ½ R_i (L p)_i + Σ_j ½ w_ij R_j (p_i − p_j), with the rest Laplacian coordinates L p fixed.
      for (int k = neighbours.offsets[i]; k < neighbours.offsets[i + 1]; ++k) {
        const int j = neighbours.items[k];
        b.noalias() += (0.5 * neighbourWeights[k]) * rotations[j] * (rest.row(i) - rest.row(j)).transpose();
      }
      b.noalias() += rotations[i] * (0.5 * restLaplacian.row(i).transpose());
    } else if (energy == Energy::Elements) {
      // Each edge ij of an element f is fitted by the element's rotation: b_i = Σ_f Σ_j c^f_ij R_f (p_i − p_j).
      for (int k = vertexElements.offsets[i]; k < vertexElements.offsets[i + 1]; ++k) {
        const int f = vertexElements.items[k];
        forEachSpoke<Corners>(T, edgeWeights, f, i, [&](int j, double c) {
          b.noalias() += c * rotations[f] * (rest.row(i) - rest.row(j)).transpose();
        });
      }
    } else {
      // Each edge ij of an element is fitted by the rotations of all its corners m:
      // b_i = Σ_f Σ_j (c^f_ij / #corners)(Σ_m R_m)(p_i − p_j).
      for (int k = vertexElements.offsets[i]; k < vertexElements.offsets[i + 1]; ++k) {
        const int f = vertexElements.items[k];
        Eigen::Matrix3d Rsum = rotations[T(f, 0)];
        for (int m = 1; m < Corners; ++m) Rsum += rotations[T(f, m)];
        forEachSpoke<Corners>(T, edgeWeights, f, i, [&](int j, double c) {
          b.noalias() += (c / Corners) * Rsum * (rest.row(i) - rest.row(j)).transpose();
        });
      }
    }
    rhs.row(r) = b.transpose();
  }
  rhs -= rhsConstant;
}

ARAP_VECTOR_CLONES void ArapSolver::Impl::formRightHandSide(Energy energy, const Elements& T, const PointRows& rest) {
  if (T.cols() == 4) {
    formRightHandSideOf<4>(energy, T, rest);
  } else {
    formRightHandSideOf<3>(energy, T, rest);
  }
}

}  // namespace arap
