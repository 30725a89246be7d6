#pragma once
/// Which vertex a click means: only ever one that is visible at the clicked pixel. GL-free so it is unit-tested.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "arap/mesh.h"
#include "arap/pick/picker.h"
#include "camera.h"

namespace arap::viewer {

/// A constrained vertex as drawn: a disc of `radius` pixels about its projection.
struct MarkerDisc {
  int vertex = -1;    ///< The vertex it marks.
  double radius = 0;  ///< Pixels.
};

/// What a click selects: a vertex, and the surface point the gesture starts from (the hit point, or the vertex
/// itself when the click is on its marker).
struct VertexPick {
  int vertex = -1;                                  ///< In [0, #V).
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< Mesh coordinates.
  bool onMarker = false;                            ///< Selected through its marker.
};

/// How the viewer tells a visible vertex from a hidden one: the camera sees it when its line of sight (from
/// Camera::viewpointOf), shortened by `slack` (mesh units), meets no triangle of `picker`; in x-ray every vertex
/// counts as seen.
struct VisibilityTest {
  const pick::Picker& picker;  ///< Over the shape on screen.
  const Camera& camera;        ///< The view.
  double slack = 0;            ///< Mesh units.
  bool xray = false;           ///< See through the surface.

  /// True when a vertex at `position` can be seen (or x-ray is on). Cost: O(log #F).
  bool operator()(const Eigen::Vector3d& position) const {
    if (xray) return true;
    const glm::dvec3 from = camera.viewpointOf({position.x(), position.y(), position.z()});
    return !picker.occluded({from.x, from.y, from.z}, position, slack);
  }
};

/// The vertex a click at `pixel` selects on the shape `positions` (#V by 3) seen by `camera`:
/// 1. a visible vertex among `markers` whose disc covers the pixel, the nearest to it on screen: markers on the
///    silhouette reach past the surface and are selectable where they are drawn;
/// 2. else the hit triangle's corner nearest the hit point, when it is visible (in x-ray: the first hit's);
/// 3. else nothing (a miss, or a hidden corner).
/// Cost: one ray, one projection per marker and a visibility test for each that covers the pixel.
std::optional<VertexPick> pickVertex(const Camera& camera, const Positions& positions,
                                     const std::vector<MarkerDisc>& markers, const glm::dvec2& pixel,
                                     const VisibilityTest& visible);

/// The vertices of `selection` that `visible` sees on the shape `positions`, in their order: a brush selects
/// nothing the user cannot see. Cost: one visibility test per vertex.
std::vector<int> keepVisible(const std::vector<int>& selection, const Positions& positions,
                             const VisibilityTest& visible);

}  // namespace arap::viewer
