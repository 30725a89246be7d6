#pragma once
/// Vertex selectors: vertices chosen by where they are on the rest mesh (a box, a sphere, a side of a plane, the
/// lowest or highest part along an axis, the rings around a point) or by a file of ids, instead of listed by hand.
/// A scene takes one wherever it takes a vertex list (include/arap/scene.h); the Python module's `arap.select` takes
/// the same JSON. The syntax (one selector object, or an array of them for their union):
/// ```json
/// {"box": {"min": [x, y, z], "max": [x, y, z]}}        the vertices inside the box, faces included
/// {"sphere": {"center": [x, y, z], "radius": r}}        the vertices within r of the centre
/// {"plane": {"point": [x, y, z], "normal": [x, y, z]}}  the vertices on the side the normal points to, or on it
/// {"lowest": f, "axis": "y"}, {"highest": f, ...}       within f·extent of the lowest (highest) side, 0 < f <= 1
/// {"rings": k, "around": [x, y, z]}                     the vertex nearest the point and all within k edges of it
/// {"file": "feet.txt"}                                  the ids of a .txt (whitespace-separated, # comments) or
///                                                       of a one-column libigl ASCII .dmat, beside the scene
/// ```
/// Box, sphere, plane and rings take `"units": "fraction"` beside their kind key: a point's coordinates are then
/// fractions of the bounding box along each axis (0 its minimum, 1 its maximum) and a radius a fraction of its
/// diagonal; `"units": "absolute"` (the mesh's own units) is the default. A plane's normal is never scaled.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "arap/mesh.h"

namespace arap {

/// How the points and radii of a selector are written.
enum class SelectorUnits {
  Absolute,  ///< In the mesh's own units (the default).
  Fraction,  ///< Coordinates as fractions of the bounding box per axis, radii as fractions of its diagonal.
};

/// {"box": {"min", "max"}}: the vertices with min <= x <= max on every axis.
struct BoxSelector {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< Lowest corner; min <= max on every axis.
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  ///< Highest corner.
  SelectorUnits units = SelectorUnits::Absolute;  ///< How min and max are written.
};

/// {"sphere": {"center", "radius"}}: the vertices within `radius` of `center`.
struct SphereSelector {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< The centre.
  double radius = 0;                                 ///< > 0.
  SelectorUnits units = SelectorUnits::Absolute;     ///< How the centre and the radius are written.
};

/// {"plane": {"point", "normal"}}: the vertices x with (x − point)·normal >= 0.
struct PlaneSelector {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< A point of the plane.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();  ///< Not zero; its length does not matter; never scaled.
  SelectorUnits units = SelectorUnits::Absolute;      ///< Applies to `point` only.
};

/// {"lowest": f} or {"highest": f}: the vertices within f times the bounding box's extent along `axis` of its
/// lowest (highest) side.
struct SideSelector {
  bool highest = false;  ///< False: "lowest".
  double fraction = 0;   ///< f, 0 < f <= 1.
  int axis = 1;          ///< 0 x, 1 y (the default), 2 z.
};

/// {"rings": k, "around": p}: the vertex nearest p (the lowest id on a tie) and every vertex within k edges of it.
struct RingsSelector {
  int rings = 0;                                     ///< k >= 0.
  Eigen::Vector3d around = Eigen::Vector3d::Zero();  ///< The point p.
  SelectorUnits units = SelectorUnits::Absolute;     ///< How p is written.
};

/// {"file": "feet.txt"}: the ids a file lists, read when the selector is parsed.
struct FileSelector {
  std::string name;            ///< As the scene writes it (for messages and descriptions).
  std::filesystem::path path;  ///< Resolved against the scene file's folder.
  std::vector<int> ids;        ///< In file order, each >= 0; not empty.
  std::vector<int> lines;      ///< The line of each id in a .txt; empty for a .dmat (its entries are counted).
};

/// One selector object.
using SelectorPart =
    std::variant<BoxSelector, SphereSelector, PlaneSelector, SideSelector, RingsSelector, FileSelector>;

/// What one scene key (or one `arap.select` call) chooses: a selector object, or the union of an array of them.
class VertexSelector {
 public:
  /// No part: chooses nothing (resolve refuses it). Parse one instead.
  VertexSelector() = default;
  /// The union of `parts` (at least one); `listed` when they came as a JSON array, so that messages name each
  /// one by its index (`fixed[1]`).
  VertexSelector(std::vector<SelectorPart> parts, bool listed);

  /// Parses a selector from JSON text (an object, or an array of objects), checked as a scene's are; `where` names
  /// it in messages (`selector`, giving `selector.sphere.radius: expected a number > 0, found the string "big".`),
  /// and a "file" is found relative to `folder` and read now. Throws InputError for text that is not JSON, a wrong
  /// type, an unknown key, no or two kind keys, a value out of range, or a file that is missing or not a list of ids.
  static VertexSelector parse(std::string_view json, const std::string& where, const std::filesystem::path& folder);

  /// The selector objects, in the order written.
  const std::vector<SelectorPart>& parts() const { return parts_; }

  /// The chosen vertices of the mesh with rest positions `positions` (#V by 3) and `triangles` (#F by 3, ids in
  /// [0, #V)): ascending, each once. A vertex on a box face, a sphere, a plane or a side's bound counts as inside
  /// to 1e-9 of the bounding box diagonal, so that a bound written in decimals keeps the vertices that lie on it.
  /// Throws InputError naming `where` (`spot.json: fixed`, `spot.json: fixed[1]` for a member of a union) when a
  /// selector chooses no vertex, or a file's id is not below #V. Cost O(#V) per part, O(#V + #F) for rings.
  std::vector<int> resolve(const Positions& positions, const Triangles& triangles, const std::string& where) const;

  /// One line for a person: "the lowest 10% along y", "the sphere of radius 0.2 around (0.5, 0.9, 0.5) (in
  /// fractions of the bounding box)", "the union of A and B".
  std::string description() const;

 private:
  std::vector<SelectorPart> parts_;
  bool listed_ = false;
};

/// The description of one selector object (see VertexSelector::description).
std::string describeSelectorPart(const SelectorPart& part);

}  // namespace arap
