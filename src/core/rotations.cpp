#include "arap/rotations.h"

#include <Eigen/LU>
#include <Eigen/SVD>

namespace arap {

Eigen::Matrix3d fitRotation(const Eigen::Matrix3d& covariance) {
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

}  // namespace arap
