// The flatness test, as the solver makes it (solver.cpp): the least principal axis of the centred vertices.

#include "mesh_plane.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace arap::viewer {

namespace {
// Below this a component of a unit normal is rounding from the eigen-solver: zeroing it makes an axis-aligned plane's
// normal an exact axis (far below kFlatTolerance, so no flat mesh stops being flat).
constexpr double kRoundingComponent = 1e-12;
// An "up" projected onto the plane shorter than this is too near the normal to orient the view.
constexpr double kShortUp = 1e-6;
}  // namespace

std::optional<MeshPlane> fitMeshPlane(const Positions& positions) {
  if (positions.rows() < 3) return std::nullopt;
  const double diagonal = boundingBoxDiagonal(positions);
  if (!(diagonal > 0)) return std::nullopt;
  const Eigen::RowVector3d centroid = positions.colwise().mean();
  const Eigen::MatrixX3d centred = positions.rowwise() - centroid;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axes(centred.transpose() * centred);
  Eigen::Vector3d normal = axes.eigenvectors().col(0);
  for (int k = 0; k < 3; ++k) {
    if (std::abs(normal[k]) < kRoundingComponent) normal[k] = 0;
  }
  normal.normalize();
  if ((centred * normal).cwiseAbs().maxCoeff() > kFlatTolerance * diagonal) return std::nullopt;
  Eigen::Index largest = 0;
  normal.cwiseAbs().maxCoeff(&largest);
  if (normal[largest] < 0) normal = -normal;

  MeshPlane plane;
  plane.point = centroid.transpose();
  plane.normal = normal;
  Eigen::Vector3d up = plane.inPlane(Eigen::Vector3d::UnitY());
  if (up.norm() < kShortUp) up = plane.inPlane(Eigen::Vector3d::UnitZ());
  plane.up = plane.inPlane(up.normalized());  // Again: the normalisation's rounding must not leave the plane.
  plane.right = plane.inPlane(plane.up.cross(normal));
  return plane;
}

}  // namespace arap::viewer
