#pragma once
/// A family of small generated meshes that every numerical invariant is checked over, and how far two shapes are
/// apart.

#include <Eigen/SVD>
#include <string>
#include <vector>

#include "arap/primitive_meshes.h"

namespace arap::test {

/// A generated mesh with a name for failure messages.
struct NamedMesh {
  std::string name;
  MeshData mesh;
};

/// The largest distance between corresponding rows of two shapes (#V by 3 each).
inline double largestDistance(const Positions& a, const Positions& b) { return (a - b).rowwise().norm().maxCoeff(); }

/// The rotation R maximizing tr(R·S) (Kabsch: R = V·D·Uᵀ from the SVD S = U·Σ·Vᵀ, D fixing det R = +1). With
/// `inThePlaneZ`, for a problem in the plane z = 0, the rotation about z that does so (a two-dimensional ARAP's fit,
/// the reflection fixed in the plane).
inline Eigen::Matrix3d closestRotation(const Eigen::Matrix3d& S, bool inThePlaneZ) {
  if (inThePlaneZ) {
    const Eigen::Matrix2d S2 = S.topLeftCorner<2, 2>();
    Eigen::JacobiSVD<Eigen::Matrix2d> svd(S2, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix2d D = Eigen::Matrix2d::Identity();
    D(1, 1) = (svd.matrixV() * svd.matrixU().transpose()).determinant();
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    R.topLeftCorner<2, 2>() = svd.matrixV() * D * svd.matrixU().transpose();
    return R;
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant();
  return svd.matrixV() * D * svd.matrixU().transpose();
}

/// Closed, open, flat and curved meshes of a few hundred vertices.
inline std::vector<NamedMesh> meshFamily() {
  return {{"box", makeBox({30, 150, 30}, {3, 12, 3})},
          {"cylinder", makeCylinder(1.0, 4.0, 16, 10, 3)},
          {"grid", makeGrid(2.0, 10)},
          {"icosphere", makeIcosphere(2)}};
}

}  // namespace arap::test
