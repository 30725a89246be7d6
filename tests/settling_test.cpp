// The solver with its default settings on the demo scenes of data/ and the real meshes of ../shared/data/meshes: the
// acceleration settles where the plain iteration does, the rest pose holds, the acceleration settles the hard cases
// in a tenth of the plain iteration's steps, and "converged" means within tolerance of the settled shape. The tests
// on the shared meshes skip when they are absent.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "arap/mesh_io.h"
#include "arap/scene.h"
#include "arap/selection_io.h"
#include "arap/solver.h"
#include "test_meshes.h"
#include "test_support.h"

namespace arap {
namespace {

using test::largestDistance;

// The rest pose must hold to this fraction of the diagonal (the promise; it holds to ~1e-14).
constexpr double kRestPoseHeld = 1e-9;
// A converged result must be within this many tolerances of the settled shape.
constexpr double kConvergedWithin = 2.0;
// The tolerance of the reference runs: the settled shape, far closer than any tolerance tested.
constexpr double kReferenceTolerance = 1e-9;
// Energies equal to round-off (the solver's own line search allows the same).
constexpr double kEnergyRoundOff = 1e-12;

struct Problem {
  std::string name;
  Positions rest;
  Triangles triangles;
  Constraints constraints;
};

// The lowest 10% of the vertices along `axis` fixed, the highest 10% a handle that does not move.
Constraints restScene(const Positions& p, int axis) {
  std::vector<int> order(static_cast<std::size_t>(p.rows()));
  for (int v = 0; v < p.rows(); ++v) order[v] = v;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return p(a, axis) < p(b, axis); });
  const auto tenth = static_cast<std::ptrdiff_t>(std::max<Eigen::Index>(1, p.rows() / 10));
  Constraints c;
  c.stable.assign(order.begin(), order.begin() + tenth);
  HandleGroup top;
  top.vertices.assign(order.end() - tenth, order.end());
  c.handles.push_back(top);
  return c;
}

TEST(SettlingOnSharedMeshes, TheDefaultsHoldTheRestPoseOfEveryMesh) {
  ARAP_REQUIRE_SHARED_MESH(anyMesh, "bar2.off");
  const std::filesystem::path folder = std::filesystem::path(anyMesh).parent_path();
  std::vector<std::filesystem::path> meshes;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string extension = entry.path().extension().string();
    if (extension == ".off" || extension == ".obj") meshes.push_back(entry.path());
  }
  std::sort(meshes.begin(), meshes.end());
  ASSERT_GE(meshes.size(), 20u);
  for (const auto& path : meshes) {
    const LoadedMesh loaded = readMesh(path);
    const Positions rest = loaded.mesh.positions;
    ArapSolver solver(rest, loaded.mesh.triangles);
    for (const int axis : {1, 0}) {
      solver.setConstraints(restScene(rest, axis));
      solver.resetToRest();
      const SolveReport report = solver.solve();
      const double drift = largestDistance(solver.positions(), rest) / boundingBoxDiagonal(rest);
      EXPECT_LE(drift, kRestPoseHeld) << path.filename() << " along axis " << axis;
      EXPECT_TRUE(report.converged) << path.filename() << " along axis " << axis;
    }
  }
}

