#pragma once
/// The smooth-shading normals the viewer draws a mesh with, kept up to date while its vertices move.

#include <vector>

#include "arap/mesh.h"

namespace arap::viewer {

/// Area-weighted unit vertex normals of a mesh whose triangles stay while its vertices move. A vertex's normal is the
/// sum of its triangles' normals, each as long as twice the triangle's area, normalised; it is zero for a vertex on
/// no triangle or on triangles of no area. Kept as floats, ready to upload.
class VertexNormals {
 public:
  /// Prepares for `triangles` (#F by 3, counter-clockwise seen from outside) over `vertexCount` vertices: lists the
  /// triangles of each vertex. Every normal is zero until the first computeAll(). Cost: O(#V + #F).
  VertexNormals(const Triangles& triangles, int vertexCount);

  /// Computes every normal from `positions` (#V by 3). Cost: O(#V + #F).
  void computeAll(const Positions& positions);

  /// Recomputes the normals that moving the vertices `moved` (ids) changes, those of every corner of their
  /// triangles, from `positions` (#V by 3), where no other vertex has moved since the last computation (the first
  /// is computeAll()). The normals are exactly those computeAll() would give. Returns the corners recomputed, in no
  /// order (a moved vertex on no triangle is not one). Cost: O(moved × degree²).
  const std::vector<int>& computeAround(const Positions& positions, const std::vector<int>& moved);

  /// #V × 3 floats: the normal of vertex v (unit, or zero) at 3v, 3v + 1 and 3v + 2.
  const std::vector<float>& values() const { return values_; }

 private:
  void computeTriangleNormal(const Positions& positions, int t);
  void computeVertexNormal(int v);

  Triangles triangles_;
  std::vector<int> firstTriangle_;    // #V + 1: vertex v's triangles are from firstTriangle_[v] to [v + 1] (excluded)
  std::vector<int> vertexTriangles_;  // ... in these 3 #F, each vertex's in increasing order.
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> triangleNormals_;  // #F by 3, unnormalised.
  std::vector<float> values_;
  std::vector<char> triangleMarked_, vertexMarked_;  // Scratch, all zero between calls ...
  std::vector<int> movedTriangles_, corners_;        // ... and what they mark during one.
};

}  // namespace arap::viewer
