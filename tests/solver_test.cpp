#include "arap/solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "arap/errors.h"
#include "test_meshes.h"

namespace arap {
namespace {

// Relative agreement expected between two exact solvers of the same well-conditioned system.
constexpr double kSolverAgreement = 1e-9;
// The energy may "rise" by round-off once it has converged to near zero.
constexpr double kEnergyRoundOff = 1e-10;

// Bottom vertices stable, top vertices a handle group moved by `motion`; "bottom"/"top" along `axis`.
Constraints bottomAndTop(const Positions& p, int axis, const HandleMotion& motion, double band = 0.1) {
  const double lo = p.col(axis).minCoeff();
  const double hi = p.col(axis).maxCoeff();
  Constraints c;
  HandleGroup top;
  for (int v = 0; v < p.rows(); ++v) {
    if (p(v, axis) <= lo + band * (hi - lo)) c.stable.push_back(v);
    if (p(v, axis) >= hi - band * (hi - lo)) top.vertices.push_back(v);
  }
  top.motion = motion;
  c.handles.push_back(top);
  return c;
}

HandleMotion bend(double degrees, const Eigen::Vector3d& translation) {
  HandleMotion motion;
  motion.linear = HandleMotion::rotationAboutAxis({0, 0, 1}, degrees);
  motion.translation = translation;
  return motion;
}

double scaleOf(const MeshData& mesh) { return boundingBoxDiagonal(mesh.positions); }

// Constraints that move every constrained vertex of `mesh` by one rigid motion, and the whole mesh so moved.
std::pair<Constraints, Positions> rigidlyMoved(const MeshData& mesh) {
  HandleMotion motion;
  motion.linear = HandleMotion::rotationAboutAxis({1, 2, 3}, 40);
  motion.center = Eigen::Vector3d::Zero();
  motion.translation = Eigen::Vector3d(1, -2, 0.5) * scaleOf(mesh);
  Constraints c = bottomAndTop(mesh.positions, 1, motion);
  c.handles[0].vertices.insert(c.handles[0].vertices.end(), c.stable.begin(), c.stable.end());
  c.stable.clear();
  const Positions moved = ((mesh.positions * motion.linear.transpose()).rowwise() + motion.translation.transpose());
  return {c, moved};
}

TEST(ArapSolver, KeepsARigidMotionOfEveryHandleExactlyWithZeroEnergy) {
  for (const auto& [name, mesh] : test::meshFamily()) {
    const auto [c, expected] = rigidlyMoved(mesh);
    SolverOptions options;
    options.tolerance = 0;
    options.maxIterations = 5;
    ArapSolver solver(mesh.positions, mesh.triangles, options);
    solver.setConstraints(c);
    solver.setPositions(expected);
    const SolveReport report = solver.solve();
    EXPECT_LT((solver.positions() - expected).cwiseAbs().maxCoeff(), 1e-12 * scaleOf(mesh)) << name;
    EXPECT_LT(report.perIteration.back().energy, 1e-20 * scaleOf(mesh) * scaleOf(mesh)) << name;
  }
}

TEST(ArapSolver, ConvergesToARigidMotionOfEveryHandleFromTheRestPose) {
  for (const auto& [name, mesh] : test::meshFamily()) {
    const auto [c, expected] = rigidlyMoved(mesh);
    SolverOptions options;
    options.tolerance = 1e-9;
    options.maxIterations = 2000;
    ArapSolver solver(mesh.positions, mesh.triangles, options);
    solver.setConstraints(c);
    const SolveReport report = solver.solve();
    EXPECT_TRUE(report.converged) << name;
    EXPECT_LT((solver.positions() - expected).cwiseAbs().maxCoeff(), 1e-6 * scaleOf(mesh)) << name;
  }
}

TEST(ArapSolver, EnergyNeverRisesAndConstrainedRowsLandExactly) {
  for (const auto& [name, mesh] : test::meshFamily()) {
    for (const Energy energy : {Energy::Spokes, Energy::SpokesAndRims, Energy::Elements, Energy::SmoothedRotations}) {
      for (const Weighting weights : {Weighting::Cotangent, Weighting::Clamped, Weighting::Uniform}) {
        SolverOptions options;
        options.energy = energy;
        options.weights = weights;
        options.tolerance = 0;
        options.maxIterations = 15;
        const Constraints c = bottomAndTop(mesh.positions, 1, bend(60, Eigen::Vector3d(0.3, -0.2, 0.1) * scaleOf(mesh)));
        ArapSolver solver(mesh.positions, mesh.triangles, options);
        solver.setConstraints(c);
        const SolveReport report = solver.solve();
        const std::string what = name + " " + std::string(toString(energy)) + " " + std::string(toString(weights));
        ASSERT_EQ(report.iterations, 15) << what;
        for (int k = 1; k < report.iterations; ++k) {
          EXPECT_LE(report.perIteration[k].energy,
                    report.perIteration[k - 1].energy * (1 + 1e-12) + kEnergyRoundOff)
              << what << " iteration " << k + 1;
        }
        const Positions targets = c.targets(mesh.positions);
        const auto ids = c.constrainedVertices();
        for (std::size_t r = 0; r < ids.size(); ++r) {
          EXPECT_EQ(solver.positions().row(ids[r]), targets.row(static_cast<Eigen::Index>(r))) << what;
        }
        EXPECT_TRUE(solver.positions().allFinite()) << what;
      }
    }
  }
}

TEST(ArapSolver, BackendsAgree) {
  for (const auto& [name, mesh] : test::meshFamily()) {
    for (const Energy energy : {Energy::Spokes, Energy::SpokesAndRims, Energy::Elements, Energy::SmoothedRotations}) {
      Positions results[2];
      for (const Backend backend : {Backend::LU, Backend::Cholesky}) {
        SolverOptions options;
        options.backend = backend;
        options.energy = energy;
        options.tolerance = 0;
        options.maxIterations = 10;
        deform(mesh.positions, mesh.triangles, bottomAndTop(mesh.positions, 1, bend(45, {0, 0, 0})), options,
               results[backend == Backend::LU ? 0 : 1]);
      }
      EXPECT_LT((results[0] - results[1]).cwiseAbs().maxCoeff(), kSolverAgreement * scaleOf(mesh)) << name;
    }
  }
}

TEST(ArapSolver, BackendsAgreeOnAMeshLargeEnoughForTheParallelSolve) {
  // Over 20,000 free vertices, so the Cholesky backend sweeps subtrees of its factor on several threads.
  const MeshData bar = makeBox({1, 5, 1}, {36, 180, 36});
  Positions results[2];
  for (const Backend backend : {Backend::LU, Backend::Cholesky}) {
    SolverOptions options;
    options.backend = backend;
    options.tolerance = 0;
    options.maxIterations = 3;
    deform(bar.positions, bar.triangles, bottomAndTop(bar.positions, 1, bend(45, {0.5, 0, 0}), 0.02), options,
           results[backend == Backend::LU ? 0 : 1]);
  }
  EXPECT_LT((results[0] - results[1]).cwiseAbs().maxCoeff(), kSolverAgreement * scaleOf(bar));
}

// An independent, dense implementation of the paper's iteration, for comparison (for a flat mesh moved in its
// plane, with the rotations fitted in the plane, as a two-dimensional ARAP fits them).
class DenseReferenceArap {
 public:
  DenseReferenceArap(const MeshData& mesh, const Constraints& c) : mesh_(mesh) {
    const auto n = mesh.positions.rows();
    W_ = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
      for (int k = 0; k < 3; ++k) {
        const int o = mesh.triangles(f, k), i = mesh.triangles(f, (k + 1) % 3), j = mesh.triangles(f, (k + 2) % 3);
        const Eigen::Vector3d a = (mesh.positions.row(i) - mesh.positions.row(o)).transpose();
        const Eigen::Vector3d b = (mesh.positions.row(j) - mesh.positions.row(o)).transpose();
        const double angle = std::acos(a.normalized().dot(b.normalized()));
        W_(i, j) += 0.5 / std::tan(angle);
        W_(j, i) += 0.5 / std::tan(angle);
      }
    }
    const Eigen::MatrixXd L = Eigen::MatrixXd(W_.rowwise().sum().asDiagonal()) - W_;
    const auto ids = c.constrainedVertices();
    const Positions targets = c.targets(mesh.positions);
    for (std::size_t r = 0; r < ids.size(); ++r) fixed_[ids[r]] = targets.row(static_cast<Eigen::Index>(r));
    for (int v = 0; v < n; ++v) {
      if (!fixed_.count(v)) free_.push_back(v);
    }
    Eigen::MatrixXd Lff(free_.size(), free_.size());
    for (std::size_t a = 0; a < free_.size(); ++a) {
      for (std::size_t b = 0; b < free_.size(); ++b) Lff(a, b) = L(free_[a], free_[b]);
    }
    factor_.compute(Lff);
    current_ = mesh.positions;
    for (const auto& [v, target] : fixed_) current_.row(v) = target;
    inThePlaneZ_ = mesh.positions.col(2).cwiseAbs().maxCoeff() == 0 && current_.col(2).cwiseAbs().maxCoeff() == 0;
  }