// The acceleration must settle where the plain iteration settles, not in another valley of the energy (longer steps
// can carry an iterate over a ridge): on the demo scenes the project ships, both energies. (The sphere's plain
// iteration takes 14,000 to 19,000 steps to settle to 1e-7: too long for a test.)
TEST(SettlingOnDemoScenes, TheAccelerationFindsThePlainIterationsShape) {
  for (const char* name : {"bar", "cylinder", "grid"}) {
    const std::filesystem::path scenePath = std::filesystem::path(ARAP_DATA_DIR) / (std::string(name) + ".json");
    const Scene scene = readScene(scenePath);
    const LoadedMesh loaded = readMesh(*scene.mesh);
    const Positions rest = loaded.mesh.positions;
    for (const Energy energy : {Energy::SpokesAndRims, Energy::Spokes}) {
      Positions shapes[3];
      double energies[3];
      for (const Acceleration acceleration : {Acceleration::None, Acceleration::Lbfgs, Acceleration::Anderson}) {
        SolverOptions options;
        options.energy = energy;
        options.acceleration = acceleration;
        options.tolerance = 1e-7;
        options.maxIterations = 30000;
        ArapSolver solver(rest, loaded.mesh.triangles, options);
        solver.setConstraints(scene.constraints);
        const SolveReport report = solver.solve();
        const int k = static_cast<int>(acceleration);
        ASSERT_TRUE(report.converged) << name << " " << toString(acceleration);
        shapes[k] = solver.positions();
        energies[k] = report.perIteration.back().energy;
      }
      for (const Acceleration acceleration : {Acceleration::Lbfgs, Acceleration::Anderson}) {
        const int k = static_cast<int>(acceleration);
        const std::string what =
            std::string(name) + " with " + std::string(toString(energy)) + ", " + std::string(toString(acceleration));
        EXPECT_NEAR(energies[k], energies[0], 1e-9 * std::abs(energies[0])) << what;
        EXPECT_LE(largestDistance(shapes[k], shapes[0]), 1e-5 * boundingBoxDiagonal(rest)) << what;
      }
    }
  }
}

TEST(SettlingOnSharedMeshes, NegativeWeightsUnderTheSpokesEnergyAreCountedInAWarning) {
  ARAP_REQUIRE_SHARED_MESH(koala, "koala_50k.obj");
  const LoadedMesh loaded = readMesh(koala);
  const Positions rest = loaded.mesh.positions;
  SolverOptions options;
  options.energy = Energy::Spokes;
  options.maxIterations = 30;
  ArapSolver spokes(rest, loaded.mesh.triangles, options);
  spokes.setConstraints(restScene(rest, 1));
  ASSERT_FALSE(spokes.warnings().empty());
  const std::string& warning = spokes.warnings().front();
  EXPECT_NE(warning.find("edges have a negative weight"), std::string::npos) << warning;
  EXPECT_NE(warning.find("spokes-and-rims"), std::string::npos) << warning;
  EXPECT_NE(warning.find("clamped"), std::string::npos) << warning;
  // The koala is one of the meshes that drifts under it (the reason for the warning).
  spokes.solve();
  EXPECT_GT(largestDistance(spokes.positions(), rest) / boundingBoxDiagonal(rest), 1e-3);
  // Neither the default energy nor clamped weights warn.
  ArapSolver defaults(rest, loaded.mesh.triangles);
  defaults.setConstraints(restScene(rest, 1));
  EXPECT_TRUE(defaults.warnings().empty());
  options.weights = Weighting::Clamped;
  ArapSolver clamped(rest, loaded.mesh.triangles, options);
  clamped.setConstraints(restScene(rest, 1));
  EXPECT_TRUE(clamped.warnings().empty());
}

// The survey's case `name` (survey_NAME.off with its .sel and .def), or nullopt when the shared meshes are absent.
std::optional<Problem> surveyProblem(const std::string& name) {
  const auto mesh = test::sharedMeshPath("survey_" + name + ".off");
  if (!mesh) return std::nullopt;
  const std::string base = mesh->substr(0, mesh->size() - 4);
  const LoadedMesh loaded = readMesh(*mesh);
  const Positions& rest = loaded.mesh.positions;
  return Problem{"survey_" + name, rest, loaded.mesh.triangles,
                 readSurveyConstraints(base + ".sel", base + ".def", static_cast<int>(rest.rows()))};
}

