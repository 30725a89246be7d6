#pragma once
/// The 3-D gizmo on the current handle group: an arrow per axis (translate along it), a square per plane (translate
/// in it) and a ring per axis (rotate about it), drawn at the group's centroid at a constant size on screen.
/// Hit-testing and the drag arithmetic are here, GL-free so they are unit-tested; the viewer draws the lines.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "camera.h"

namespace arap::viewer {

/// A part of the gizmo. Axis k (0 = x, 1 = y, 2 = z): arrow along it, plane normal to it, ring about it.
struct GizmoPart {
  enum class Kind { Arrow, Plane, Ring };
  Kind kind = Kind::Arrow;
  int axis = 0;  ///< 0, 1 or 2.
  bool operator==(const GizmoPart& other) const { return kind == other.kind && axis == other.axis; }
};

/// Where the gizmo is and how large: centred on `center`, arms of `armPixels` pixels on screen.
struct GizmoPlacement {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< Mesh coordinates.
  double armPixels = 90;                             ///< Length of an arrow on screen.
  /// In 2D mode, the unit normal of the mesh's plane: only the parts whose motion stays in the plane are drawn and
  /// hit (arrows along an axis in the plane; the square and the ring of an axis along the normal). For a plane that
  /// is not axis-aligned that may be a single arrow, or nothing. Nothing: every part (3D).
  std::optional<Eigen::Vector3d> planeNormal;

  /// Whether `part` is drawn and can be grabbed.
  bool shows(const GizmoPart& part) const;

  /// The arm length in mesh units, as seen by `camera`.
  double armLength(const Camera& camera) const;
};

/// A coloured line segment of the gizmo, in mesh coordinates.
struct GizmoSegment {
  Eigen::Vector3d a, b;
  int axis = 0;              ///< Colour by axis: x red, y green, z blue.
  bool highlighted = false;  ///< The part under the pointer or being dragged.
};

/// The segments that draw the gizmo (arrows with heads, plane squares, rings of 48 segments); `highlight` is the
/// part drawn brighter.
std::vector<GizmoSegment> gizmoSegments(const Camera& camera, const GizmoPlacement& placement,
                                        std::optional<GizmoPart> highlight);

/// The part under `pixel`, within a few pixels: planes first, then arrows, then rings (the nearest ring). Arrows
/// pointing at the viewer and rings seen edge-on are still hit where they are drawn.
std::optional<GizmoPart> hitGizmo(const Camera& camera, const GizmoPlacement& placement, const glm::dvec2& pixel);

/// What one step of a gizmo drag does to the group.
struct GizmoMotion {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< Mesh units (arrows and planes).
  double degrees = 0;                                     ///< Counter-clockwise about the ring's axis (rings).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();        ///< The axis of the part dragged.
};

/// One drag of a gizmo part, from the press to the release. The motion follows the pointer exactly: the grabbed
/// point of an arrow stays under the pointer along its line, that of a plane on its plane, and a ring turns by the
/// angle the pointer sweeps about the centre.
class GizmoDrag {
 public:
  GizmoDrag(const Camera& camera, const GizmoPlacement& placement, GizmoPart part, const glm::dvec2& pixel);

  /// The motion since the previous call (or the press) for the pointer at `pixel`. Nothing moves while the
  /// pointer's ray runs (nearly) parallel to the plane or along the arrow's line.
  GizmoMotion moveTo(const Camera& camera, const glm::dvec2& pixel);

  /// The whole motion since the press: for showing the numbers during the drag.
  const GizmoMotion& total() const { return total_; }
  GizmoPart part() const { return part_; }

 private:
  std::optional<double> parameterOnAxis(const Camera& camera, const glm::dvec2& pixel) const;
  std::optional<Eigen::Vector3d> pointOnPlane(const Camera& camera, const glm::dvec2& pixel) const;

  GizmoPart part_;
  Eigen::Vector3d center_;  // At the press; the drag's arithmetic keeps to it.
  Eigen::Vector3d axis_;
  double lastParameter_ = 0;
  Eigen::Vector3d lastPoint_ = Eigen::Vector3d::Zero();
  double lastAngle_ = 0;
  bool started_ = false;
  GizmoMotion total_;
};

}  // namespace arap::viewer
