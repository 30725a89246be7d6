#pragma once
/// Dragging a handle group with the mouse: the grabbed point follows the cursor at its own depth, i.e. in the plane
/// through it that faces the eye. GL-free so it is unit-tested.

#include <Eigen/Core>

#include "camera.h"

namespace arap::viewer {

/// One drag gesture, from the press on a handle vertex to the release.
class HandleDrag {
 public:
  /// Starts a drag of the surface point `grabbed` (mesh coordinates) as seen by `camera`.
  HandleDrag(const Camera& camera, const glm::dvec3& grabbed);

  /// The translation (mesh units) that brings the grabbed point under `pixel` at its original window depth,
  /// relative to where the previous call left it; add it to the group's translation. Cost: one 4 by 4 inverse.
  Eigen::Vector3d moveTo(const Camera& camera, const glm::dvec2& pixel);

  /// Where the grabbed point is now.
  const glm::dvec3& point() const { return point_; }

 private:
  double depth_;      // Window depth in [0, 1] at the press.
  glm::dvec3 point_;  // The grabbed point after the latest moveTo().
};

}  // namespace arap::viewer