// Hard cases: real meshes on which the plain iteration needs over 1,000 steps (src/bench/scenes, and the survey's
// cactus). The benchmark's fourth, armadillo_15k_hand, needs 2,700 plain steps of 15K vertices: it is measured by
// `src/bench/run.sh` (the time-to-settle table), not here, where it would take half a minute.
std::vector<Problem> hardProblems() {
  std::vector<Problem> problems;
  const std::filesystem::path scenes = std::filesystem::path(ARAP_BENCH_SCENES_DIR);
  for (const char* name : {"knight_pull", "cactus_small_pull"}) {
    const Scene scene = readScene(scenes / (std::string(name) + ".json"));
    const auto mesh = test::sharedMeshPath(scene.mesh->filename().string());
    if (!mesh) return {};
    const LoadedMesh loaded = readMesh(*mesh);
    problems.push_back({name, loaded.mesh.positions, loaded.mesh.triangles, scene.constraints});
  }
  const std::optional<Problem> cactus = surveyProblem("cactus");
  if (!cactus) return {};
  problems.push_back(*cactus);
  return problems;
}

// The settled shape: the default solver run to kReferenceTolerance, whose plain step at the end is checked.
Positions settledShape(const Problem& problem, SolverOptions options) {
  options.tolerance = kReferenceTolerance;
  options.maxIterations = 5000;
  ArapSolver solver(problem.rest, problem.triangles, options);
  solver.setConstraints(problem.constraints);
  const SolveReport report = solver.solve();
  EXPECT_TRUE(report.converged) << problem.name;
  return solver.positions();
}

// Iterations until the result is within `within` × diagonal of `settled` (the cap + 1 if never).
int iterationsToCome(const Problem& problem, const SolverOptions& options, const Positions& settled, double within) {
  ArapSolver solver(problem.rest, problem.triangles, options);
  solver.setConstraints(problem.constraints);
  const double limit = within * boundingBoxDiagonal(problem.rest);
  int reached = options.maxIterations + 1;
  double previousEnergy = std::numeric_limits<double>::infinity();
  solver.solve([&](int iteration, const IterationStats& stats, const Positions& positions) {
    EXPECT_LE(stats.energy, previousEnergy + kEnergyRoundOff * std::abs(previousEnergy))
        << problem.name << " " << toString(options.acceleration) << " iteration " << iteration;
    previousEnergy = stats.energy;
    if (largestDistance(positions, settled) <= limit) reached = iteration;
    return reached > options.maxIterations;
  });
  return reached;
}

TEST(SettlingOnSharedMeshes, TheAccelerationSettlesTheHardCasesInATenthOfThePlainIterations) {
  const std::vector<Problem> problems = hardProblems();
  if (problems.empty()) GTEST_SKIP() << "../shared/data/meshes is absent; skipping this test.";
  SolverOptions paper;  // The paper's energy, as the peers run it.
  paper.energy = Energy::Spokes;
  for (const SolverOptions& base : {SolverOptions{}, paper}) {
    for (const Problem& problem : problems) {
      const std::string what = problem.name + " with " + std::string(toString(base.energy));
      const Positions settled = settledShape(problem, base);
      SolverOptions plain = base;
      plain.acceleration = Acceleration::None;
      plain.tolerance = 0;
      plain.maxIterations = 10000;
      const int plainCount = iterationsToCome(problem, plain, settled, 1e-4);
      SolverOptions accelerated = base;
      accelerated.tolerance = 0;
      const int acceleratedCount = iterationsToCome(problem, accelerated, settled, 1e-4);
      RecordProperty(what + " plain", plainCount);
      RecordProperty(what + " lbfgs", acceleratedCount);
      // Every case is hard for the plain iteration with the spokes energy; spokes-and-rims eases the knight.
      if (base.energy == Energy::Spokes) {
        EXPECT_GT(plainCount, 1000) << what;
      }
      if (plainCount > 1000) {
        EXPECT_LE(acceleratedCount * 10, plainCount) << what;
      }
    }
  }
}

