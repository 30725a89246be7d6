#pragma once
/// The matrices a mesh is handed around as: positions, triangles and tetrahedra.

#include <Eigen/Core>

namespace arap {

/// #V by 3 vertex positions, one row per vertex, in vertex-index order.
using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3>;

/// #F by 3 vertex indices, one row per triangle, counter-clockwise seen from outside.
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3>;

/// #T by 4 vertex indices, one row per tetrahedron, positively oriented: (p1 − p0) × (p2 − p0) · (p3 − p0) > 0.
using Tetrahedra = Eigen::Matrix<int, Eigen::Dynamic, 4>;

/// The face opposite corner k of a tetrahedron by its corners, counter-clockwise seen from outside (its normal points
/// away from corner k) when the tetrahedron is positively oriented.
inline constexpr int kTetrahedronFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

/// Length of the diagonal of the axis-aligned bounding box of `positions` (0 for fewer than two distinct points).
double boundingBoxDiagonal(const Positions& positions);

}  // namespace arap
