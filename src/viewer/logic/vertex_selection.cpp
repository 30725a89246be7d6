// Brush and box selection.

#include "vertex_selection.h"

#include <algorithm>
#include <deque>

namespace arap::viewer {

VertexAdjacency VertexAdjacency::fromTriangles(const Triangles& triangles, int vertexCount) {
  VertexAdjacency adjacency;
  adjacency.neighbours.resize(static_cast<size_t>(vertexCount));
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = triangles(f, k);
      const int b = triangles(f, (k + 1) % 3);
      adjacency.neighbours[a].push_back(b);
      adjacency.neighbours[b].push_back(a);
    }
  }
  for (auto& list : adjacency.neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return adjacency;
}

std::vector<int> brushSelect(const Positions& positions, const VertexAdjacency& adjacency, int hitVertex,
                             const Eigen::Vector3d& hitPoint, double radius) {
  if (hitVertex < 0 || hitVertex >= positions.rows()) return {};
  std::vector<int> selected{hitVertex};
  if (radius <= 0) return selected;
  const double radiusSquared = radius * radius;
  std::vector<char> seen(static_cast<size_t>(positions.rows()), 0);
  seen[hitVertex] = 1;
  // The hit vertex seeds the growth even when it lies just outside the radius (a large triangle under a small
  // brush), so a click always selects something.
  std::deque<int> frontier{hitVertex};
  while (!frontier.empty()) {
    const int v = frontier.front();
    frontier.pop_front();
    for (const int w : adjacency.neighbours[v]) {
      if (seen[w]) continue;
      seen[w] = 1;
      if ((positions.row(w).transpose() - hitPoint).squaredNorm() > radiusSquared) continue;
      selected.push_back(w);
      frontier.push_back(w);
    }
  }
  std::sort(selected.begin(), selected.end());
  return selected;
}

std::vector<int> boxSelect(const Positions& positions, const Camera& camera, const PixelBox& box,
                           const std::function<bool(int vertex)>& isVisible) {
  const glm::dvec2 lo = glm::min(box.a, box.b);
  const glm::dvec2 hi = glm::max(box.a, box.b);
  const glm::dmat4 clipFromWorld = camera.projectionMatrix() * camera.viewMatrix();
  std::vector<int> selected;
  for (Eigen::Index v = 0; v < positions.rows(); ++v) {
    const glm::dvec4 clip = clipFromWorld * glm::dvec4(positions(v, 0), positions(v, 1), positions(v, 2), 1.0);
    if (clip.w <= 0) continue;  // Behind the eye.
    const double x = 0.5 * (clip.x / clip.w + 1.0) * camera.width();
    const double y = 0.5 * (1.0 - clip.y / clip.w) * camera.height();
    if (x < lo.x || x > hi.x || y < lo.y || y > hi.y) continue;
    if (std::abs(clip.z / clip.w) > 1.0) continue;  // Outside the near/far range.
    if (!isVisible(static_cast<int>(v))) continue;
    selected.push_back(static_cast<int>(v));
  }
  return selected;
}

std::vector<int> grownByRings(const std::vector<int>& vertices, const VertexAdjacency& adjacency, int rings) {
  std::vector<char> inside(adjacency.neighbours.size(), 0);
  for (const int v : vertices) inside[v] = 1;
  std::vector<int> result = vertices, front = vertices;
  for (int ring = 0; ring < rings && !front.empty(); ++ring) {
    std::vector<int> next;
    for (const int v : front) {
      for (const int n : adjacency.neighbours[v]) {
        if (inside[n]) continue;
        inside[n] = 1;
        next.push_back(n);
      }
    }
    result.insert(result.end(), next.begin(), next.end());
    front = std::move(next);
  }
  std::sort(result.begin(), result.end());
  return result;
}

std::vector<int> shrunkByRings(const std::vector<int>& vertices, const VertexAdjacency& adjacency, int rings) {
  std::vector<char> inside(adjacency.neighbours.size(), 0);
  for (const int v : vertices) inside[v] = 1;
  std::vector<int> result = vertices;
  for (int ring = 0; ring < rings; ++ring) {
    std::vector<int> kept, dropped;
    for (const int v : result) {
      const auto& around = adjacency.neighbours[v];
      const bool onBorder = std::any_of(around.begin(), around.end(), [&](int n) { return !inside[n]; });
      (onBorder ? dropped : kept).push_back(v);
    }
    for (const int v : dropped) inside[v] = 0;
    result = std::move(kept);
  }
  return result;
}

}  // namespace arap::viewer
