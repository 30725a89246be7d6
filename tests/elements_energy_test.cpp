// The elements energy (one rotation per triangle): against a dense reference of its iteration, and the shapes a
// solver must hold whatever its cells.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <map>
#include <string>
#include <vector>

#include "arap/cotan_weights.h"
#include "arap/primitive_meshes.h"
#include "arap/solver.h"
#include "dense_global_step.h"
#include "test_meshes.h"

namespace arap {
namespace {

// Relative agreement expected between two exact solvers of the same well-conditioned system.
constexpr double kSolverAgreement = 1e-9;

SolverOptions elements(int iterations, Acceleration acceleration = Acceleration::None) {
  SolverOptions options;
  options.energy = Energy::Elements;
  options.acceleration = acceleration;
  options.tolerance = 0;
  options.maxIterations = iterations;
  return options;
}

// The elements iteration written out densely, from its definition: R_f = the rotation closest to
// S_f = Σ_k c_k e_k e'_kᵀ over the triangle's edges (Kabsch, reflection fixed; in the plane for a flat mesh moved
// in its plane), then L x = b with
// b_i = Σ_f Σ_j c^f_ij R_f (p_i − p_j) and the constrained rows eliminated.
class DenseElementsReference {
 public:
  DenseElementsReference(const MeshData& mesh, const Constraints& c)
      : mesh_(mesh),
        corner_(cornerWeights(mesh.positions, mesh.triangles, Weighting::Cotangent)),
        step_(Eigen::MatrixXd(laplacian(mesh.triangles, corner_, static_cast<int>(mesh.positions.rows()))), mesh, c),
        current_(step_.start()) {}

  const Positions& iterate() {
    const Positions& p = mesh_.positions;
    const Triangles& T = mesh_.triangles;
    const std::vector<int>& free = step_.freeVertices();
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(free.size()), 3);
    std::map<int, Eigen::Index> row;
    for (std::size_t a = 0; a < free.size(); ++a) row[free[a]] = static_cast<Eigen::Index>(a);
    for (Eigen::Index f = 0; f < T.rows(); ++f) {
      Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
      for (int k = 0; k < 3; ++k) {
        const int i = T(f, (k + 1) % 3), j = T(f, (k + 2) % 3);
        S += corner_(f, k) * (p.row(i) - p.row(j)).transpose() * (current_.row(i) - current_.row(j));
      }
      const Eigen::Matrix3d R = test::closestRotation(S, step_.inThePlaneZ());
      for (int k = 0; k < 3; ++k) {
        const int i = T(f, (k + 1) % 3), j = T(f, (k + 2) % 3);
        const Eigen::RowVector3d edge = corner_(f, k) * (R * (p.row(i) - p.row(j)).transpose()).transpose();
        if (row.count(i)) b.row(row[i]) += edge;
        if (row.count(j)) b.row(row[j]) -= edge;
      }
    }
    step_.solve(b, current_);
    return current_;
  }

