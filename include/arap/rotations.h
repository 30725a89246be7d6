#pragma once
/// The local step of ARAP: the rotation that best maps a vertex's rest edges onto its deformed edges.

#include <Eigen/Core>

namespace arap {

/// The rotation R (orthonormal, det R = +1) that maximizes trace(R·S) for the 3 by 3 covariance
/// S = Σ_j w_ij e_ij e'_ijᵀ (rest edges e, deformed edges e'): R = V·Uᵀ from the SVD S = U·Σ·Vᵀ, with the column
/// of U of the smallest singular value negated when V·Uᵀ would be a reflection (Sorkine & Alexa 2007, eq. 6).
/// Scale-invariant; for a rank-deficient S (a flat or collapsed one-ring) it still returns a rotation.
Eigen::Matrix3d fitRotation(const Eigen::Matrix3d& covariance);

/// fitRotation of each of `count` covariances into `rotations`: the same results, several times faster per rotation
/// than one call at a time, because the fits of a batch overlap.
void fitRotations(const Eigen::Matrix3d* covariances, Eigen::Matrix3d* rotations, int count);

}  // namespace arap