TEST(SettlingOnSharedMeshes, AConvergedResultIsWithinTwiceItsToleranceOfTheSettledShape) {
  const std::vector<Problem> problems = hardProblems();
  if (problems.empty()) GTEST_SKIP() << "../shared/data/meshes is absent; skipping this test.";
  for (const Problem& problem : problems) {
    const Positions settled = settledShape(problem, SolverOptions{});
    const double diagonal = boundingBoxDiagonal(problem.rest);
    for (const Acceleration acceleration : {Acceleration::Lbfgs, Acceleration::None}) {
      for (const double tolerance : {1e-3, 1e-4, 1e-5}) {
        // The plain iteration takes thousands of steps: once, at the default tolerance.
        if (acceleration == Acceleration::None && tolerance != 1e-4) continue;
        SolverOptions options;
        options.acceleration = acceleration;
        options.tolerance = tolerance;
        options.maxIterations = acceleration == Acceleration::None ? 20000 : 1000;
        ArapSolver solver(problem.rest, problem.triangles, options);
        solver.setConstraints(problem.constraints);
        const SolveReport report = solver.solve();
        const std::string what = problem.name + " " + std::string(toString(acceleration)) + " at " +
                                 std::to_string(tolerance);
        ASSERT_TRUE(report.converged) << what;
        EXPECT_LE(report.settledDistance, tolerance * diagonal) << what;
        EXPECT_LE(largestDistance(solver.positions(), settled), kConvergedWithin * tolerance * diagonal) << what;
      }
    }
  }
}

// The smoothed rotations' acceleration (Anderson's) on the survey's cylinder bend, where the plain iteration takes
// thousands of steps: a converged result is within twice its tolerance of the plain iteration's settled shape, and
// reached in a tenth of the plain iteration's steps to the same tolerance. (At 1e-4 the contraction rate seen so far
// is still low, 0.9946 against the 0.9988 it reaches, for the plain iteration too: its result is 1.3 tolerances
// away, the accelerated one 2.2.)
TEST(SettlingOnSharedMeshes, TheSmoothedRotationsSettleWhereThePlainIterationSettles) {
  const std::optional<Problem> cylinder = surveyProblem("cylinder");
  if (!cylinder) GTEST_SKIP() << "../shared/data/meshes is absent; skipping this test.";
  const Problem& problem = *cylinder;
  const double diagonal = boundingBoxDiagonal(problem.rest);
  SolverOptions plain;
  plain.energy = Energy::SmoothedRotations;
  plain.acceleration = Acceleration::None;
  plain.tolerance = 1e-7;
  plain.maxIterations = 20000;
  ArapSolver settled(problem.rest, problem.triangles, plain);
  settled.setConstraints(problem.constraints);
  const SolveReport plainReport = settled.solve();
  ASSERT_TRUE(plainReport.converged);
  for (const double tolerance : {1e-5, 1e-6}) {
    SolverOptions options;
    options.energy = Energy::SmoothedRotations;
    options.tolerance = tolerance;
    ArapSolver solver(problem.rest, problem.triangles, options);
    solver.setConstraints(problem.constraints);
    const SolveReport report = solver.solve();
    const std::string what = "at " + std::to_string(tolerance);
    ASSERT_TRUE(report.converged) << what;
    EXPECT_LE(largestDistance(solver.positions(), settled.positions()), kConvergedWithin * tolerance * diagonal)
        << what;
  }
  SolverOptions accelerated = plain;
  accelerated.acceleration = Acceleration::Lbfgs;
  ArapSolver solver(problem.rest, problem.triangles, accelerated);
  solver.setConstraints(problem.constraints);
  const SolveReport report = solver.solve();
  ASSERT_TRUE(report.converged);
  RecordProperty("plain", plainReport.iterations);
  RecordProperty("accelerated", report.iterations);
  EXPECT_LE(report.iterations * 10, plainReport.iterations);
}

}  // namespace
}  // namespace arap