  const Positions& iterate() {
    const auto n = mesh_.positions.rows();
    const Positions& p = mesh_.positions;
    std::vector<Eigen::Matrix3d> R(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
      for (int j = 0; j < n; ++j) {
        if (W_(i, j) != 0) S += W_(i, j) * (p.row(i) - p.row(j)).transpose() * (current_.row(i) - current_.row(j));
      }
      R[i] = test::closestRotation(S, inThePlaneZ_);
    }
    Eigen::MatrixXd b(free_.size(), 3);
    for (std::size_t a = 0; a < free_.size(); ++a) {
      const int i = free_[a];
      Eigen::Vector3d bi = Eigen::Vector3d::Zero();
      for (int j = 0; j < n; ++j) {
        if (W_(i, j) == 0) continue;
        bi += 0.5 * W_(i, j) * (R[i] + R[j]) * (p.row(i) - p.row(j)).transpose();
        if (fixed_.count(j)) bi += W_(i, j) * fixed_.at(j).transpose();
      }
      b.row(static_cast<Eigen::Index>(a)) = bi.transpose();
    }
    const Eigen::MatrixXd x = factor_.solve(b);
    for (std::size_t a = 0; a < free_.size(); ++a) current_.row(free_[a]) = x.row(static_cast<Eigen::Index>(a));
    return current_;
  }

