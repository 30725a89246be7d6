// The gizmo: what the pointer hits, and drags that follow the pointer exactly.

#include "gizmo.h"

#include <gtest/gtest.h>

namespace arap::viewer {
namespace {

constexpr double kExact = 1e-6;  // Mesh units: the drag arithmetic is exact up to rounding (the scene is 2 wide).

class GizmoTest : public ::testing::Test {
 protected:
  Camera camera;
  GizmoPlacement placement;
  void SetUp() override {
    camera.setViewport(960, 800);
    camera.frame({-1, -1, -1}, {1, 1, 1});
    placement.center = Eigen::Vector3d(0.2, -0.1, 0.3);
  }
  glm::dvec2 pixelOf(const Eigen::Vector3d& p) const { return glm::dvec2(camera.project({p.x(), p.y(), p.z()})); }
  double arm() const { return placement.armLength(camera); }
};

TEST_F(GizmoTest, ArmsHaveTheirLengthOnScreen) {
  const glm::dvec2 c = pixelOf(placement.center);
  const glm::dvec2 tip = pixelOf(placement.center + arm() * Eigen::Vector3d::UnitX());
  EXPECT_NEAR(glm::length(tip - c), placement.armPixels, 0.5);  // Front view: x lies in the screen plane.
  EXPECT_FALSE(gizmoSegments(camera, placement, std::nullopt).empty());
}

TEST_F(GizmoTest, HitsArrowsPlanesAndRingsWhereTheyAreDrawn) {
  const Eigen::Vector3d c = placement.center;
  const auto hit = [&](const Eigen::Vector3d& p) { return hitGizmo(camera, placement, pixelOf(p)); };
  ASSERT_TRUE(hit(c + 0.9 * arm() * Eigen::Vector3d::UnitX()));
  EXPECT_EQ(*hit(c + 0.9 * arm() * Eigen::Vector3d::UnitX()), (GizmoPart{GizmoPart::Kind::Arrow, 0}));
  EXPECT_EQ(*hit(c + 0.9 * arm() * Eigen::Vector3d::UnitY()), (GizmoPart{GizmoPart::Kind::Arrow, 1}));
  // The square of the xy plane (normal z) between 0.25 and 0.45 of the arm.
  EXPECT_EQ(*hit(c + 0.35 * arm() * Eigen::Vector3d(1, 1, 0)), (GizmoPart{GizmoPart::Kind::Plane, 2}));
  // The ring about z, at 45 degrees, is a circle in the front view.
  const Eigen::Vector3d onRing = c + 0.8 * arm() * Eigen::Vector3d(std::sqrt(0.5), std::sqrt(0.5), 0);
  ASSERT_TRUE(hit(onRing));
  EXPECT_EQ(*hit(onRing), (GizmoPart{GizmoPart::Kind::Ring, 2}));
  EXPECT_FALSE(hitGizmo(camera, placement, pixelOf(c) + glm::dvec2(300, 300)));
}

TEST_F(GizmoTest, AnArrowDragMovesAlongItsAxisByWhatThePointerMoves) {
  camera.orbit(40, 25);  // An oblique view: the x arrow is foreshortened on screen.
  const Eigen::Vector3d c = placement.center;
  const Eigen::Vector3d grabbed = c + 0.7 * arm() * Eigen::Vector3d::UnitX();
  GizmoDrag drag(camera, placement, {GizmoPart::Kind::Arrow, 0}, pixelOf(grabbed));
  // Move the pointer to where the point 0.5 further along x is drawn: the motion is exactly that.
  const GizmoMotion motion = drag.moveTo(camera, pixelOf(grabbed + Eigen::Vector3d(0.5, 0, 0)));
  EXPECT_LT((motion.translation - Eigen::Vector3d(0.5, 0, 0)).norm(), kExact);
  // A pointer off the line moves by the line's nearest point only: never off the axis.
  const GizmoMotion off = drag.moveTo(camera, pixelOf(grabbed + Eigen::Vector3d(0.5, 0.3, 0)));
  EXPECT_NEAR(off.translation.y(), 0, 1e-12);
  EXPECT_NEAR(off.translation.z(), 0, 1e-12);
}

TEST_F(GizmoTest, APlaneDragKeepsTheGrabbedPointUnderThePointer) {
  camera.orbit(-30, 20);
  const Eigen::Vector3d grabbed = placement.center + 0.35 * arm() * Eigen::Vector3d(1, 0, 1);  // The zx square.
  GizmoDrag drag(camera, placement, {GizmoPart::Kind::Plane, 1}, pixelOf(grabbed));
  const Eigen::Vector3d target = grabbed + Eigen::Vector3d(0.3, 0, -0.2);
  drag.moveTo(camera, pixelOf(grabbed + Eigen::Vector3d(0.1, 0, 0.1)));
  drag.moveTo(camera, pixelOf(target));
  EXPECT_LT((drag.total().translation - Eigen::Vector3d(0.3, 0, -0.2)).norm(), kExact);
}

TEST_F(GizmoTest, ARingDragTurnsByTheAngleSweptCounterClockwise) {
  const Eigen::Vector3d c = placement.center;
  const double r = 0.8 * arm();
  GizmoDrag drag(camera, placement, {GizmoPart::Kind::Ring, 2}, pixelOf(c + r * Eigen::Vector3d::UnitX()));
  // A quarter turn up, in two steps, then one step back: +90 − 30 = +60 degrees about +z.
  drag.moveTo(camera, pixelOf(c + r * Eigen::Vector3d(std::cos(0.7), std::sin(0.7), 0)));
  drag.moveTo(camera, pixelOf(c + r * Eigen::Vector3d::UnitY()));
  const GizmoMotion back =
      drag.moveTo(camera, pixelOf(c + r * Eigen::Vector3d(std::cos(M_PI / 3), std::sin(M_PI / 3), 0)));
  EXPECT_NEAR(back.degrees, -30, 1e-6);  // Degrees.
  EXPECT_NEAR(drag.total().degrees, 60, 1e-6);
  EXPECT_EQ(drag.total().axis, Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(drag.total().translation.isZero());
}

TEST_F(GizmoTest, InAPlaneShowsOnlyThePartsThatMoveInIt) {
  placement.planeNormal = Eigen::Vector3d::UnitZ();  // 2D mode on a mesh in z = const.
  using K = GizmoPart::Kind;
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_EQ(placement.shows({K::Arrow, axis}), axis != 2);
    EXPECT_EQ(placement.shows({K::Plane, axis}), axis == 2);
    EXPECT_EQ(placement.shows({K::Ring, axis}), axis == 2);
  }
  for (const GizmoSegment& segment : gizmoSegments(camera, placement, std::nullopt)) {
    EXPECT_EQ(segment.a.z(), placement.center.z());  // Every line drawn lies in the plane.
    EXPECT_EQ(segment.b.z(), placement.center.z());
  }
  // Where the x ring and the z arrow would be, nothing is hit; the z ring and the xy square still are.
  const Eigen::Vector3d c = placement.center;
  const auto hit = [&](const Eigen::Vector3d& p) { return hitGizmo(camera, placement, pixelOf(p)); };
  EXPECT_EQ(*hit(c + 0.35 * arm() * Eigen::Vector3d(1, 1, 0)), (GizmoPart{K::Plane, 2}));
  EXPECT_EQ(*hit(c + 0.8 * arm() * Eigen::Vector3d(1, 1, 0).normalized()), (GizmoPart{K::Ring, 2}));
  camera.setView(ViewPreset::Right);  // From +x the x ring is a circle and the z arrow points left.
  EXPECT_FALSE(hit(c + 0.8 * arm() * Eigen::Vector3d(0, 1, 1).normalized()));
  EXPECT_FALSE(hit(c + 0.9 * arm() * Eigen::Vector3d::UnitZ()));
}

TEST_F(GizmoTest, InATiltedPlaneShowsOnlyTheAxesThatLieInIt) {
  placement.planeNormal = Eigen::Vector3d(0, 1, 1).normalized();  // Holds the x axis and no other.
  using K = GizmoPart::Kind;
  EXPECT_TRUE(placement.shows({K::Arrow, 0}));
  for (int axis = 0; axis < 3; ++axis) {
    if (axis != 0) {
      EXPECT_FALSE(placement.shows({K::Arrow, axis}));
    }
    EXPECT_FALSE(placement.shows({K::Plane, axis}));
    EXPECT_FALSE(placement.shows({K::Ring, axis}));
  }
}

}  // namespace
}  // namespace arap::viewer
