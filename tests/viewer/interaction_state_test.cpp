// The interaction state: key steps, drags, groups, undo and redo.

#include "interaction_state.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "arap/primitive_meshes.h"
#include "camera.h"

namespace arap::viewer {
namespace {

constexpr double kTolerance = 1e-12;  // Motions compose exactly up to rounding.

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
  std::vector<int> top, bottom;

  void SetUp() override {
    for (int v = 0; v < bar.positions.rows(); ++v) {
      if (bar.positions(v, 1) >= 4.0) top.push_back(v);
      if (bar.positions(v, 1) <= 0.0) bottom.push_back(v);
    }
    state.setMode(Mode::Pin);
    state.addStable(bottom);
    state.setMode(Mode::Grab);
    state.addHandles(top);
  }

  // Targets of the single handle group, in the group's vertex order (after the stable rows).
  Positions handleTargets() const {
    const Constraints constraints = state.constraints();
    Positions targets(static_cast<Eigen::Index>(top.size()), 3);
    const auto& group = constraints.handles.at(0);
    const Eigen::Vector3d c = group.motion.center.value_or(restCentroid(group, bar.positions));
    for (size_t i = 0; i < group.vertices.size(); ++i) {
      const Eigen::Vector3d x = bar.positions.row(group.vertices[i]);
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
  state.addHandles({bottom[0]});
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

}  // namespace
}  // namespace arap::viewer
