// The interaction state: key steps, drags, groups, undo and redo.

#include "interaction_state.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <functional>

#include "arap/primitive_meshes.h"
#include "arap/scene.h"
#include "arap/solver.h"
#include "camera.h"

namespace arap::viewer {
namespace {

constexpr double kTolerance = 1e-12;      // Motions compose exactly up to rounding.
constexpr double kSolveTolerance = 1e-9;  // Constrained rows land on their targets up to the solver's round-off.
constexpr double kRestTolerance = 1e-6;   // × diagonal: a converged solve under rest targets is back at rest.

ScreenFrame frameOf(const Camera& camera) {
  const auto e = [](const glm::dvec3& v) { return Eigen::Vector3d(v.x, v.y, v.z); };
  return {e(camera.right()), e(camera.up()), e(-camera.forward())};
}

Eigen::Vector3d centroidOf(const Positions& targets, Eigen::Index first, Eigen::Index count) {
  return targets.middleRows(first, count).colwise().mean().transpose();
}

class InteractionStateTest : public ::testing::Test {
 protected:
  MeshData bar = makeBox({1, 4, 1}, {2, 8, 2});
  InteractionState state{bar.positions};
  std::vector<int> top, bottom, middle;  // middle: the right-hand side's vertices halfway up the bar.

  void SetUp() override {
    for (int v = 0; v < bar.positions.rows(); ++v) {
      if (bar.positions(v, 1) >= 4.0) top.push_back(v);
      if (bar.positions(v, 1) <= 0.0) bottom.push_back(v);
    }
    for (int v = 0; v < bar.positions.rows(); ++v) {
      if (bar.positions(v, 1) == 2.0 && bar.positions(v, 0) == 1.0) middle.push_back(v);
    }
    state.setMode(Mode::Pin);
    state.addStable(bottom, bar.positions);
    state.setMode(Mode::Grab);
    state.addHandles(top, bar.positions);
  }

