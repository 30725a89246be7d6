#include "arap/rotations.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <optional>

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
// A flat one-ring's S (unit norm) is taken as of rank exactly 2 when its third singular value is below this: then
// completing it changes the rotation by about as much as round-off does.
constexpr double kRankTwoDeterminant = 1e-13;
// Below this σ1σ2 (of a unit-norm S) the one-ring is a line or a point, and the SVD decides.
constexpr double kMinRankTwoArea = 1e-6;
// A reflecting S (det < 0) needs the singular vector of its smallest singular value; closer than this (relative to
// σ1) to the next one, that vector is ill-determined and the SVD decides. Above it, its error is below 1e-12.
constexpr double kMinSingularGap = 1e-3;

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

// The orthogonal polar factor of X, by the determinant-scaled Newton iteration X ← ½(ζX + ζ⁻¹X⁻ᵀ) (Higham 1986), for
// X with a determinant clearly away from 0 (the factor has its sign); nullopt when it does not converge.
std::optional<Eigen::Matrix3d> polarFactor(Eigen::Matrix3d X) {
  bool scaled = true;
  for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
    Eigen::Matrix3d cofactor;  // det(X)·X⁻ᵀ
    cofactor.col(0) = X.col(1).cross(X.col(2));
    cofactor.col(1) = X.col(2).cross(X.col(0));
    cofactor.col(2) = X.col(0).cross(X.col(1));
    const double determinant = X.col(0).dot(cofactor.col(0));
    // Scaling speeds up the first steps only; near convergence ζ → 1 and its cube root is wasted work.
    const double zeta = scaled ? 1.0 / std::cbrt(std::abs(determinant)) : 1.0;
    const Eigen::Matrix3d next = 0.5 * (zeta * X + cofactor / (zeta * determinant));
    const double change = (next - X).squaredNorm();
    X = next;
    // Quadratic convergence: once a step is below 1e-7 the next one is at round-off, so it is the last.
    if (change < kNewtonConverged * kNewtonConverged) return X;
    if (change < kLastStep * kLastStep) {
      cofactor.col(0) = X.col(1).cross(X.col(2));
      cofactor.col(1) = X.col(2).cross(X.col(0));
      cofactor.col(2) = X.col(0).cross(X.col(1));
      return Eigen::Matrix3d(0.5 * (X + cofactor / X.col(0).dot(cofactor.col(0))));
    }
    scaled = change > kStopScaling * kStopScaling;
  }
  return std::nullopt;
}

// The largest of the three cross products of pairs of columns of M.
Eigen::Vector3d largestColumnCross(const Eigen::Matrix3d& M) {
  const Eigen::Vector3d c[3] = {M.col(1).cross(M.col(2)), M.col(2).cross(M.col(0)), M.col(0).cross(M.col(1))};
  int best = 0;
  for (int k = 1; k < 3; ++k) {
    if (c[k].squaredNorm() > c[best].squaredNorm()) best = k;
  }
  return c[best];
}

// A unit vector perpendicular to the unit vector `n`.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& n) {
  const Eigen::Vector3d axis = std::abs(n.x()) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(axis).normalized();
}

