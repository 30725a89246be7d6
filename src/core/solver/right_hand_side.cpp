// The right-hand side of the global step of ArapSolver::Impl, for the rotations of the latest local step (one per
// vertex, or for the elements energy one per triangle).

#include "solver_impl.h"
#include "vector_clones.h"

namespace arap {

ARAP_VECTOR_CLONES void ArapSolver::Impl::formRightHandSide(Energy energy, const Triangles& T, const PointRows& rest) {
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
      // Each edge ij of a triangle f is fitted by the triangle's rotation: b_i = Σ_f Σ_j c^f_ij R_f (p_i − p_j).
      for (int k = faces.offsets[i]; k < faces.offsets[i + 1]; ++k) {
        const int f = faces.items[k];
        int cornerOfI = 0;
        while (T(f, cornerOfI) != i) ++cornerOfI;
        for (int side = 1; side <= 2; ++side) {
          const int j = T(f, (cornerOfI + side) % 3);
          const int opposite = (cornerOfI + 3 - side) % 3;
          b.noalias() += corner(f, opposite) * rotations[f] * (rest.row(i) - rest.row(j)).transpose();
        }
      }
    } else {
      // Each edge ij of a triangle (i, j, m) is fitted by all three of its vertices' rotations:
      // b_i = Σ_f Σ_j (c^f_ij / 3)(R_i + R_j + R_m)(p_i − p_j).
      for (int k = faces.offsets[i]; k < faces.offsets[i + 1]; ++k) {
        const int f = faces.items[k];
        const Eigen::Matrix3d Rsum = rotations[T(f, 0)] + rotations[T(f, 1)] + rotations[T(f, 2)];
        int cornerOfI = 0;
        while (T(f, cornerOfI) != i) ++cornerOfI;
        for (int side = 1; side <= 2; ++side) {
          const int j = T(f, (cornerOfI + side) % 3);
          const int opposite = (cornerOfI + 3 - side) % 3;  // The corner facing edge ij.
          b.noalias() += (corner(f, opposite) / 3.0) * Rsum * (rest.row(i) - rest.row(j)).transpose();
        }
      }
    }
    rhs.row(r) = b.transpose();
  }
  rhs -= rhsConstant;
}

}  // namespace arap
