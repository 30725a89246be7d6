// Handle dragging at constant window depth: for a perspective camera that is constant eye-space depth, so the group
// moves parallel to the screen and keeps its distance along the viewing direction.

#include "handle_drag.h"

namespace arap::viewer {

HandleDrag::HandleDrag(const Camera& camera, const glm::dvec3& grabbed)
    : depth_(camera.project(grabbed).z), point_(grabbed) {}

Eigen::Vector3d HandleDrag::moveTo(const Camera& camera, const glm::dvec2& pixel) {
  const glm::dvec3 next = camera.unproject(glm::dvec3(pixel, depth_));
  const glm::dvec3 delta = next - point_;
  point_ = next;
  return {delta.x, delta.y, delta.z};
}

}  // namespace arap::viewer