// A flat one-ring gives a covariance S = U·diag(σ1, σ2, 0)·Vᵀ of rank 2. Its null vectors u3 (u3ᵀS = 0) and v3
// (S·v3 = 0) come exactly from cross products of its columns and of its rows; in orthonormal bases A of u3⊥ and B of
// v3⊥, S = A·M·Bᵀ with M 2 by 2, and tr(R·S) over R = B·Qᵀ·Aᵀ + s·v3·u3ᵀ is tr(Qᵀ·M), largest for Q the polar factor
// of M, which 2 by 2 has a closed form. s = det Q makes det R = +1. This is V·diag(1, 1, det V·Uᵀ)·Uᵀ without an
// SVD. nullopt unless S is numerically of rank exactly 2. `S` has unit Frobenius norm.
std::optional<Eigen::Matrix3d> rotationOfFlatCovariance(const Eigen::Matrix3d& S) {
  const Eigen::Vector3d left = largestColumnCross(S);               // ⟂ every column: u3
  const Eigen::Vector3d right = largestColumnCross(S.transpose());  // ⟂ every row: v3
  const double leftNorm = left.norm();
  const double rightNorm = right.norm();
  if (!(leftNorm > kMinRankTwoArea) || !(rightNorm > kMinRankTwoArea)) return std::nullopt;  // Rank 1 or 0.
  // The third singular value is about |det S| / (σ1 σ2), and σ1 σ2 is about |u3| before normalizing.
  if (std::abs(S.determinant()) > kRankTwoDeterminant * leftNorm) return std::nullopt;
  const Eigen::Vector3d u3 = left / leftNorm;
  const Eigen::Vector3d v3 = right / rightNorm;
  Eigen::Matrix<double, 3, 2> A, B;  // [a1 a2] and [b1 b2], right-handed with u3 and v3.
  A.col(0) = perpendicular(u3);
  A.col(1) = u3.cross(A.col(0));
  B.col(0) = perpendicular(v3);
  B.col(1) = v3.cross(B.col(0));
  const Eigen::Matrix2d M = A.transpose() * S * B;
  const double a = M(0, 0), b = M(0, 1), c = M(1, 0), d = M(1, 1);
  const double det = a * d - b * c;
  Eigen::Matrix2d Q;  // (M ± adj(M)ᵀ) / |…|: the polar factor of M, a rotation or a reflection as det M says.
  if (det > 0) {
    Q << a + d, b - c, c - b, a + d;
  } else if (det < 0) {
    Q << a - d, b + c, b + c, d - a;
  } else {
    return std::nullopt;
  }
  Q /= std::sqrt(std::abs(Q.determinant()));
  return Eigen::Matrix3d(B * Q.transpose() * A.transpose() + (det > 0 ? 1.0 : -1.0) * v3 * u3.transpose());
}

// A reflecting S = U·Σ·Vᵀ (det S < 0): Sᵀ = Q·H with Q = V·Uᵀ orthogonal of determinant −1 and H = U·Σ·Uᵀ, so the
// rotation V·diag(1, 1, −1)·Uᵀ is Q·(I − 2·u3·u3ᵀ), u3 the eigenvector of H's smallest eigenvalue σ3. That vector is
// the cross product of two rows of H − σ3·I, which has rank 2. nullopt when σ2 − σ3 is too small for it. `S` has
// unit Frobenius norm.
std::optional<Eigen::Matrix3d> rotationOfReflectingCovariance(const Eigen::Matrix3d& S) {
  const std::optional<Eigen::Matrix3d> Q = polarFactor(S.transpose());
  if (!Q) return std::nullopt;
  Eigen::Matrix3d H = Q->transpose() * S.transpose();
  H = 0.5 * (H + H.transpose()).eval();  // Symmetric up to round-off.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(H, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d sigma = eigen.eigenvalues();  // Ascending.
  if (!(sigma(1) - sigma(0) > kMinSingularGap * sigma(2))) return std::nullopt;
  const Eigen::Vector3d u3 = largestColumnCross(H - sigma(0) * Eigen::Matrix3d::Identity()).normalized();
  return Eigen::Matrix3d(*Q - 2.0 * (*Q * u3) * u3.transpose());
}

}  // namespace

Eigen::Matrix3d fitRotation(const Eigen::Matrix3d& covariance) {
  const double norm = covariance.norm();
  if (!(norm > 0) || !std::isfinite(norm)) return Eigen::Matrix3d::Identity();
  // With Sᵀ = V Σ Uᵀ = (V Uᵀ)(U Σ Uᵀ), the rotation V Uᵀ is the orthogonal polar factor of Sᵀ when det S > 0.
  const Eigen::Matrix3d S = covariance / norm;
  const double determinant = S.determinant();
  std::optional<Eigen::Matrix3d> rotation;
  if (determinant > kMinNormalizedDeterminant) {
    rotation = polarFactor(S.transpose());
  } else if (determinant < -kMinNormalizedDeterminant) {
    rotation = rotationOfReflectingCovariance(S);
  } else {
    rotation = rotationOfFlatCovariance(S);
  }
  return rotation ? *rotation : rotationFromSvd(covariance);
}

}  // namespace arap