 private:
  const MeshData& mesh_;
  Eigen::MatrixXd W_;
  std::map<int, Eigen::RowVector3d> fixed_;
  std::vector<int> free_;
  Eigen::LDLT<Eigen::MatrixXd> factor_;
  Positions current_;
  bool inThePlaneZ_ = false;  // A flat mesh moved in its plane: rotations are fitted in the plane.
};

TEST(ArapSolver, MatchesADenseReferenceIterationByIteration) {
  const auto family = test::meshFamily();
  for (const auto& [name, mesh] : family) {
    const Constraints c = bottomAndTop(mesh.positions, 1, bend(70, Eigen::Vector3d(0.2, -0.1, 0) * scaleOf(mesh)));
    DenseReferenceArap reference(mesh, c);
    SolverOptions options;  // The paper's iteration, which the reference implements.
    options.energy = Energy::Spokes;
    options.acceleration = Acceleration::None;
    options.tolerance = 0;
    options.maxIterations = 8;
    ArapSolver solver(mesh.positions, mesh.triangles, options);
    solver.setConstraints(c);
    solver.solve([&](int iteration, const IterationStats&, const Positions& positions) {
      const Positions& expected = reference.iterate();
      EXPECT_LT((positions - expected).cwiseAbs().maxCoeff(), kSolverAgreement * scaleOf(mesh))
          << name << " iteration " << iteration;
      return true;
    });
  }
}

TEST(ArapSolver, NoConstraintGivesBackTheInput) {
  const MeshData box = makeBox({1, 2, 3}, {2, 3, 4});
  ArapSolver solver(box.positions, box.triangles);
  solver.setConstraints(Constraints{});
  const SolveReport report = solver.solve();
  EXPECT_TRUE(report.converged);
  EXPECT_EQ(report.iterations, 0);
  EXPECT_EQ(solver.positions(), box.positions);
}

TEST(ArapSolver, HoldsAComponentWithoutConstraintsWhereItIsAndSaysSo) {
  const MeshData a = makeBox({1, 4, 1}, {2, 6, 2});
  MeshData both;
  both.positions.resize(2 * a.positions.rows(), 3);
  both.positions << a.positions, (a.positions.rowwise() + Eigen::RowVector3d(5, 0, 0));
  both.triangles.resize(2 * a.triangles.rows(), 3);
  both.triangles << a.triangles, (a.triangles.array() + static_cast<int>(a.positions.rows())).matrix();
  // Constrain the first box only.
  Constraints c = bottomAndTop(a.positions, 1, bend(30, {0.5, 0, 0}));
  ArapSolver solver(both.positions, both.triangles);
  solver.setConstraints(c);
  ASSERT_EQ(solver.warnings().size(), 1u);
  EXPECT_NE(solver.warnings()[0].find("no constrained vertex"), std::string::npos) << solver.warnings()[0];
  solver.solve();
  EXPECT_TRUE(solver.positions().allFinite());
  const auto second = solver.positions().bottomRows(a.positions.rows());
  EXPECT_EQ(second, both.positions.bottomRows(a.positions.rows()));
  EXPECT_GT((solver.positions().topRows(a.positions.rows()) - a.positions).norm(), 0.1);
}

TEST(ArapSolver, NumberingTheVerticesDifferentlyOnlyRenumbersTheResult) {
  // The solver keeps its arrays in a numbering of its own (spatially ordered); nothing of it may show. Two boxes, the
  // second left unconstrained, with their vertices shuffled: the result, the energies and the warning must be those
  // of the unshuffled mesh, renumbered.
  const MeshData a = makeBox({1, 4, 1}, {3, 8, 3});
  const auto n = static_cast<int>(a.positions.rows());
  MeshData both;
  both.positions.resize(2 * n, 3);
  both.positions << a.positions, (a.positions.rowwise() + Eigen::RowVector3d(5, 0, 0));
  both.triangles.resize(2 * a.triangles.rows(), 3);
  both.triangles << a.triangles, (a.triangles.array() + n).matrix();
  const Constraints c = bottomAndTop(a.positions, 1, bend(50, {0.5, -0.3, 0.2}));

  std::vector<int> shuffled(static_cast<std::size_t>(2 * n));  // Vertex v is shuffled[v] in the shuffled mesh.
  std::iota(shuffled.begin(), shuffled.end(), 0);
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(31));
  MeshData other;
  other.positions.resize(2 * n, 3);
  for (int v = 0; v < 2 * n; ++v) other.positions.row(shuffled[v]) = both.positions.row(v);
  other.triangles = both.triangles.unaryExpr([&](int v) { return shuffled[v]; });
  Constraints d = c;
  for (int& v : d.stable) v = shuffled[v];
  for (int& v : d.handles[0].vertices) v = shuffled[v];

