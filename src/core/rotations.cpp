#include "arap/rotations.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>

namespace arap {
namespace {

// Below this determinant of S/|S|_F (at most 1/√27 ≈ 0.19) the one-ring is nearly flat or the fit would be a
// reflection, and the SVD decides which rotation is meant.
constexpr double kMinNormalizedDeterminant = 1e-6;
// Scaled Newton converges quadratically; 12 iterations reach round-off for condition numbers far beyond this cut-off.
constexpr int kMaxNewtonIterations = 12;
constexpr double kNewtonConverged = 1e-14;
constexpr double kLastStep = 1e-7;
constexpr double kStopScaling = 1e-2;

Eigen::Matrix3d rotationFromSvd(const Eigen::Matrix3d& covariance) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d& V = svd.matrixV();
  Eigen::Matrix3d R = V * U.transpose();
  if (R.determinant() < 0) {
    // Singular values come sorted in decreasing order, so the last column belongs to the smallest one.
    U.col(2) = -U.col(2);
    R = V * U.transpose();
  }
  return R;
}

}  // namespace

Eigen::Matrix3d fitRotation(const Eigen::Matrix3d& covariance) {
  const double norm = covariance.norm();
  if (!(norm > 0) || !std::isfinite(norm)) return Eigen::Matrix3d::Identity();
  // With Sᵀ = V Σ Uᵀ = (V Uᵀ)(U Σ Uᵀ), the rotation V Uᵀ is the orthogonal polar factor of Sᵀ. When det S > 0 the
  // determinant-scaled Newton iteration X ← ½(ζX + ζ⁻¹X⁻ᵀ) (Higham 1986) finds it without an SVD.
  Eigen::Matrix3d X = covariance.transpose() / norm;
  if (X.determinant() > kMinNormalizedDeterminant) {
    bool scaled = true;
    for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
      Eigen::Matrix3d cofactor;  // det(X)·X⁻ᵀ
      cofactor.col(0) = X.col(1).cross(X.col(2));
      cofactor.col(1) = X.col(2).cross(X.col(0));
      cofactor.col(2) = X.col(0).cross(X.col(1));
      const double determinant = X.col(0).dot(cofactor.col(0));
      // Scaling speeds up the first steps only; near convergence ζ → 1 and its cube root is wasted work.
      const double zeta = scaled ? 1.0 / std::cbrt(determinant) : 1.0;
      const Eigen::Matrix3d next = 0.5 * (zeta * X + cofactor / (zeta * determinant));
      const double change = (next - X).squaredNorm();
      X = next;
      // Quadratic convergence: once a step is below 1e-7 the next one is at round-off, so it is the last.
      if (change < kNewtonConverged * kNewtonConverged) return X;
      if (change < kLastStep * kLastStep) {
        cofactor.col(0) = X.col(1).cross(X.col(2));
        cofactor.col(1) = X.col(2).cross(X.col(0));
        cofactor.col(2) = X.col(0).cross(X.col(1));
        return 0.5 * (X + cofactor / X.col(0).dot(cofactor.col(0)));
      }
      scaled = change > kStopScaling * kStopScaling;
    }
  }
  return rotationFromSvd(covariance);
}

}  // namespace arap
