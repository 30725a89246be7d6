// Baking: the deformed shape becomes the rest pose, so that edits chain; a scene records the chain and replays it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "arap/errors.h"
#include "arap/primitive_meshes.h"
#include "arap/scene.h"
#include "arap/solver.h"
#include "test_meshes.h"
#include "test_support.h"

namespace arap {
namespace {

using test::largestDistance;

// A 1 × 4 × 1 bar: its bottom cap pinned, its top cap (the handle) moved by `motion`.
Constraints bottomAndTop(const Positions& p, const HandleMotion& motion) {
  Constraints constraints;
  HandleGroup top;
  for (int v = 0; v < p.rows(); ++v) {
    if (p(v, 1) <= 1e-9) constraints.stable.push_back(v);
    if (p(v, 1) >= 4 - 1e-9) top.vertices.push_back(v);
  }
  top.motion = motion;
  constraints.handles.push_back(top);
  return constraints;
}

HandleMotion shift(double x, double z) {
  HandleMotion motion;
  motion.translation = {x, 0, z};
  return motion;
}

SolverOptions settled() {
  SolverOptions options;
  options.tolerance = 1e-7;
  return options;
}

class Bake : public ::testing::Test {
 protected:
  MeshData bar = makeBox({1, 4, 1}, {3, 12, 3});
  double diagonal = boundingBoxDiagonal(bar.positions);
};

TEST_F(Bake, MakesTheShapeTheRestPoseSoThatItHoldsWithNothingMoved) {
  ArapSolver solver(bar.positions, bar.triangles, settled());
  solver.setConstraints(bottomAndTop(bar.positions, shift(1.5, 0)));
  solver.solve();
  const Positions bent = solver.positions();
  EXPECT_GT(largestDistance(bent, bar.positions), 1.0);
  solver.bake();
  EXPECT_EQ(solver.restPositions(), bent);
  // The same pins, nothing moved: the bent shape is now at rest, with no energy.
  solver.setConstraints(bottomAndTop(bent, shift(0, 0)));
  const SolveReport report = solver.solve();
  EXPECT_LT(largestDistance(solver.positions(), bent), 1e-9 * diagonal);
  EXPECT_LT(report.perIteration.back().energy, 1e-18 * diagonal * diagonal);
  // Until the next constraints, a solve holds the baked shape.
  const Positions held = solver.positions();
  solver.bake();
  EXPECT_TRUE(solver.solve().converged);
  EXPECT_EQ(solver.positions(), held);
}

TEST_F(Bake, ChainsEditsAndUndoesByRestoringTheRestPose) {
  ArapSolver solver(bar.positions, bar.triangles, settled());
  const Constraints first = bottomAndTop(bar.positions, shift(1.5, 0));
  solver.setConstraints(first);
  solver.solve();
  const Positions afterFirst = solver.positions();
  solver.bake();
  const Constraints second = bottomAndTop(afterFirst, shift(0, 1.0));
  solver.setConstraints(second);
  solver.solve();
  const Positions chained = solver.positions();
  // Bending from the baked pose is not the same as one edit to the sum of both moves: the first bend is the rest.
  ArapSolver direct(bar.positions, bar.triangles, settled());
  direct.setConstraints(bottomAndTop(bar.positions, shift(1.5, 1.0)));
  direct.solve();
  EXPECT_GT(largestDistance(direct.positions(), chained), 1e-3 * diagonal);
  // bakeStages replays the chain.
  ArapSolver replay(bar.positions, bar.triangles, settled());
  bakeStages(replay, {first}, "a test");
  EXPECT_LT(largestDistance(replay.restPositions(), afterFirst), 1e-12 * diagonal);
  replay.setConstraints(second);
  replay.solve();
  EXPECT_LT(largestDistance(replay.positions(), chained), 1e-9 * diagonal);
  // Undo: the first rest pose back, and the first edit's constraints, give the first shape again.
  solver.setRestPositions(bar.positions);
  solver.setConstraints(first);
  solver.solve();
  EXPECT_LT(largestDistance(solver.positions(), afterFirst), 1e-5 * diagonal);
}

TEST_F(Bake, RefusesARestPoseOfTheWrongShapeOrNotFinite) {
  ArapSolver solver(bar.positions, bar.triangles);
  EXPECT_THROW(solver.setRestPositions(Positions::Zero(3, 3)), std::invalid_argument);
  Positions broken = bar.positions;
  broken(0, 0) = std::nan("");
  EXPECT_THROW(solver.setRestPositions(broken), InputError);
  EXPECT_EQ(solver.restPositions(), bar.positions);
}

TEST_F(Bake, AScenesBakedStagesRoundTripAndNameTheirPlaceWhenBroken) {
  test::TemporaryFolder folder;
  Scene written;
  written.baked.push_back(bottomAndTop(bar.positions, shift(1.5, 0)));
  written.baked.back().region = std::vector<int>{};
  for (int v = 0; v < bar.positions.rows(); ++v) written.baked.back().region->push_back(v);
  written.constraints = bottomAndTop(bar.positions, shift(0, 1));
  const auto path = folder.path() / "chain.json";
  writeScene(path, written);
  const Scene read = readScene(path);
  ASSERT_EQ(read.baked.size(), 1u);
  EXPECT_EQ(read.baked[0].stable, written.baked[0].stable);
  EXPECT_EQ(read.baked[0].handles[0].vertices, written.baked[0].handles[0].vertices);
  EXPECT_EQ(read.baked[0].handles[0].motion.translation, written.baked[0].handles[0].motion.translation);
  EXPECT_EQ(read.baked[0].region, written.baked[0].region);
  EXPECT_NO_THROW(read.validate(static_cast<int>(bar.positions.rows()), path));

  std::ofstream(path) << R"({ "baked": [ { "fixed": [0] }, { "handles": [ { "vertices": [] } ] } ] })";
  const std::string message = test::inputErrorOf([&] { readScene(path); });
  EXPECT_NE(message.find("chain.json: baked[1].handles[0].vertices: the list is empty"), std::string::npos) << message;
  std::ofstream(path) << R"({ "baked": [ { "fixed": [0], "solver": {} } ] })";
  const std::string key = test::inputErrorOf([&] { readScene(path); });
  EXPECT_NE(key.find("chain.json: baked[0]: unknown key \"solver\""), std::string::npos) << key;
  std::ofstream(path) << R"({ "baked": [ { "fixed": [99999] } ] })";
  const Scene outOfRange = readScene(path);
  const std::string range = test::inputErrorOf([&] { outOfRange.validate(10, path); });
  EXPECT_NE(range.find("chain.json: baked[0]: the stable set lists vertex 99999"), std::string::npos) << range;
}

}  // namespace
}  // namespace arap
