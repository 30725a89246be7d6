#pragma once
/// Which vertices a brush stroke or a selection box covers. GL-free so it is unit-tested.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "arap/mesh.h"
#include "camera.h"

namespace arap::viewer {

/// The vertex-to-vertex adjacency of a triangle mesh: neighbours[v] lists the vertices sharing an edge with v.
struct VertexAdjacency {
  std::vector<std::vector<int>> neighbours;  ///< #V lists of vertex indices.

  /// Builds the adjacency of `triangles` (#F by 3) over `vertexCount` vertices. Cost: O(#F).
  static VertexAdjacency fromTriangles(const Triangles& triangles, int vertexCount);
};

/// The vertices within `radius` (mesh units) of `hitPoint`, grown over the surface from `hitVertex` through
/// vertices that are themselves within the radius, so a brush never jumps across a gap to another part of the mesh.
/// `positions` is #V by 3 (the current, possibly deformed, shape). Radius 0 selects `hitVertex` alone. Sorted.
/// Cost: O(selected vertices × their degree).
std::vector<int> brushSelect(const Positions& positions, const VertexAdjacency& adjacency, int hitVertex,
                             const Eigen::Vector3d& hitPoint, double radius);

/// `vertices` (sorted) with every vertex within `rings` edges of one of them. Sorted. Cost: O(result × degree).
std::vector<int> grownByRings(const std::vector<int>& vertices, const VertexAdjacency& adjacency, int rings);

/// `vertices` (sorted) without those within `rings` edges of a vertex outside them. Sorted. Cost: O(#V) per ring.
std::vector<int> shrunkByRings(const std::vector<int>& vertices, const VertexAdjacency& adjacency, int rings);

/// A rectangle of pixels, corners in any order.
struct PixelBox {
  glm::dvec2 a{0.0};  ///< One corner.
  glm::dvec2 b{0.0};  ///< The opposite corner.
};

/// The vertices of `positions` (#V by 3) that project inside `box`, lie in front of the camera and pass `isVisible`
/// (the viewer tests occlusion with the picker; pass an always-true function to ignore occlusion). Sorted.
/// Cost: O(#V) projections plus one visibility test per vertex inside the box.
std::vector<int> boxSelect(const Positions& positions, const Camera& camera, const PixelBox& box,
                           const std::function<bool(int vertex)>& isVisible);

}  // namespace arap::viewer
