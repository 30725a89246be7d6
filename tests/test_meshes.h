#pragma once
/// A family of small generated meshes that every numerical invariant is checked over, and how far two shapes are
/// apart.

#include <Eigen/SVD>
#include <string>
#include <vector>

#include "arap/constraints.h"
#include "arap/primitive_meshes.h"
#include "arap/solver.h"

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

/// The lowest tenth of `p` along y stable, the highest tenth a handle turned by `degrees` about z and shifted.
inline Constraints bottomAndTurnedTop(const Positions& p, double degrees, const Eigen::Vector3d& shift) {
  const double lo = p.col(1).minCoeff(), hi = p.col(1).maxCoeff();
  Constraints c;
  HandleGroup top;
  for (int v = 0; v < p.rows(); ++v) {
    if (p(v, 1) <= lo + 0.1 * (hi - lo)) c.stable.push_back(v);
    if (p(v, 1) >= hi - 0.1 * (hi - lo)) top.vertices.push_back(v);
  }
  top.motion.linear = HandleMotion::rotationAboutAxis({0, 0, 1}, degrees);
  top.motion.translation = shift;
  c.handles.push_back(top);
  return c;
}

/// A solve started at a shape the constraints should hold: how far it moved, its last iteration's energy and the
/// energy of the shape itself.
struct HeldShape {
  double largestMove = 0;
  double lastEnergy = 0;
  double energyOfShape = 0;
};

/// Solves `mesh` under `c` and `options` from `shape` (#V by 3), which they should hold.
inline HeldShape solveFrom(const MeshData& mesh, const Constraints& c, const SolverOptions& options,
                           const Positions& shape) {
  ArapSolver solver(mesh.positions, mesh.triangles, options);
  solver.setConstraints(c);
  solver.setPositions(shape);
  const SolveReport report = solver.solve();
  return {(solver.positions() - shape).cwiseAbs().maxCoeff(), report.perIteration.back().energy, solver.energy(shape)};
}

/// Closed, open, flat and curved meshes of a few hundred vertices.
inline std::vector<NamedMesh> meshFamily() {
  return {{"box", makeBox({30, 150, 30}, {3, 12, 3})},
          {"cylinder", makeCylinder(1.0, 4.0, 16, 10, 3)},
          {"grid", makeGrid(2.0, 10)},
          {"icosphere", makeIcosphere(2)}};
}

}  // namespace arap::test
