#pragma once
/// Whether a mesh lies in one plane, and the frame the viewer's 2D mode looks at that plane in. GL-free, so it is
/// unit-tested.

#include <Eigen/Core>
#include <optional>

#include "arap/mesh.h"

namespace arap::viewer {

/// The plane a flat mesh lies in, with the in-plane frame of the 2D view: `right`, `up` and `normal` are orthonormal
/// and right-handed (right × up = normal), `normal` points towards the viewer.
struct MeshPlane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< The vertices' centroid (mesh coordinates).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< Unit; its largest component is positive (+z for z = 0).
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();      ///< Unit, in the plane: world +Y projected, else +Z.
  Eigen::Vector3d right = Eigen::Vector3d::UnitX();   ///< Unit, in the plane: up × normal.

  /// `v` (mesh coordinates) without its component along the normal: a motion kept in the plane.
  Eigen::Vector3d inPlane(const Eigen::Vector3d& v) const { return v - v.dot(normal) * normal; }
};

/// Vertices may be this far from their plane, as a fraction of the bounding-box diagonal, and still be flat (the
/// solver's test).
inline constexpr double kFlatTolerance = 1e-9;

/// The plane of `positions` (#V by 3) when every vertex lies within kFlatTolerance of the bounding-box diagonal of
/// the plane through the centroid normal to the least principal axis; nothing for a mesh that is not flat, or has
/// no extent. Components of the fitted normal below 1e-12 are taken as rounding and zeroed, so an axis-aligned plane
/// gets an exact axis and motions along `right` and `up` stay exactly in it. Cost: one pass over the vertices.
std::optional<MeshPlane> fitMeshPlane(const Positions& positions);

}  // namespace arap::viewer