 private:
  const MeshData& mesh_;
  Eigen::MatrixX3d corner_;
  test::DenseGlobalStep step_;
  Positions current_;
};

TEST(ElementsEnergy, MatchesADenseReferenceIterationByIteration) {
  for (const auto& [name, mesh] : test::meshFamily()) {
    const double scale = boundingBoxDiagonal(mesh.positions);
    const Constraints c = test::bottomAndTurnedTop(mesh.positions, 70, Eigen::Vector3d(0.2, -0.1, 0) * scale);
    DenseElementsReference reference(mesh, c);
    ArapSolver solver(mesh.positions, mesh.triangles, elements(8));
    solver.setConstraints(c);
    solver.solve([&](int iteration, const IterationStats&, const Positions& positions) {
      EXPECT_LT((positions - reference.iterate()).cwiseAbs().maxCoeff(), kSolverAgreement * scale)
          << name << " iteration " << iteration;
      return true;
    });
  }
}

TEST(ElementsEnergy, KeepsTheRestPoseAndARigidMotionWithZeroEnergy) {
  for (const auto& [name, mesh] : test::meshFamily()) {
    const double scale = boundingBoxDiagonal(mesh.positions);
    HandleMotion motion;
    motion.linear = HandleMotion::rotationAboutAxis(Eigen::Vector3d(1, 2, 3).normalized(), 40);
    motion.center = Eigen::Vector3d::Zero();
    motion.translation = Eigen::Vector3d(1, -2, 0.5) * scale;
    const Positions moved = (mesh.positions * motion.linear.transpose()).rowwise() + motion.translation.transpose();
    for (const bool atRest : {true, false}) {
      Constraints c = test::bottomAndTurnedTop(mesh.positions, 0, Eigen::Vector3d::Zero());
      if (!atRest) {
        c.handles[0].motion = motion;
        c.handles[0].vertices.insert(c.handles[0].vertices.end(), c.stable.begin(), c.stable.end());
        c.stable.clear();
      }
      const Positions& expected = atRest ? mesh.positions : moved;
      const test::HeldShape held = test::solveFrom(mesh, c, elements(5, Acceleration::Lbfgs), expected);
      EXPECT_LT(held.largestMove, 1e-12 * scale) << name;
      EXPECT_LT(held.lastEnergy, 1e-20 * scale * scale) << name;
      EXPECT_LT(held.energyOfShape, 1e-20 * scale * scale) << name;
    }
  }
}

// In the plane, where the energy is libigl's two-dimensional ARAP and its minimum is well determined. (On a curved
// surface the elements energy leaves every fold along an edge free, so the shape is not: round-off there grows.)
TEST(ElementsEnergy, ScaledMeshGivesTheScaledResult) {
  const MeshData box = makeGrid(2.0, 12);
  for (const Acceleration acceleration : {Acceleration::None, Acceleration::Lbfgs}) {
    Positions reference;
    const Constraints unit = test::bottomAndTurnedTop(box.positions, 60, {0.5, -0.5, 0});
    deform(box.positions, box.triangles, unit, elements(20, acceleration), reference);
    for (const double scale : {1e-6, 1e6}) {
      Constraints scaled = unit;
      scaled.handles[0].motion.translation *= scale;
      Positions result;
      deform(box.positions * scale, box.triangles, scaled, elements(20, acceleration), result);
      EXPECT_LT((result / scale - reference).cwiseAbs().maxCoeff(), 1e-9)
          << "scale " << scale << " " << toString(acceleration);
    }
  }
}

// Both iterations settle on the same shape: L-BFGS minimizes the energy the plain iteration descends.
TEST(ElementsEnergy, PlainAndAcceleratedSettleOnTheSameShape) {
  const MeshData bar = makeGrid(2.0, 16);
  const Constraints c = test::bottomAndTurnedTop(bar.positions, 60, {1, 0, 0});
  Positions shapes[2];
  int iterations[2] = {0, 0};
  for (const Acceleration acceleration : {Acceleration::None, Acceleration::Lbfgs}) {
    SolverOptions options = elements(40000, acceleration);
    options.tolerance = 1e-8;
    ArapSolver solver(bar.positions, bar.triangles, options);
    solver.setConstraints(c);
    const SolveReport report = solver.solve();
    ASSERT_TRUE(report.converged) << toString(acceleration);
    const int k = acceleration == Acceleration::None ? 0 : 1;
    shapes[k] = solver.positions();
    iterations[k] = report.iterations;
  }
  EXPECT_LT(test::largestDistance(shapes[0], shapes[1]), 1e-6 * boundingBoxDiagonal(bar.positions));
  EXPECT_LT(iterations[1], iterations[0]);
}

// Normals follow a rotation per vertex, even though the energy's rotations are the triangles'.
TEST(ElementsEnergy, FittedRotationsAreOnePerVertex) {
  const MeshData box = makeBox({1, 2, 1}, {2, 3, 2});
  HandleMotion motion;
  motion.linear = HandleMotion::rotationAboutAxis({0, 1, 0}, 30);
  const Positions turned = box.positions * motion.linear.transpose();
  ArapSolver solver(box.positions, box.triangles, elements(1));
  const std::vector<Eigen::Matrix3d> rotations = solver.fittedRotations(turned);
  ASSERT_EQ(rotations.size(), static_cast<std::size_t>(box.positions.rows()));
  for (const Eigen::Matrix3d& R : rotations) EXPECT_LT((R - motion.linear).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ElementsEnergy, WarnsOnACurvedSurfaceOnly) {
  const MeshData box = makeBox({1, 2, 1}, {2, 3, 2});
  const MeshData grid = makeGrid(2.0, 4);
  ArapSolver curved(box.positions, box.triangles, elements(1));
  curved.setConstraints(test::bottomAndTurnedTop(box.positions, 10, Eigen::Vector3d::Zero()));
  ASSERT_EQ(curved.warnings().size(), 1u);
  EXPECT_NE(curved.warnings()[0].find("curved surface"), std::string::npos);
  ArapSolver flat(grid.positions, grid.triangles, elements(1));
  flat.setConstraints(test::bottomAndTurnedTop(grid.positions, 10, Eigen::Vector3d::Zero()));
  EXPECT_TRUE(flat.warnings().empty());
  SolverOptions rims = elements(1);
  rims.energy = Energy::SpokesAndRims;
  ArapSolver smooth(box.positions, box.triangles, rims);
  smooth.setConstraints(test::bottomAndTurnedTop(box.positions, 10, Eigen::Vector3d::Zero()));
  EXPECT_TRUE(smooth.warnings().empty());
}

}  // namespace
}  // namespace arap
