// The solver thread: constraints submitted without blocking are solved in the background and published.

#include "solver_worker.h"

#include <gtest/gtest.h>

#include <chrono>
#include <limits>
#include <thread>

#include "arap/primitive_meshes.h"
#include "arap/volume_mesh.h"

namespace arap::viewer {
namespace {

constexpr double kTargetTolerance = 1e-9;  // Constrained rows land on their targets exactly up to rounding.

bool waitUntilIdle(const SolverWorker& worker) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!worker.idle()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// A bar standing along y (`positions`), its lowest vertices pinned and its highest moved by `shift` along x.
Constraints bentBar(const Positions& positions, double shift) {
  const double bottom = positions.col(1).minCoeff(), height = positions.col(1).maxCoeff();
  Constraints constraints;
  HandleGroup top;
  for (int v = 0; v < positions.rows(); ++v) {
    if (positions(v, 1) <= bottom) constraints.stable.push_back(v);
    if (positions(v, 1) >= height) top.vertices.push_back(v);
  }
  top.motion.translation = Eigen::Vector3d(shift, 0, 0);
  constraints.handles.push_back(top);
  return constraints;
}

TEST(SolverWorker, PublishesTheSolvedShapeOfTheNewestConstraints) {
  const MeshData bar = makeBox({1, 4, 1}, {2, 8, 2});
  SolverWorker worker(bar.positions, bar.triangles, SolverOptions{});
  Constraints constraints = bentBar(bar.positions, 0);
  // Several submissions in a row: only the last one matters.
  for (int i = 1; i <= 5; ++i) {
    constraints.handles[0].motion.translation = Eigen::Vector3d(0.2 * i, 0, 0);
    worker.submit(constraints);
  }
  ASSERT_TRUE(waitUntilIdle(worker));
  Positions positions;
  std::uint64_t version = 0;
  ASSERT_TRUE(worker.takePositions(positions, version));
  EXPECT_FALSE(worker.takePositions(positions, version));  // Nothing newer.
  ASSERT_EQ(positions.rows(), bar.positions.rows());
  EXPECT_TRUE(positions.allFinite());
  for (const int v : constraints.stable) {
    EXPECT_LT((positions.row(v) - bar.positions.row(v)).norm(), kTargetTolerance);
  }
  for (const int v : constraints.handles[0].vertices) {
    EXPECT_NEAR(positions(v, 0), bar.positions(v, 0) + 1.0, kTargetTolerance);
  }
  const SolverStatus status = worker.status();
  EXPECT_TRUE(status.error.empty()) << status.error;
  EXPECT_GT(status.iterations, 0);
}

TEST(SolverWorker, ResetReturnsToTheRestPoseUnderTheSameConstraints) {
  const MeshData bar = makeBox({1, 4, 1}, {1, 4, 1});
  SolverWorker worker(bar.positions, bar.triangles, SolverOptions{});
  Constraints constraints;
  for (int v = 0; v < bar.positions.rows(); ++v) constraints.stable.push_back(v);
  worker.submit(constraints);
  worker.resetToRest();
  ASSERT_TRUE(waitUntilIdle(worker));
  Positions positions;
  std::uint64_t version = 0;
  ASSERT_TRUE(worker.takePositions(positions, version));
  EXPECT_LT((positions - bar.positions).norm(), kTargetTolerance);
}

TEST(SolverWorker, ASubmissionFromRestStartsTheSolveAtTheRestPose) {
  const MeshData bar = makeBox({1, 4, 1}, {2, 8, 2});
  SolverOptions options;
  options.maxIterations = 1;  // One iteration: from a bent start it could not get back to rest.
  SolverWorker worker(bar.positions, bar.triangles, options);
  Constraints constraints = bentBar(bar.positions, 2);
  worker.submit(constraints);
  ASSERT_TRUE(waitUntilIdle(worker));
  Positions positions;
  std::uint64_t version = 0;
  ASSERT_TRUE(worker.takePositions(positions, version));
  ASSERT_GT((positions - bar.positions).norm(), 1.0);

  constraints.handles[0].motion = HandleMotion{};
  worker.submit(constraints, /*fromRest=*/true);
  ASSERT_TRUE(waitUntilIdle(worker));
  ASSERT_TRUE(worker.takePositions(positions, version));
  EXPECT_LT((positions - bar.positions).rowwise().norm().maxCoeff(), kTargetTolerance);
}

TEST(SolverWorker, CountsEveryIterationOfEverySolve) {
  const MeshData bar = makeBox({1, 4, 1}, {2, 8, 2});
  SolverOptions options;
  options.maxIterations = 3;
  options.tolerance = 0;  // Exactly the cap.
  SolverWorker worker(bar.positions, bar.triangles, options);
  worker.submit(bentBar(bar.positions, 1.0));
  ASSERT_TRUE(waitUntilIdle(worker));
  EXPECT_EQ(worker.iterationsDone(), 3u);
  worker.submit(bentBar(bar.positions, 2.0));
  ASSERT_TRUE(waitUntilIdle(worker));
  EXPECT_EQ(worker.iterationsDone(), 6u);
}

TEST(SolverWorker, StopEndsALongSolveAfterItsCurrentIteration) {
  const MeshData bar = makeBox({1, 4, 1}, {4, 16, 4});
  SolverOptions options;
  options.maxIterations = 1000000;
  options.tolerance = 0;  // Would iterate for minutes.
  SolverWorker worker(bar.positions, bar.triangles, options);
  worker.submit(bentBar(bar.positions, 2.0));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (worker.iterationsDone() == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_GT(worker.iterationsDone(), 0u);
  EXPECT_TRUE(worker.stop(std::chrono::seconds(10)));
  const std::uint64_t done = worker.iterationsDone();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(worker.iterationsDone(), done);  // Nothing runs after stop returned true.
  EXPECT_TRUE(worker.stop(std::chrono::milliseconds(0)));  // Stopping again is harmless.
}

TEST(SolverWorker, StopWithoutPatienceReturnsAtOnceWhileTheSolverIsSetUp) {
  // Weights and factorization of 50K vertices take a few hundred milliseconds, which nothing interrupts; the viewer
  // closing meanwhile must not wait for them (and the destructor then joins the thread, checked by the sanitizers).
  const MeshData bar = makeBox({1, 5, 1}, {48, 240, 48});
  SolverWorker worker(bar.positions, bar.triangles, SolverOptions{});
  worker.submit(bentBar(bar.positions, 1.0));
  const auto start = std::chrono::steady_clock::now();
  worker.stop(std::chrono::milliseconds(0));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(100));
}

TEST(SettlingSummary, SaysHowFarFromSettledOnlyOnceTheSolverEstimatesIt) {
  SolverStatus status;
  EXPECT_EQ(settlingSummary(status), "at rest");
  status.busy = true;
  EXPECT_EQ(settlingSummary(status), "settling");
  status.iterations = 12;
  status.settledDistance = std::numeric_limits<double>::infinity();  // No estimate yet.
  EXPECT_EQ(settlingSummary(status), "settling");
  status.settledDistance = 3.1e-3;
  EXPECT_EQ(settlingSummary(status), "settling, about 3.1e-03 of the diagonal from settled");
  status.busy = false;
  status.finished = true;
  status.iterations = 1000;
  EXPECT_EQ(settlingSummary(status),
            "stopped at the cap of 1000 iterations, about 3.1e-03 of the diagonal from settled");
  status.settledDistance = std::numeric_limits<double>::infinity();
  EXPECT_EQ(settlingSummary(status), "stopped at the cap of 1000 iterations");
  status.converged = true;
  status.iterations = 143;
  status.settledDistance = 2e-5;
  EXPECT_EQ(settlingSummary(status), "settled to 2.0e-05 of the diagonal in 143 iterations");
}

TEST(SolverWorker, SolvesAVolumeOnItsTetrahedraAndKeepsItsSettingsWhenRefused) {
  const VolumeDocument bar = readVolumeMesh(std::string(ARAP_TEST_DATA_DIR) + "/../../data/bar_volume.mesh").mesh;
  SolverWorker worker(bar.positions, bar.tetrahedra, SolverOptions{});
  SolverOptions smoothed;
  smoothed.energy = Energy::SmoothedRotations;
  worker.setOptions(smoothed);
  ASSERT_TRUE(waitUntilIdle(worker));
  const auto refusal = worker.takeOptionsRefusal();
  ASSERT_TRUE(refusal.has_value());
  EXPECT_NE(refusal->first.find("smoothed-rotations"), std::string::npos) << refusal->first;
  EXPECT_EQ(refusal->second.energy, SolverOptions{}.energy);
  EXPECT_FALSE(worker.takeOptionsRefusal().has_value());  // Said once.
  EXPECT_TRUE(worker.status().error.empty()) << worker.status().error;

  // Still solving, on the tetrahedra: the bottom held, the top moved, and the interior follows.
  const Constraints constraints = bentBar(bar.positions, 30);
  worker.submit(constraints);
  ASSERT_TRUE(waitUntilIdle(worker));
  Positions positions;
  std::uint64_t version = 0;
  ASSERT_TRUE(worker.takePositions(positions, version));
  EXPECT_TRUE(worker.status().error.empty()) << worker.status().error;
  for (const int v : constraints.handles[0].vertices)
    EXPECT_NEAR(positions(v, 0), bar.positions(v, 0) + 30, kTargetTolerance);
  const int middle = 2 + 5 * 10 + 105 * 2;  // Inside: x 15, y 75, z 15.
  EXPECT_GT(positions(middle, 0) - bar.positions(middle, 0), 5.0);
}

}  // namespace
}  // namespace arap::viewer
