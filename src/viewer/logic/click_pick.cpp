// Picking a vertex with a click: markers first, then the surface, never a hidden vertex.

#include "click_pick.h"

#include <cmath>
#include <limits>

namespace arap::viewer {
namespace {

Eigen::Vector3d rowOf(const Positions& positions, int vertex) { return positions.row(vertex).transpose(); }

}  // namespace

std::optional<VertexPick> pickVertex(const Camera& camera, const Positions& positions,
                                     const std::vector<MarkerDisc>& markers, const glm::dvec2& pixel,
                                     const VisibilityTest& visible) {
  std::optional<VertexPick> best;
  double bestDistance = std::numeric_limits<double>::infinity();
  // One matrix for every marker (Camera::project rebuilds both matrices per call); this runs every frame for the
  // brush circle.
  const glm::dmat4 clipFromWorld = camera.projectionMatrix() * camera.viewMatrix();
  for (const MarkerDisc& marker : markers) {
    if (marker.vertex < 0 || marker.vertex >= positions.rows()) continue;
    const Eigen::Vector3d p = rowOf(positions, marker.vertex);
    const glm::dvec4 clip = clipFromWorld * glm::dvec4(p.x(), p.y(), p.z(), 1.0);
    if (clip.w <= 0 || std::abs(clip.z / clip.w) > 1.0) continue;  // Clipped: not drawn.
    const glm::dvec2 projected(0.5 * (clip.x / clip.w + 1.0) * camera.width(),
                               0.5 * (1.0 - clip.y / clip.w) * camera.height());
    const double distance = glm::length(projected - pixel);
    if (distance > marker.radius || distance >= bestDistance || !visible(p)) continue;
    best = VertexPick{marker.vertex, p, true};
    bestDistance = distance;
  }
  if (best) return best;

  const Ray ray = camera.rayThroughPixel(pixel);
  const auto hit = visible.picker.intersect({ray.origin.x, ray.origin.y, ray.origin.z},
                                            {ray.direction.x, ray.direction.y, ray.direction.z});
  if (!hit || hit->nearestVertex < 0 || !visible(rowOf(positions, hit->nearestVertex))) return std::nullopt;
  return VertexPick{hit->nearestVertex, hit->point, false};
}

std::vector<int> keepVisible(const std::vector<int>& selection, const Positions& positions,
                             const VisibilityTest& visible) {
  std::vector<int> kept;
  kept.reserve(selection.size());
  for (const int v : selection) {
    if (visible(rowOf(positions, v))) kept.push_back(v);
  }
  return kept;
}

}  // namespace arap::viewer