  // Targets of the single handle group, in the group's vertex order (after the stable rows).
  Positions handleTargets() const {
    const Constraints constraints = state.constraints();
    Positions targets(static_cast<Eigen::Index>(top.size()), 3);
    const auto& group = constraints.handles.at(0);
    const Eigen::Vector3d c = group.motion.center.value_or(startCentroid(group, bar.positions));
    for (size_t i = 0; i < group.vertices.size(); ++i) {
      const Eigen::Vector3d x = group.start(i, bar.positions);
      targets.row(static_cast<Eigen::Index>(i)) = group.motion.linear * (x - c) + c + group.motion.translation;
    }
    return targets;
  }
};

TEST_F(InteractionStateTest, AWPressMovesTheTargetsOneStepAlongTheViewUp) {
  Camera camera;
  camera.setViewport(640, 480);
  camera.frame({0, 0, 0}, {1, 4, 1});
  camera.orbit(60, 30);  // Any view: the step follows the screen, not the world axes.
  const Positions before = handleTargets();
  ASSERT_TRUE(state.applyStep(StepKey::Up, frameOf(camera)));
  const Positions after = handleTargets();
  const Eigen::Vector3d up(camera.up().x, camera.up().y, camera.up().z);
  const double step = 0.01 * boundingBoxDiagonal(bar.positions);
  EXPECT_NEAR(state.translationStep(), step, kTolerance);
  for (Eigen::Index i = 0; i < after.rows(); ++i) {
    EXPECT_LT((after.row(i) - before.row(i) - step * up.transpose()).norm(), kTolerance);
  }
  // The stable vertices stay where they are.
  EXPECT_EQ(state.constraints().stable, bottom);
}

TEST_F(InteractionStateTest, ADPressesMoveAlongScreenRightAndSBackDown) {
  const ScreenFrame frame;
  const Positions before = handleTargets();
  state.applyStep(StepKey::Right, frame);
  state.applyStep(StepKey::Up, frame);
  state.applyStep(StepKey::Down, frame);
  state.applyStep(StepKey::Left, frame);
  EXPECT_LT((handleTargets() - before).norm(), kTolerance);
}

TEST_F(InteractionStateTest, QRotatesCounterClockwiseAboutTheCurrentCentroid) {
  const ScreenFrame frame;  // Looking along −Z: counter-clockwise on screen is positive about +Z.
  state.applyStep(StepKey::Right, frame);
  const Positions before = handleTargets();
  const Eigen::Vector3d centroid = centroidOf(before, 0, before.rows());
  ASSERT_TRUE(state.applyStep(StepKey::RotateCcw, frame));
  const Positions after = handleTargets();
  EXPECT_LT((centroidOf(after, 0, after.rows()) - centroid).norm(), 1e-12);
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(5.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (Eigen::Index i = 0; i < after.rows(); ++i) {
    const Eigen::Vector3d want = expected * (before.row(i).transpose() - centroid) + centroid;
    EXPECT_LT((after.row(i).transpose() - want).norm(), 1e-12);
  }
  // Shift+E turns 15° back clockwise, three times the step; then Q twice more returns to the start.
  state.applyStep(StepKey::RotateCw, frame, true);
  state.applyStep(StepKey::RotateCcw, frame);
  state.applyStep(StepKey::RotateCcw, frame);
  EXPECT_LT((handleTargets() - before).norm(), 1e-12);
}

TEST_F(InteractionStateTest, UndoAndRedoWalkTheHistory) {
  const Constraints start = state.constraints();
  state.applyStep(StepKey::Up, ScreenFrame{});
  const Constraints moved = state.constraints();
  ASSERT_TRUE(state.undo());
  EXPECT_TRUE(state.constraints().handles[0].motion.translation.isZero());
  ASSERT_TRUE(state.redo());
  EXPECT_EQ(state.constraints().handles[0].motion.translation, moved.handles[0].motion.translation);
  ASSERT_TRUE(state.undo());
  ASSERT_TRUE(state.undo());  // The handle selection.
  EXPECT_TRUE(state.constraints().handles.empty());
  ASSERT_TRUE(state.undo());  // The pins.
  EXPECT_TRUE(state.constraints().empty());
  EXPECT_FALSE(state.undo());
  ASSERT_TRUE(state.redo());
  EXPECT_EQ(state.constraints().stable, start.stable);
  // A new change forgets what could be redone.
  state.clear();
  EXPECT_FALSE(state.redo());
}

TEST_F(InteractionStateTest, ADragIsOneUndoStep) {
  state.beginDrag(0);
  for (int i = 0; i < 10; ++i) state.translateCurrentGroup({0.1, 0, 0});
  state.endDrag();
  EXPECT_NEAR(state.constraints().handles[0].motion.translation.x(), 1.0, kTolerance);
  ASSERT_TRUE(state.undo());
  EXPECT_TRUE(state.constraints().handles[0].motion.translation.isZero());
}

TEST_F(InteractionStateTest, GroupsKeepTheirOwnMotions) {
  state.applyStep(StepKey::Up, ScreenFrame{});
  // Adding to a moved group starts a new one, so the new vertices do not jump.
  state.addHandles({bottom[0]}, bar.positions);
  ASSERT_EQ(state.constraints().handles.size(), 2u);
  EXPECT_EQ(state.currentGroup(), 1);
  EXPECT_TRUE(state.constraints().handles[1].motion.translation.isZero());
  EXPECT_EQ(state.constraints().stable.size(), bottom.size() - 1);  // Taken out of the stable set.
  state.applyStep(StepKey::Right, ScreenFrame{});
  state.nextGroup();
  EXPECT_EQ(state.currentGroup(), 0);
  const Constraints constraints = state.constraints();
  EXPECT_GT(constraints.handles[0].motion.translation.y(), 0);
  EXPECT_EQ(constraints.handles[0].motion.translation.x(), 0);
  EXPECT_GT(constraints.handles[1].motion.translation.x(), 0);
  EXPECT_NO_THROW(constraints.validate(static_cast<int>(bar.positions.rows()), "the test"));
}

TEST_F(InteractionStateTest, RemovingVerticesTakesThemOutOfEveryConstraint) {
  state.removeVertices({top[0], bottom[0]});
  const Constraints constraints = state.constraints();
  EXPECT_EQ(state.groupOf(top[0]), -1);
  EXPECT_EQ(constraints.stable.size(), bottom.size() - 1);
  EXPECT_EQ(constraints.handles[0].vertices.size(), top.size() - 1);
}

TEST_F(InteractionStateTest, StepSizesDoubleAndHalve) {
  const double step = state.translationStep();
  state.setTranslationStep(2 * step);
  EXPECT_EQ(state.translationStep(), 2 * step);
  state.setTranslationStep(-1);  // Refused.
  EXPECT_EQ(state.translationStep(), 2 * step);
  EXPECT_EQ(state.rotationStepDegrees(), 5.0);
}

TEST_F(InteractionStateTest, NothingMovesWithoutAHandleGroup) {
  InteractionState empty(bar.positions);
  EXPECT_FALSE(empty.applyStep(StepKey::Up, ScreenFrame{}));
  EXPECT_FALSE(empty.canUndo());
}

// Solves `state`'s constraints on the bar from `start` and returns the shape.
Positions solveFrom(const MeshData& bar, const InteractionState& state, const Positions& start) {
  ArapSolver solver(bar.positions, bar.triangles);
  solver.setConstraints(state.constraints(), "the test");
  solver.setPositions(start);
  solver.solve();
  return solver.positions();
}

// `constraints` written as Ctrl+Shift+S writes a scene, and read back as `arap deform --scene` reads it.
Constraints throughSceneFile(const Constraints& constraints) {
  const auto path = std::filesystem::temp_directory_path() / "arap_interaction_state_scene.json";
  Scene scene;
  scene.constraints = constraints;
  writeScene(path, scene);
  const Scene read = readScene(path);
  std::filesystem::remove(path);
  return read.constraints;
}

// Index of `vertex` in a sorted stable list.
size_t indexIn(const std::vector<int>& stable, int vertex) {
  return static_cast<size_t>(std::lower_bound(stable.begin(), stable.end(), vertex) - stable.begin());
}

TEST_F(InteractionStateTest, AFreshSessionPinsAtRestAndSavesNoPositions) {
  ASSERT_EQ(state.stablePositions().size(), bottom.size());
  EXPECT_TRUE(state.constraints().stablePositions.empty());
  // A shape that differs from rest only by round-off pins at rest too.
  Positions roundOff = bar.positions;
  roundOff.array() += 1e-14;
  state.addStable(middle, roundOff);
  EXPECT_TRUE(state.constraints().stablePositions.empty());
  EXPECT_THROW(state.addStable(middle, Positions(3, 3)), std::invalid_argument);
}

TEST_F(InteractionStateTest, PinningAfterAMoveHoldsTheVertexWhereItIsOnScreen) {
  for (int i = 0; i < 10; ++i) state.applyStep(StepKey::Right, ScreenFrame{});
  const Positions bent = solveFrom(bar, state, bar.positions);
  const int v = middle.front();
  ASSERT_GT((bent.row(v) - bar.positions.row(v)).norm(), 0.05) << "the test needs the middle to have moved";

  state.setMode(Mode::Pin);
  state.addStable(middle, bent);
  const Constraints pinned = state.constraints();
  ASSERT_EQ(pinned.stablePositions.size(), pinned.stable.size());
  EXPECT_EQ(pinned.stablePositions[indexIn(pinned.stable, v)], Eigen::Vector3d(bent.row(v).transpose()));
  // The bottom stays at rest.
  EXPECT_EQ(pinned.stablePositions[indexIn(pinned.stable, bottom[0])],
            Eigen::Vector3d(bar.positions.row(bottom[0]).transpose()));

  // The solver holds it there, also after the handle moves on: it does not snap back to its rest position.
  for (int i = 0; i < 5; ++i) state.applyStep(StepKey::Up, ScreenFrame{});
  const Positions after = solveFrom(bar, state, bent);
  for (const int m : middle) EXPECT_LT((after.row(m) - bent.row(m)).norm(), kSolveTolerance) << "vertex " << m;
  // Pinning it again (already stable) keeps where it was first pinned.
  state.addStable({v}, after + Positions::Constant(after.rows(), 3, 1.0));
  EXPECT_EQ(state.constraints().stablePositions[indexIn(pinned.stable, v)], Eigen::Vector3d(bent.row(v).transpose()));
}

TEST_F(InteractionStateTest, AHandleGrabbedAfterAMoveStartsWhereItIsOnScreen) {
  for (int i = 0; i < 10; ++i) state.applyStep(StepKey::Right, ScreenFrame{});
  const Positions bent = solveFrom(bar, state, bar.positions);
  const int v = middle.front();
  ASSERT_GT((bent.row(v) - bar.positions.row(v)).norm(), 0.05) << "the test needs the middle to have moved";
  EXPECT_THROW(state.addHandles(middle, Positions(3, 3)), std::invalid_argument);

  // Grabbed on the bent bar: a new group (the current one has moved), starting at the bent positions, so the solver
  // keeps the shape.
  state.addHandles(middle, bent);
  const Constraints grabbed = state.constraints();
  ASSERT_EQ(grabbed.handles.size(), 2u);
  ASSERT_EQ(grabbed.handles[1].startPositions.size(), middle.size());
  EXPECT_EQ(grabbed.handles[1].startPositions[indexIn(grabbed.handles[1].vertices, v)],
            Eigen::Vector3d(bent.row(v).transpose()));
  EXPECT_TRUE(grabbed.handles[0].startPositions.empty());  // The first group was grabbed at rest.
  const Positions held = solveFrom(bar, state, bent);
  for (const int m : middle) EXPECT_LT((held.row(m) - bent.row(m)).norm(), kSolveTolerance) << "vertex " << m;

  // Its steps and turns start from there, about the centroid of where it started.
  const Eigen::Vector3d centroid = state.currentCentroid(1);
  state.applyStep(StepKey::Up, ScreenFrame{});
  const Positions targets = state.constraints().targets(bar.positions);
  const auto row = static_cast<Eigen::Index>(indexIn(state.constraints().constrainedVertices(), v));
  EXPECT_LT((targets.row(row) - bent.row(v) - state.translationStep() * Eigen::RowVector3d::UnitY()).norm(),
            kTolerance);
  EXPECT_LT((state.currentCentroid(1) - centroid - state.translationStep() * Eigen::Vector3d::UnitY()).norm(),
            kTolerance);

  // Undo, and a scene that records the start positions, give them back.
  ASSERT_TRUE(state.undo());
  EXPECT_EQ(state.constraints().handles[1].startPositions, grabbed.handles[1].startPositions);
  InteractionState loaded(bar.positions);
  loaded.load(throughSceneFile(state.constraints()));
  EXPECT_EQ(loaded.constraints().handles[1].startPositions, grabbed.handles[1].startPositions);
}

TEST_F(InteractionStateTest, UndoRedoRemoveAndLoadKeepPinPositions) {
  state.applyStep(StepKey::Right, ScreenFrame{});
  Positions shape = bar.positions;
  shape.rowwise() += Eigen::RowVector3d(0.25, 0, 0);  // Any shape on screen.
  state.addStable(middle, shape);
  const Constraints pinned = state.constraints();
  ASSERT_FALSE(pinned.stablePositions.empty());

  ASSERT_TRUE(state.undo());
  EXPECT_TRUE(state.constraints().stablePositions.empty());
  EXPECT_EQ(state.constraints().stable, bottom);
  ASSERT_TRUE(state.redo());
  EXPECT_EQ(state.constraints().stable, pinned.stable);
  EXPECT_EQ(state.constraints().stablePositions, pinned.stablePositions);

  // Removing one pin keeps the others where they are held; undo brings it back at its position.
  state.removeVertices({middle[0]});
  const Constraints removed = state.constraints();
  ASSERT_EQ(removed.stablePositions.size(), removed.stable.size());
  for (size_t k = 0; k < removed.stable.size(); ++k) {
    EXPECT_EQ(removed.stablePositions[k], pinned.stablePositions[indexIn(pinned.stable, removed.stable[k])]);
  }
  ASSERT_TRUE(state.undo());
  EXPECT_EQ(state.constraints().stablePositions, pinned.stablePositions);

  // Loading constraints (as from a scene with fixed_positions) keeps them, unsorted input included.
  Constraints shuffled = pinned;
  std::reverse(shuffled.stable.begin(), shuffled.stable.end());
  std::reverse(shuffled.stablePositions.begin(), shuffled.stablePositions.end());
  InteractionState loaded(bar.positions);
  loaded.load(shuffled);
  EXPECT_EQ(loaded.constraints().stable, pinned.stable);
  EXPECT_EQ(loaded.constraints().stablePositions, pinned.stablePositions);
  // Without positions, a loaded scene pins at rest.
  Constraints atRest = pinned;
  atRest.stablePositions.clear();
  loaded.load(atRest);
  EXPECT_TRUE(loaded.constraints().stablePositions.empty());
}

TEST_F(InteractionStateTest, ASavedSceneReplaysWithThePinsInPlace) {
  for (int i = 0; i < 10; ++i) state.applyStep(StepKey::Right, ScreenFrame{});
  const Positions bent = solveFrom(bar, state, bar.positions);
  state.addStable(middle, bent);

  const Constraints read = throughSceneFile(state.constraints());
  ASSERT_EQ(read.stable, state.constraints().stable);
  ASSERT_EQ(read.stablePositions.size(), read.stable.size());

  Positions replay;
  deform(bar.positions, bar.triangles, read, SolverOptions{}, replay);
  for (const int m : middle) EXPECT_LT((replay.row(m) - bent.row(m)).norm(), kSolveTolerance) << "vertex " << m;
  for (const int b : bottom) EXPECT_LT((replay.row(b) - bar.positions.row(b)).norm(), kSolveTolerance);
}

TEST_F(InteractionStateTest, ResetPoseReturnsToRestKeepingTheSelections) {
  for (int i = 0; i < 10; ++i) state.applyStep(StepKey::Right, ScreenFrame{});
  state.applyStep(StepKey::RotateCcw, ScreenFrame{});
  const Positions bent = solveFrom(bar, state, bar.positions);
  state.addStable(middle, bent);
  state.newGroup();
  state.addHandles({middle.back() + 1}, bent);  // A second, unmoved group, grabbed on the bent bar.
  state.nextGroup();
  const Constraints before = state.constraints();
  const int current = state.currentGroup();

  ASSERT_TRUE(state.resetPose());
  const Constraints reset = state.constraints();
  EXPECT_EQ(reset.stable, before.stable);
  EXPECT_TRUE(reset.stablePositions.empty());  // Every pin at rest.
  ASSERT_EQ(reset.handles.size(), before.handles.size());
  for (size_t g = 0; g < reset.handles.size(); ++g) {
    EXPECT_EQ(reset.handles[g].vertices, before.handles[g].vertices);
    EXPECT_TRUE(reset.handles[g].motion.linear.isIdentity(0.0));
    EXPECT_TRUE(reset.handles[g].motion.translation.isZero(0.0));
    EXPECT_TRUE(reset.handles[g].startPositions.empty());  // Every handle from rest.
  }
  EXPECT_EQ(state.currentGroup(), current);
  EXPECT_FALSE(state.resetPose());  // Already at rest: nothing recorded.

  // Every target is its rest position, so the solver brings the shape back to rest. The viewer starts that solve
  // from rest (SolverWorker::submit with fromRest): warm-started from the bent shape, iterations stop at the
  // tolerance some 1e-4 of the diagonal away from it.
  const Positions targets = reset.targets(bar.positions);
  const std::vector<int> constrained = reset.constrainedVertices();
  for (size_t k = 0; k < constrained.size(); ++k) {
    EXPECT_EQ(targets.row(static_cast<Eigen::Index>(k)), bar.positions.row(constrained[k]));
  }
  const Positions back = solveFrom(bar, state, bar.positions);
  EXPECT_LT((back - bar.positions).rowwise().norm().maxCoeff(), kRestTolerance * boundingBoxDiagonal(bar.positions));

  // One undo step restores the motions and the pin positions.
  ASSERT_TRUE(state.undo());
  EXPECT_EQ(state.constraints().stablePositions, before.stablePositions);
  EXPECT_EQ(state.constraints().handles[0].motion.translation, before.handles[0].motion.translation);
  EXPECT_EQ(state.constraints().handles[0].motion.linear, before.handles[0].motion.linear);
}

TEST_F(InteractionStateTest, PaintsAndErasesTheRegionWithUndoAndKeepsThePinsAndHandlesInIt) {
  EXPECT_FALSE(state.constraints().region);
  const auto before = state.regionRevision();
  state.paintRegion(middle);
  ASSERT_TRUE(state.region());
  EXPECT_EQ(*state.region(), middle);
  EXPECT_GT(state.regionRevision(), before);
  // Pins and handles outside the painted region are part of the solver's region.
  state.addStable(bottom, bar.positions);
  state.addHandles(top, bar.positions);
  const Constraints constraints = state.constraints();
  ASSERT_TRUE(constraints.region);
  for (const int v : constraints.constrainedVertices()) {
    EXPECT_TRUE(std::binary_search(constraints.region->begin(), constraints.region->end(), v)) << v;
  }
  EXPECT_NO_THROW(constraints.validate(static_cast<int>(bar.positions.rows()), "the viewer"));
  EXPECT_EQ(*state.region(), middle) << "the painted region itself stays as painted";
  // Erasing part of it, then undoing: the region comes back, and so does its revision's change.
  state.eraseRegion({middle.front()});
  EXPECT_EQ(state.region()->size(), middle.size() - 1);
  const auto erased = state.regionRevision();
  state.undo();
  EXPECT_EQ(*state.region(), middle);
  EXPECT_GT(state.regionRevision(), erased);
  // Erasing with no region takes the vertices out of the whole mesh.
  state.setRegion(std::nullopt);
  state.eraseRegion(bottom);
  EXPECT_EQ(state.region()->size(), bar.positions.rows() - bottom.size());
  // A scene's region comes back with load(); clear() drops it.
  Constraints loaded;
  loaded.region = std::vector<int>{5, 3, 3};
  state.load(loaded);
  EXPECT_EQ(*state.region(), (std::vector<int>{3, 5}));
  state.clear();
  EXPECT_FALSE(state.region());
}

TEST_F(InteractionStateTest, BakesTheShapeIntoTheRestPoseAndUndoesIt) {
  state.addStable(bottom, bar.positions);
  state.addHandles(top, bar.positions);
  state.translateCurrentGroup({0.5, 0, 0});
  const Constraints beforeBake = state.constraints();
  // A shape as the solver might leave it: the handle where its motion puts it, the rest bent a little.
  Positions shape = bar.positions;
  for (int v = 0; v < shape.rows(); ++v) shape(v, 0) += 0.5 * shape(v, 1) / 4.0;
  const auto restRevision = state.restRevision();
  state.bake(shape);
  EXPECT_EQ(state.rest(), shape);
  EXPECT_GT(state.restRevision(), restRevision);
  ASSERT_EQ(state.bakedConstraints().size(), 1u);
  EXPECT_EQ(state.bakedConstraints()[0].handles[0].motion.translation, beforeBake.handles[0].motion.translation);
  // Everything starts unmoved from the baked pose: the constraints are at rest there.
  const Constraints after = state.constraints();
  EXPECT_TRUE(after.stablePositions.empty());
  EXPECT_TRUE(after.handles[0].startPositions.empty());
  EXPECT_TRUE(after.handles[0].motion.translation.isZero(0));
  EXPECT_EQ(after.stable, beforeBake.stable);
  // A move after the bake, then undo twice: the move, then the bake itself.
  state.translateCurrentGroup({0, 0.25, 0});
  ASSERT_TRUE(state.undo());
  ASSERT_TRUE(state.undo());
  EXPECT_EQ(state.rest(), bar.positions);
  EXPECT_TRUE(state.bakedConstraints().empty());
  EXPECT_EQ(state.constraints().handles[0].motion.translation, beforeBake.handles[0].motion.translation);
  ASSERT_TRUE(state.redo());
  EXPECT_EQ(state.rest(), shape);
  EXPECT_EQ(state.bakedConstraints().size(), 1u);
  EXPECT_THROW(state.bake(Positions::Zero(2, 3)), std::invalid_argument);
}


// Every stable vertex is held at `shape`'s row for it, stable() is sorted without repeats, and the two lists agree.
void expectPinsHeldAt(const InteractionState& state, const Positions& shape) {
  const std::vector<int> stable = state.stable();
  const std::vector<Eigen::Vector3d> positions = state.stablePositions();
  ASSERT_EQ(positions.size(), stable.size());
  EXPECT_TRUE(std::adjacent_find(stable.begin(), stable.end(), std::greater_equal<>()) == stable.end())
      << "stable() is sorted, each vertex once";
  for (size_t k = 0; k < stable.size(); ++k) {
    EXPECT_EQ(positions[k], Eigen::Vector3d(shape.row(stable[k]).transpose())) << "vertex " << stable[k];
  }
}

TEST_F(InteractionStateTest, EveryPinStaysWithItsPositionThroughEveryEdit) {
  // A shape in which every vertex is somewhere of its own, far from rest, so a position that strays to another
  // vertex shows.
  Positions shape = bar.positions;
  for (int v = 0; v < shape.rows(); ++v) shape(v, 0) += 0.01 * (v + 1);
  state.clear();
  state.addStable(middle, shape);
  state.addStable(top, shape);
  expectPinsHeldAt(state, shape);
  EXPECT_EQ(state.stable().size(), middle.size() + top.size());

  state.addHandles({top[0], top[2]}, shape);  // Grabbed: no longer pinned.
  expectPinsHeldAt(state, shape);
  const std::vector<int> afterGrab = state.stable();
  EXPECT_FALSE(std::binary_search(afterGrab.begin(), afterGrab.end(), top[0]));
  state.removeVertices({middle[1], top[1]});
  expectPinsHeldAt(state, shape);
  EXPECT_EQ(state.stable().size(), middle.size() + top.size() - 4);
  state.addStable(bottom, shape);
  expectPinsHeldAt(state, shape);
  const std::vector<int> pinned = state.stable();

  for (int k = 0; k < 4; ++k) ASSERT_TRUE(state.undo());
  expectPinsHeldAt(state, shape);
  EXPECT_EQ(state.stable(), middle);
  for (int k = 0; k < 4; ++k) ASSERT_TRUE(state.redo());
  expectPinsHeldAt(state, shape);
  EXPECT_EQ(state.stable(), pinned);

  // A bake holds every pin at the new rest pose; undoing it gives the positions back.
  state.bake(shape);
  expectPinsHeldAt(state, shape);
  EXPECT_TRUE(state.constraints().stablePositions.empty());
  ASSERT_TRUE(state.undo());
  expectPinsHeldAt(state, shape);
  EXPECT_EQ(state.stable(), pinned);
  ASSERT_TRUE(state.resetPose());
  expectPinsHeldAt(state, bar.positions);
}

TEST_F(InteractionStateTest, ALoadedStableVertexListedTwiceKeepsItsFirstPosition) {
  Constraints scene;
  scene.stable = {middle[1], middle[0], middle[1]};
  const Eigen::Vector3d first(1, 2, 3), second(4, 5, 6), repeated(7, 8, 9);
  scene.stablePositions = {first, second, repeated};
  state.load(scene);
  EXPECT_EQ(state.stable(), (std::vector<int>{middle[0], middle[1]}));
  EXPECT_EQ(state.stablePositions(), (std::vector<Eigen::Vector3d>{second, first}));
}

TEST(InteractionStateRevisions, ANewStateIsNeverTakenForOneAConsumerHasSeen) {
  const MeshData bar = makeBox({1, 4, 1}, {2, 8, 2});
  InteractionState state(bar.positions);
  state.paintRegion({0, 1});
  SeenRevision edits, region, rest;
  edits.markSeen(state.revision());
  region.markSeen(state.regionRevision());
  rest.markSeen(state.restRevision());
  // As when the viewer opens another mesh: the state starts over, and every consumer catches up with it.
  state = InteractionState(bar.positions);
  EXPECT_TRUE(edits.outdated(state.revision()));
  EXPECT_TRUE(region.outdated(state.regionRevision()));
  EXPECT_TRUE(rest.outdated(state.restRevision()));
}

TEST_F(InteractionStateTest, EachRevisionChangesWithWhatItFollowsAndOnlyThen) {
  SeenRevision edits, region, rest;
  const auto markAll = [&] {
    edits.markSeen(state.revision());
    region.markSeen(state.regionRevision());
    rest.markSeen(state.restRevision());
  };
  markAll();
  state.addStable(middle, bar.positions);
  EXPECT_TRUE(edits.outdated(state.revision()));
  EXPECT_FALSE(region.outdated(state.regionRevision()));
  EXPECT_FALSE(rest.outdated(state.restRevision()));
  markAll();
  state.paintRegion(middle);
  EXPECT_TRUE(edits.outdated(state.revision()));
  EXPECT_TRUE(region.outdated(state.regionRevision()));
  EXPECT_FALSE(rest.outdated(state.restRevision()));
  markAll();
  EXPECT_FALSE(state.setRegion(state.region())) << "the same region is no change";
  EXPECT_FALSE(edits.outdated(state.revision()));
  EXPECT_FALSE(region.outdated(state.regionRevision()));
  state.bake(bar.positions);
  EXPECT_TRUE(edits.outdated(state.revision()));
  EXPECT_FALSE(region.outdated(state.regionRevision()));
  EXPECT_TRUE(rest.outdated(state.restRevision()));
  markAll();
  ASSERT_TRUE(state.undo());  // The bake: the rest pose changes back, the region stays.
  EXPECT_TRUE(edits.outdated(state.revision()));
  EXPECT_FALSE(region.outdated(state.regionRevision()));
  EXPECT_TRUE(rest.outdated(state.restRevision()));
  markAll();
  ASSERT_TRUE(state.undo());  // The painting: the region changes back.
  EXPECT_TRUE(region.outdated(state.regionRevision()));
  EXPECT_FALSE(rest.outdated(state.restRevision()));
  markAll();
  state.clear();
  EXPECT_FALSE(region.outdated(state.regionRevision())) << "there was no region to clear";
}

}  // namespace
}  // namespace arap::viewer
