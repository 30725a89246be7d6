// Dragging a handle: the grabbed point follows the cursor at its depth.

#include "handle_drag.h"

#include <gtest/gtest.h>

namespace arap::viewer {
namespace {

constexpr double kPixelTolerance = 1e-6;  // Projection round trips in double precision.

Camera orbitedCamera() {
  Camera camera;
  camera.setViewport(960, 800);
  camera.frame({0, 0, 0}, {1, 4, 1});
  camera.orbit(50, -20);
  return camera;
}

TEST(HandleDrag, TheGrabbedPointEndsUnderTheCursorAtItsDepth) {
  const Camera camera = orbitedCamera();
  const glm::dvec3 grabbed(0.5, 4.0, 1.0);
  const glm::dvec3 start = camera.project(grabbed);
  HandleDrag drag(camera, grabbed);
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  // A drag of many small motions, as the cursor reports it.
  for (int i = 1; i <= 20; ++i) total += drag.moveTo(camera, glm::dvec2(start.x + 6.0 * i, start.y - 3.0 * i));
  const glm::dvec3 moved = grabbed + glm::dvec3(total.x(), total.y(), total.z());
  const glm::dvec3 end = camera.project(moved);
  EXPECT_NEAR(end.x, start.x + 120.0, kPixelTolerance);
  EXPECT_NEAR(end.y, start.y - 60.0, kPixelTolerance);
  EXPECT_NEAR(end.z, start.z, 1e-9);
  // Constant window depth is constant eye depth: the motion is parallel to the screen.
  const glm::dvec3 forward = camera.forward();
  EXPECT_NEAR(total.dot(Eigen::Vector3d(forward.x, forward.y, forward.z)), 0.0, 1e-9);
  EXPECT_GT(total.norm(), 0.1);
}

TEST(HandleDrag, RightAndUpOnScreenAreTheCameraAxes) {
  const Camera camera = orbitedCamera();
  const glm::dvec3 grabbed = camera.target();
  const glm::dvec3 start = camera.project(grabbed);
  HandleDrag drag(camera, grabbed);
  const Eigen::Vector3d right = drag.moveTo(camera, glm::dvec2(start.x + 10, start.y));
  const Eigen::Vector3d up = drag.moveTo(camera, glm::dvec2(start.x + 10, start.y - 10));
  const Eigen::Vector3d cameraRight(camera.right().x, camera.right().y, camera.right().z);
  const Eigen::Vector3d cameraUp(camera.up().x, camera.up().y, camera.up().z);
  EXPECT_NEAR(right.normalized().dot(cameraRight), 1.0, 1e-9);
  EXPECT_NEAR(up.normalized().dot(cameraUp), 1.0, 1e-9);
  // Ten pixels at the target's depth are ten times the camera's mesh units per pixel.
  EXPECT_NEAR(right.norm(), 10 * camera.worldPerPixelAt(grabbed), 1e-9);
}

}  // namespace
}  // namespace arap::viewer
