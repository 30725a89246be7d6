#pragma once
/// Positional constraints of an ARAP deformation: vertices that never move ("stable") and groups of handle
/// vertices, each moved by one rigid motion of its start positions (by default its rest positions).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "arap/mesh.h"

namespace arap {

/// A rotation about a centre followed by a translation: x -> linear * (x - center) + center + translation.
/// `linear` is a rotation for motions made from a scene file; a deformation-survey `.def` file may give any
/// 3 by 3 matrix, which is then applied as it is.
struct HandleMotion {
  Eigen::Matrix3d linear = Eigen::Matrix3d::Identity();  ///< Rotation (or the .def file's linear part).
  std::optional<Eigen::Vector3d> center;                 ///< Centre of the rotation; unset = the group's start centroid.
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< Applied after the rotation.

  /// The rotation by `degrees` counter-clockwise about `axis` (need not be unit length; throws InputError when zero
  /// or not finite).
  static Eigen::Matrix3d rotationAboutAxis(const Eigen::Vector3d& axis, double degrees);
};

/// A group of handle vertices that move together.
struct HandleGroup {
  std::vector<int> vertices;  ///< Vertex indices, each in [0, #V).
  HandleMotion motion;        ///< Where the group goes, relative to its start positions.
  /// Where the motion starts from, aligned with `vertices`; empty = their rest positions. The viewer grabs a vertex
  /// where it is on screen, which after a deformation is not its rest position.
  std::vector<Eigen::Vector3d> startPositions;

  /// The start position of vertices[k]. `rest` is #V by 3.
  Eigen::Vector3d start(std::size_t k, const Positions& rest) const;
};

/// The constraint set of a deformation.
struct Constraints {
  std::vector<int> stable;           ///< Vertices that never move.
  /// Where the stable vertices are held, aligned with `stable`; empty = at their rest positions (the paper's
  /// convention). The viewer pins a vertex where it is on screen, which after a deformation is not its rest position.
  std::vector<Eigen::Vector3d> stablePositions;
  std::vector<HandleGroup> handles;  ///< Handle groups; a vertex is in at most one group.
  /// The region of interest: the only vertices that may move (each stable or handle vertex must be one of them);
  /// every other vertex stays exactly where it is, and the solver's work follows the region's size. Unset = every
  /// vertex may move.
  std::optional<std::vector<int>> region;

  /// True when no vertex is constrained.
  bool empty() const;

  /// Checks the constraints against a mesh of `vertexCount` vertices; throws InputError naming `source` (a file
  /// name, or a description) and the offending id or group: an id out of range or negative, a vertex both stable
  /// and handle (or in two handle groups), an empty handle group, a non-finite motion, stablePositions (or a group's
  /// startPositions) neither empty nor one per vertex, or not finite, a region id out of range, a stable or handle
  /// vertex outside the region. A vertex repeated within one list is harmless and accepted. Cost O(#V + #listed).
  void validate(int vertexCount, const std::string& source) const;

  /// Sorted, duplicate-free indices of every constrained vertex (stable and handle); negative ids, which validate()
  /// refuses, are left out. Cost O(listed + largest id).
  std::vector<int> constrainedVertices() const;

  /// The target of every constrained vertex, in the order of constrainedVertices(): stable vertices at their
  /// stablePositions (or rest positions), handle vertices at their group's motion applied to their start positions.
  /// `rest` is #V by 3.
  Positions targets(const Positions& rest) const;
};

/// The centroid of a handle group's start positions (the default centre of its rotation). `rest` is #V by 3.
Eigen::Vector3d startCentroid(const HandleGroup& group, const Positions& rest);

}  // namespace arap
