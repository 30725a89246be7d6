#pragma once
/// The triangle mesh type of the whole project and conversions between it and Eigen matrices.

#include <Eigen/Core>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace arap {

/// OpenMesh traits with double-precision points and normals (OpenMesh's default is float).
struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};

/// A triangle mesh with double-precision points.
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

/// #V by 3 vertex positions, one row per vertex, in vertex-index order.
using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3>;

/// #F by 3 vertex indices, one row per triangle, counter-clockwise seen from outside.
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3>;

/// The mesh's vertex positions as a #V by 3 matrix.
Positions vertexPositions(const TriMesh& mesh);

/// The mesh's triangles as a #F by 3 matrix of vertex indices.
Triangles triangleIndices(const TriMesh& mesh);

/// Overwrites the mesh's points with `positions` (#V by 3); throws std::invalid_argument on a row-count mismatch.
void setVertexPositions(TriMesh& mesh, const Positions& positions);

/// Length of the diagonal of the axis-aligned bounding box of `positions` (0 for fewer than two distinct points).
double boundingBoxDiagonal(const Positions& positions);

}  // namespace arap
