#pragma once
/// Closed-form triangle meshes and volumes: the demo meshes in data/, test meshes and benchmark meshes of any size.
/// Every surface is manifold, consistently oriented with outward normals (counter-clockwise seen from outside);
/// every volume's tetrahedra are positively oriented and meet face to face.

#include "arap/mesh.h"

namespace arap {

/// Vertex positions and triangles of a generated mesh.
struct MeshData {
  Positions positions;  ///< #V by 3.
  Triangles triangles;  ///< #F by 3.
};

/// Vertex positions and tetrahedra of a generated volume.
struct VolumeData {
  Positions positions;    ///< #V by 3.
  Tetrahedra tetrahedra;  ///< #T by 4.
};

/// The closed surface of the box [0, size.x] × [0, size.y] × [0, size.z] with `cells` segments along each axis
/// (each ≥ 1); the bar of the ARAP paper is makeBox({30, 150, 30}, {4, 20, 4}).
MeshData makeBox(const Eigen::Vector3d& size, const Eigen::Vector3i& cells);

/// The solid box [0, size.x] × [0, size.y] × [0, size.z] with `cells` (each ≥ 1) cubes along each axis, each
/// cube split into six tetrahedra around its diagonal from its lowest to its highest corner (Kuhn's subdivision,
/// which meets face to face between cubes): (cells.x + 1)(cells.y + 1)(cells.z + 1) vertices.
VolumeData makeTetrahedralBox(const Eigen::Vector3d& size, const Eigen::Vector3i& cells);

/// A cylinder of `radius` along +y from y = 0 to `height`, `segments` (≥ 3) around and `rings` (≥ 1) along, closed
/// by two caps of `capRings` (≥ 1) concentric rings each.
MeshData makeCylinder(double radius, double height, int segments, int rings, int capRings);

/// A flat square [0, size]² in the plane z = 0 with `cells` (≥ 1) segments per side: a disk with one boundary loop.
MeshData makeGrid(double size, int cells);

/// The unit-radius icosphere centred at the origin after `subdivisions` (≥ 0) 1-to-4 splits of an icosahedron:
/// 10·4^k + 2 vertices.
MeshData makeIcosphere(int subdivisions);

}  // namespace arap
