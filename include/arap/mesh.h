#pragma once
/// The matrices a mesh is handed around as: positions and triangles.

#include <Eigen/Core>

namespace arap {

/// #V by 3 vertex positions, one row per vertex, in vertex-index order.
using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3>;

/// #F by 3 vertex indices, one row per triangle, counter-clockwise seen from outside.
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3>;

/// Length of the diagonal of the axis-aligned bounding box of `positions` (0 for fewer than two distinct points).
double boundingBoxDiagonal(const Positions& positions);

}  // namespace arap
