#include "arap/rotations.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "vector_clones.h"

namespace arap {
namespace {

// Horn (1987): for S = Σ w e e'ᵀ, tr(R·S) over rotations R(q) of unit quaternions q is the quadratic form qᵀ·N·q of a
// symmetric, traceless 4 by 4 matrix N(S); its largest value, λ1 = σ1 + σ2 + sign(det S)·σ3, is reached at the
// eigenvector of N's largest eigenvalue. The other three are σ1 − σ2 − s·σ3, −σ1 + σ2 − s·σ3 and −σ1 − σ2 + s·σ3
// (s = sign det S), so the gap below λ1 is 2·(σ2 + s·σ3): the rotation is well determined exactly when that gap is,
// the same condition as for the SVD solution V·diag(1, 1, s)·Uᵀ, and flat, reflecting and proper covariances take
// one path. λ1 is the largest root of N's characteristic polynomial λ⁴ + c2·λ² + c1·λ + c0 (c2 = −2·|S|²,
// c1 = −8·det S, c0 = det N), which Newton's method reaches monotonically from any upper bound; the eigenvector is
// a column of the adjugate of N − λ1·I.

// Fits done together, one per lane of a batch: every step below is one loop over the lanes, which the compiler
// turns into vector instructions, and the long chain of dependent divisions of the root finding is paid once per batch.
constexpr int kLanes = 8;
// Newton's steps on the quartic, the same number in every lane (one past the root stays there). From √3 a typical
// one-ring needs 8; those whose eigenvalues are so close together that 12 do not reach the root go to the SVD.
constexpr int kNewtonSteps = 12;
// A lane has converged when its last step was below this fraction of λ1: the next would be at round-off.
constexpr double kNewtonConverged = 1e-10;
// P'(λ1) = (λ1 − λ2)(λ1 − λ3)(λ1 − λ4), and the last two factors are at most 8 for a unit-norm S, so the gap λ1 − λ2
// is at least P'(λ1)/8. Below this P'(λ1) the gap may be under 1e-3 (of |S|) and the SVD decides, as it decides what
// is meant when the rotation is not unique (σ2 = −s·σ3: a line, a point, or a reflection with σ2 = σ3).
constexpr double kMinSlope = 8e-3;
// Above this P'(λ1) the rotation is within 2e-13 of the SVD's as computed (measured over 400,000 covariances of
// every conditioning): the eigenvector's error grows as 1/gap². Below it one Newton step on the rotation itself brings
// it to round-off.
constexpr double kPolishBelowSlope = 0.3;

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

// One Newton step for max tr(R·S) over rotations, R ← exp([ω]×)·R: with M = R·S, the gradient in ω is
// g = (M₂₃ − M₃₂, M₃₁ − M₁₃, M₁₂ − M₂₁) and the Hessian −(tr M·I − sym M), so ω = (tr M·I − sym M)⁻¹·g. The
// exponential is taken to second order, exact to |ω|³ (|ω| is about the eigenvector's error, at most 1e-9 here).
Eigen::Matrix3d polished(const Eigen::Matrix3d& R, const Eigen::Matrix3d& S) {
  const Eigen::Matrix3d M = R * S;
  const Eigen::Vector3d g(M(1, 2) - M(2, 1), M(2, 0) - M(0, 2), M(0, 1) - M(1, 0));
  const double t = M.trace();
  Eigen::Matrix3d H;
  H << t - M(0, 0), -0.5 * (M(0, 1) + M(1, 0)), -0.5 * (M(0, 2) + M(2, 0)),  //
      -0.5 * (M(0, 1) + M(1, 0)), t - M(1, 1), -0.5 * (M(1, 2) + M(2, 1)),    //
      -0.5 * (M(0, 2) + M(2, 0)), -0.5 * (M(1, 2) + M(2, 1)), t - M(2, 2);
  const Eigen::Vector3d omega = H.inverse() * g;
  Eigen::Matrix3d W;
  W << 0, -omega.z(), omega.y(), omega.z(), 0, -omega.x(), -omega.y(), omega.x(), 0;
  return (Eigen::Matrix3d::Identity() + W + 0.5 * W * W) * R;
}

// The lanes of a batch: lane k of an array is the k-th fit's value.
using Lanes = double[kLanes];

// det [[a, b, c], [d, e, f], [g, h, i]].
inline double det3(double a, double b, double c, double d, double e, double f, double g, double h, double i) {
  return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

// Fits rotation[k] to covariance[k] for k < size ≤ kLanes. Unused lanes fit the identity.
ARAP_VECTOR_CLONES void fitBatch(const Eigen::Matrix3d* covariance, Eigen::Matrix3d* rotation, int size) {
  alignas(64) Lanes S[9];  // The covariances scaled to unit norm, column-major (S[r + 3c] is row r, column c).
  alignas(64) Lanes largest, lambda, decrement, slope, w, x, y, z;
  for (int k = 0; k < kLanes; ++k) {
    for (int e = 0; e < 9; ++e) S[e][k] = k < size ? covariance[k].data()[e] : (e % 4 == 0 ? 1.0 : 0.0);
  }
  // First by the largest entry, so that squaring neither overflows nor underflows, then to unit norm.
  alignas(64) Lanes squared, inverseNorm;
  std::fill(largest, largest + kLanes, 0.0);
  std::fill(squared, squared + kLanes, 0.0);
  for (int e = 0; e < 9; ++e) {
#pragma omp simd
    for (int k = 0; k < kLanes; ++k) largest[k] = std::max(largest[k], std::abs(S[e][k]));
  }
  for (int e = 0; e < 9; ++e) {
#pragma omp simd
    for (int k = 0; k < kLanes; ++k) {
      S[e][k] /= largest[k];
      squared[k] += S[e][k] * S[e][k];
    }
  }
#pragma omp simd
  for (int k = 0; k < kLanes; ++k) inverseNorm[k] = 1.0 / std::sqrt(squared[k]);
  for (int e = 0; e < 9; ++e) {
#pragma omp simd
    for (int k = 0; k < kLanes; ++k) S[e][k] *= inverseNorm[k];
  }
  // N (Horn 1987, eq. 45, with his M = S): its upper triangle, and the coefficients of λ⁴ − 2·λ² + c1·λ + c0.
  alignas(64) Lanes n00, n01, n02, n03, n11, n12, n13, n22, n23, n33, c0, c1;
#pragma omp simd
  for (int k = 0; k < kLanes; ++k) {
    const double sxx = S[0][k], syx = S[1][k], szx = S[2][k];
    const double sxy = S[3][k], syy = S[4][k], szy = S[5][k];
    const double sxz = S[6][k], syz = S[7][k], szz = S[8][k];
    n00[k] = sxx + syy + szz, n01[k] = syz - szy, n02[k] = szx - sxz, n03[k] = sxy - syx;
    n11[k] = sxx - syy - szz, n12[k] = sxy + syx, n13[k] = szx + sxz;
    n22[k] = -sxx + syy - szz, n23[k] = syz + szy;
    n33[k] = -sxx - syy + szz;
    // det N from the 2 by 2 minors of its first two rows and of its last two.
    const double a0 = n00[k] * n11[k] - n01[k] * n01[k], a1 = n00[k] * n12[k] - n01[k] * n02[k];
    const double a2 = n00[k] * n13[k] - n01[k] * n03[k], a3 = n01[k] * n12[k] - n11[k] * n02[k];
    const double a4 = n01[k] * n13[k] - n11[k] * n03[k], a5 = n02[k] * n13[k] - n12[k] * n03[k];
    const double b5 = n22[k] * n33[k] - n23[k] * n23[k], b4 = n12[k] * n33[k] - n13[k] * n23[k];
    const double b3 = n12[k] * n23[k] - n13[k] * n22[k], b2 = n02[k] * n33[k] - n03[k] * n23[k];
    const double b1 = n02[k] * n23[k] - n03[k] * n22[k], b0 = n02[k] * n13[k] - n03[k] * n12[k];
    c0[k] = a0 * b5 - a1 * b4 + a2 * b3 + a3 * b2 - a4 * b1 + a5 * b0;
    c1[k] = -8.0 * det3(sxx, sxy, sxz, syx, syy, syz, szx, szy, szz);
    lambda[k] = std::sqrt(3.0);  // λ1 ≤ σ1 + σ2 + σ3 ≤ √3·|S|.
  }
  for (int step = 0; step < kNewtonSteps; ++step) {
#pragma omp simd
    for (int k = 0; k < kLanes; ++k) {
      const double l = lambda[k], l2 = l * l;
      const double next = l - ((l2 - 2.0) * l2 + c1[k] * l + c0[k]) / ((4.0 * l2 - 4.0) * l + c1[k]);
      const double kept = next < l ? next : l;
      decrement[k] = l - kept;
      lambda[k] = kept;
    }
  }
  // adj(N − λ1·I) = Π(λk − λ1)·v·vᵀ: of its columns, the one with the largest diagonal entry gives v best. Its
  // entries are signed 3 by 3 minors: the diagonal d, and below it j.
  alignas(64) Lanes d0, d1, d2, d3, j10, j20, j30, j21, j31, j32;
#pragma omp simd
  for (int k = 0; k < kLanes; ++k) {
    const double l = lambda[k];
    slope[k] = (4.0 * l * l - 4.0) * l + c1[k];
    const double a01 = n01[k], a02 = n02[k], a03 = n03[k], a12 = n12[k], a13 = n13[k], a23 = n23[k];
    const double m00 = n00[k] - l, m11 = n11[k] - l, m22 = n22[k] - l, m33 = n33[k] - l;
    d0[k] = det3(m11, a12, a13, a12, m22, a23, a13, a23, m33);
    d1[k] = det3(m00, a02, a03, a02, m22, a23, a03, a23, m33);
    d2[k] = det3(m00, a01, a03, a01, m11, a13, a03, a13, m33);
    d3[k] = det3(m00, a01, a02, a01, m11, a12, a02, a12, m22);
    j10[k] = -det3(a01, a12, a13, a02, m22, a23, a03, a23, m33);
    j20[k] = det3(a01, m11, a13, a02, a12, a23, a03, a13, m33);
    j30[k] = -det3(a01, m11, a12, a02, a12, m22, a03, a13, a23);
    j21[k] = -det3(m00, a01, a03, a02, a12, a23, a03, a13, m33);
    j31[k] = det3(m00, a01, a02, a02, a12, m22, a03, a13, a23);
    j32[k] = -det3(m00, a01, a02, a01, m11, a12, a03, a13, a23);
  }
  // The choice in a loop of its own, so that every candidate is computed and the choice compiles to selects (this
  // file is compiled with -fno-trapping-math, without which GCC keeps a floating-point comparison a branch).
#pragma omp simd
  for (int k = 0; k < kLanes; ++k) {
    const double e0 = std::abs(d0[k]), e1 = std::abs(d1[k]), e2 = std::abs(d2[k]), e3 = std::abs(d3[k]);
    // The choice as weights of 0 and 1: every candidate is finite, so the sums are exact.
    const double first = (e0 >= e1 ? 1.0 : 0.0) * (e0 >= e2 ? 1.0 : 0.0) * (e0 >= e3 ? 1.0 : 0.0);
    const double second = (1.0 - first) * (e1 >= e2 ? 1.0 : 0.0) * (e1 >= e3 ? 1.0 : 0.0);
    const double third = (1.0 - first - second) * (e2 >= e3 ? 1.0 : 0.0);
    const double fourth = 1.0 - first - second - third;
    w[k] = first * d0[k] + second * j10[k] + third * j20[k] + fourth * j30[k];
    x[k] = first * j10[k] + second * d1[k] + third * j21[k] + fourth * j31[k];
    y[k] = first * j20[k] + second * j21[k] + third * d2[k] + fourth * j32[k];
    z[k] = first * j30[k] + second * j31[k] + third * j32[k] + fourth * d3[k];
  }
  // The rotation of each quaternion, column-major like S.
  alignas(64) Lanes R[9];
#pragma omp simd
  for (int k = 0; k < kLanes; ++k) {
    const double scale = 1.0 / (w[k] * w[k] + x[k] * x[k] + y[k] * y[k] + z[k] * z[k]), twice = 2.0 * scale;
    const double ww = w[k] * w[k], xx = x[k] * x[k], yy = y[k] * y[k], zz = z[k] * z[k];
    R[0][k] = (ww + xx - yy - zz) * scale, R[3][k] = (x[k] * y[k] - w[k] * z[k]) * twice;
    R[6][k] = (x[k] * z[k] + w[k] * y[k]) * twice, R[1][k] = (x[k] * y[k] + w[k] * z[k]) * twice;
    R[4][k] = (ww - xx + yy - zz) * scale, R[7][k] = (y[k] * z[k] - w[k] * x[k]) * twice;
    R[2][k] = (x[k] * z[k] - w[k] * y[k]) * twice, R[5][k] = (y[k] * z[k] + w[k] * x[k]) * twice;
    R[8][k] = (ww - xx - yy + zz) * scale;
  }
  for (int k = 0; k < size; ++k) {
    Eigen::Matrix3d& out = rotation[k];
    if (!(largest[k] > 0) || !std::isfinite(largest[k])) {
      out.setIdentity();  // Nothing to fit.
    } else if (!(decrement[k] < kNewtonConverged * lambda[k]) || !(slope[k] > kMinSlope)) {
      out = rotationFromSvd(covariance[k]);
    } else {
      for (int e = 0; e < 9; ++e) out.data()[e] = R[e][k];
      if (slope[k] < kPolishBelowSlope) {
        Eigen::Matrix3d unit;
        for (int e = 0; e < 9; ++e) unit.data()[e] = S[e][k];
        out = polished(out, unit);
      }
    }
  }
}

}  // namespace

void fitRotations(const Eigen::Matrix3d* covariances, Eigen::Matrix3d* rotations, int count) {
  for (int first = 0; first < count; first += kLanes) {
    fitBatch(covariances + first, rotations + first, std::min(kLanes, count - first));
  }
}

Eigen::Matrix3d fitRotation(const Eigen::Matrix3d& covariance) {
  Eigen::Matrix3d rotation;
  fitRotations(&covariance, &rotation, 1);
  return rotation;
}

}  // namespace arap