  SolverOptions options;
  options.maxIterations = 15;
  options.tolerance = 0;
  ArapSolver solver(both.positions, both.triangles, options);
  ArapSolver shuffledSolver(other.positions, other.triangles, options);
  solver.setConstraints(c);
  shuffledSolver.setConstraints(d);
  const SolveReport report = solver.solve();
  const SolveReport shuffledReport = shuffledSolver.solve();
  ASSERT_EQ(report.iterations, shuffledReport.iterations);
  for (int k = 0; k < report.iterations; ++k) {
    const double energy = report.perIteration[k].energy;
    EXPECT_NEAR(shuffledReport.perIteration[k].energy, energy, 1e-12 * std::abs(energy)) << "iteration " << k + 1;
  }
  double farthest = 0;
  for (int v = 0; v < 2 * n; ++v) {
    farthest = std::max(farthest, (shuffledSolver.positions().row(shuffled[v]) - solver.positions().row(v)).norm());
  }
  EXPECT_LT(farthest, 1e-12 * scaleOf(both));
  const Positions targets = d.targets(other.positions);
  const std::vector<int> constrained = d.constrainedVertices();
  for (std::size_t k = 0; k < constrained.size(); ++k) {
    EXPECT_EQ(shuffledSolver.positions().row(constrained[k]), targets.row(static_cast<Eigen::Index>(k)));
  }
  // The warning names a vertex of the unconstrained box, in the shuffled mesh's own numbering.
  ASSERT_EQ(shuffledSolver.warnings().size(), 1u);
  const std::string& warning = shuffledSolver.warnings()[0];
  const int named = std::stoi(warning.substr(warning.find("vertex ") + 7));
  const int original = static_cast<int>(std::find(shuffled.begin(), shuffled.end(), named) - shuffled.begin());
  EXPECT_GE(original, n) << warning;
}

TEST(ArapSolver, ToleranceZeroRunsExactlyTheCap) {
  const MeshData box = makeBox({1, 4, 1}, {2, 6, 2});
  SolverOptions options;
  options.tolerance = 0;
  options.maxIterations = 7;
  Positions result;
  const SolveReport report =
      deform(box.positions, box.triangles, bottomAndTop(box.positions, 1, bend(0, {0, 0, 0})), options, result);
  EXPECT_EQ(report.iterations, 7);  // Even though nothing moves at all.
  EXPECT_FALSE(report.converged);
}

TEST(ArapSolver, MovingTargetsDoesNotRefactorAndWarmStartsFromTheLastResult) {
  const MeshData box = makeBox({1, 4, 1}, {2, 8, 2});
  SolverOptions options;
  options.tolerance = 1e-6;
  options.maxIterations = 500;
  ArapSolver solver(box.positions, box.triangles, options);
  Constraints c = bottomAndTop(box.positions, 1, bend(20, {0.2, 0, 0}));
  solver.setConstraints(c);
  const SolveReport first = solver.solve();
  EXPECT_TRUE(first.converged);
  EXPECT_EQ(solver.precomputeTimings().factorizations, 1);

  // The same targets again: already converged, so one iteration suffices.
  solver.setConstraints(c);
  EXPECT_EQ(solver.solve().iterations, 1);

  // A small further move only changes the targets and converges faster than from scratch.
  c.handles[0].motion = bend(25, {0.25, 0, 0});
  solver.setConstraints(c);
  const SolveReport warm = solver.solve();
  EXPECT_EQ(solver.precomputeTimings().factorizations, 1);
  EXPECT_TRUE(warm.converged);
  ArapSolver cold(box.positions, box.triangles, options);
  cold.setConstraints(c);
  EXPECT_LT(warm.iterations, cold.solve().iterations);
  EXPECT_LT((cold.positions() - solver.positions()).cwiseAbs().maxCoeff(), 1e-3);

  // A different constrained set refactors.
  c.stable.pop_back();
  solver.setConstraints(c);
  EXPECT_EQ(solver.precomputeTimings().factorizations, 2);
}

TEST(ArapSolver, ScaledMeshGivesTheScaledResult) {
  const MeshData box = makeBox({1, 4, 1}, {2, 8, 2});
  SolverOptions options;
  options.tolerance = 0;
  options.maxIterations = 20;
  Positions reference;
  const Constraints unit = bottomAndTop(box.positions, 1, bend(90, {0.5, -0.5, 0}));
  deform(box.positions, box.triangles, unit, options, reference);
  for (const double scale : {1e-6, 1e6}) {
    Constraints scaled = unit;
    scaled.handles[0].motion.translation *= scale;
    Positions result;
    deform(box.positions * scale, box.triangles, scaled, options, result);
    EXPECT_LT((result / scale - reference).cwiseAbs().maxCoeff(), 1e-9) << "scale " << scale;
  }
}

TEST(ArapSolver, StaysFiniteWhenAHandleTurnsHalfway) {
  for (const auto& [name, mesh] : test::meshFamily()) {
    HandleMotion motion;
    motion.linear = HandleMotion::rotationAboutAxis({0, 1, 0}, 180);
    Positions result;
    SolverOptions options;
    options.maxIterations = 30;
    const SolveReport report = deform(mesh.positions, mesh.triangles, bottomAndTop(mesh.positions, 1, motion), options,
                                      result);
    EXPECT_TRUE(result.allFinite()) << name;
    for (const auto& stats : report.perIteration) EXPECT_TRUE(std::isfinite(stats.energy)) << name;
  }
}

TEST(ArapSolver, RefusesInvalidConstraintsAndKeepsItsState) {
  const MeshData box = makeBox({1, 1, 1}, {1, 1, 1});
  ArapSolver solver(box.positions, box.triangles);
  Constraints c;
  c.stable = {0};
  solver.setConstraints(c);
  Constraints bad;
  bad.stable = {99};
  try {
    solver.setConstraints(bad, "bad.json");
    FAIL() << "an id out of range was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("bad.json"), std::string::npos);
  }
  EXPECT_EQ(solver.precomputeTimings().factorizations, 1);
  EXPECT_NO_THROW(solver.solve());
}

TEST(ArapSolver, RefusesATriangleIndexOutOfRange) {
  MeshData box = makeBox({1, 1, 1}, {1, 1, 1});
  box.triangles(3, 1) = 100;
  EXPECT_THROW(ArapSolver(box.positions, box.triangles), InputError);
}

}  // namespace
}  // namespace arap
