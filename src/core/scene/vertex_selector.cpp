#include "arap/vertex_selector.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

#include "arap/errors.h"
#include "arap/selection_io.h"
#include "text_file.h"
#include "vertex_selector_json.h"

namespace arap {
namespace {

using Json = nlohmann::json;

/// A vertex this close to a bound, as a fraction of the bounding box diagonal, counts as on it: a bound written in
/// decimals (0.1 of an extent of 150) lands a rounding error away from the vertices a user meant to include.
constexpr double kOnBoundary = 1e-9;

constexpr const char* kKinds[] = {"box", "sphere", "plane", "lowest", "highest", "rings", "file"};

std::string jsonQuoted(const std::string& text) { return Json(text).dump(); }

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

std::string point(const Eigen::Vector3d& p) {
  return "(" + number(p.x()) + ", " + number(p.y()) + ", " + number(p.z()) + ")";
}

std::string unitsSuffix(SelectorUnits units) {
  return units == SelectorUnits::Fraction ? " (in fractions of the bounding box)" : "";
}

/// Reads one selector object; every message names the file and the JSON path.
class SelectorReader {
 public:
  SelectorReader(std::string file, std::filesystem::path folder) : file_(std::move(file)), folder_(std::move(folder)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw InputError((file_.empty() ? "" : file_ + ": ") + path + ": " + problem);
  }

  SelectorPart part(const Json& value, const std::string& path) const {
    const std::string kind = kindOf(value, path);
    const std::string place = path + "." + kind;
    const Json& body = value[kind];
    if (kind == "lowest" || kind == "highest") {
      checkKeys(value, path, {kind, "axis"});
      return side(value, kind == "highest", path);
    }
    if (kind == "file") {
      checkKeys(value, path, {kind});
      return idFile(body, place);
    }
    if (kind == "rings") {
      checkKeys(value, path, {kind, "around", "units"});
      RingsSelector rings;
      rings.rings = nonNegativeInteger(body, place);
      rings.around = vector3(required(value, path, "around"), path + ".around");
      rings.units = unitsOf(value, path);
      return rings;
    }
    checkKeys(value, path, {kind, "units"});
    const SelectorUnits units = unitsOf(value, path);
    if (kind == "box") return box(body, place, units);
    if (kind == "sphere") return sphere(body, place, units);
    return plane(body, place, units);
  }

 private:
  /// The one kind key of the selector object `value`.
  std::string kindOf(const Json& value, const std::string& path) const {
    if (!value.is_object()) {
      fail(path, "expected a selector (a JSON object with one of " + kindList() + "), found " + describeJson(value) +
                     ".");
    }
    std::vector<std::string> kinds;
    for (const char* kind : kKinds) {
      if (value.contains(kind)) kinds.emplace_back(kind);
    }
    if (kinds.empty()) {
      fail(path, "a selector needs one of the keys " + kindList() + ", found " + keysOf(value) + ".");
    }
    if (kinds.size() > 1) {
      fail(path, "a selector has one kind, found " + jsonQuoted(kinds[0]) + " and " + jsonQuoted(kinds[1]) +
                     "; for their union write an array of selectors.");
    }
    return kinds.front();
  }

  /// The object of a box, sphere or plane, with `keys` and no others.
  void requireBody(const Json& body, const std::string& place, const std::vector<std::string>& keys,
                   const std::string& example) const {
    if (!body.is_object()) fail(place, "expected an object (" + example + "), found " + describeJson(body) + ".");
    if (body.contains("units")) {
      fail(place + ".units", "\"units\" goes beside " + jsonQuoted(place.substr(place.rfind('.') + 1)) +
                                 ", in the selector object, not inside it.");
    }
    checkKeys(body, place, keys);
  }

  BoxSelector box(const Json& body, const std::string& place, SelectorUnits units) const {
    requireBody(body, place, {"min", "max"}, "{\"min\": [x, y, z], \"max\": [x, y, z]}");
    BoxSelector box;
    box.min = vector3(required(body, place, "min"), place + ".min");
    box.max = vector3(required(body, place, "max"), place + ".max");
    box.units = units;
    for (int axis = 0; axis < 3; ++axis) {
      if (box.min[axis] > box.max[axis]) {
        fail(place, "min[" + std::to_string(axis) + "] = " + number(box.min[axis]) + " is above max[" +
                        std::to_string(axis) + "] = " + number(box.max[axis]) + "; give the lowest corner as min.");
      }
    }
    return box;
  }

  SphereSelector sphere(const Json& body, const std::string& place, SelectorUnits units) const {
    requireBody(body, place, {"center", "radius"}, "{\"center\": [x, y, z], \"radius\": r}");
    SphereSelector sphere;
    sphere.center = vector3(required(body, place, "center"), place + ".center");
    sphere.radius = positiveNumber(required(body, place, "radius"), place + ".radius");
    sphere.units = units;
    return sphere;
  }

  PlaneSelector plane(const Json& body, const std::string& place, SelectorUnits units) const {
    requireBody(body, place, {"point", "normal"}, "{\"point\": [x, y, z], \"normal\": [x, y, z]}");
    PlaneSelector plane;
    plane.point = vector3(required(body, place, "point"), place + ".point");
    plane.normal = vector3(required(body, place, "normal"), place + ".normal");
    if (plane.normal.isZero(0)) {
      fail(place + ".normal", "the normal is the zero vector; give the direction of the side to choose.");
    }
    plane.units = units;
    return plane;
  }

  SideSelector side(const Json& value, bool highest, const std::string& path) const {
    SideSelector side;
    side.highest = highest;
    const std::string kind = highest ? "highest" : "lowest";
    const Json& fraction = value[kind];
    if (!fraction.is_number() || !(fraction.get<double>() > 0 && fraction.get<double>() <= 1)) {
      fail(path + "." + kind, "expected a fraction f with 0 < f <= 1, found " + describeJson(fraction) + ".");
    }
    side.fraction = fraction.get<double>();
    if (value.contains("axis")) {
      const Json& axis = value["axis"];
      const std::string name = axis.is_string() ? axis.get<std::string>() : "";
      if (name != "x" && name != "y" && name != "z") {
        fail(path + ".axis", "expected \"x\", \"y\" or \"z\", found " + describeJson(axis) + ".");
      }
      side.axis = name[0] - 'x';
    }
    return side;
  }

  static std::string kindList() {
    std::string text;
    for (const char* kind : kKinds) text += (text.empty() ? "" : ", ") + std::string(kind);
    return text;
  }

  static std::string keysOf(const Json& object) {
    if (object.empty()) return "an empty object";
    std::string text;
    for (const auto& item : object.items()) text += (text.empty() ? "" : ", ") + jsonQuoted(item.key());
    return text;
  }

  void checkKeys(const Json& object, const std::string& path, const std::vector<std::string>& allowed) const {
    for (const auto& item : object.items()) {
      if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {
        std::string expected;
        for (const std::string& key : allowed) expected += (expected.empty() ? "" : ", ") + key;
        fail(path, "unknown key " + jsonQuoted(item.key()) + "; expected " + expected + ".");
      }
    }
  }

  const Json& required(const Json& object, const std::string& path, const char* key) const {
    if (!object.contains(key)) fail(path, "the key \"" + std::string(key) + "\" is missing.");
    return object[key];
  }

  SelectorUnits unitsOf(const Json& value, const std::string& path) const {
    if (!value.contains("units")) return SelectorUnits::Absolute;
    const Json& units = value["units"];
    if (units == "absolute") return SelectorUnits::Absolute;
    if (units == "fraction") return SelectorUnits::Fraction;
    fail(path + ".units", "expected \"absolute\" or \"fraction\", found " + describeJson(units) + ".");
  }

  double finiteNumber(const Json& value, const std::string& path) const {
    if (!value.is_number()) fail(path, "expected a number, found " + describeJson(value) + ".");
    const double result = value.get<double>();
    if (!std::isfinite(result)) fail(path, "the number " + value.dump() + " is not finite.");
    return result;
  }

  double positiveNumber(const Json& value, const std::string& path) const {
    if (!value.is_number() || !(value.get<double>() > 0) || !std::isfinite(value.get<double>())) {
      fail(path, "expected a number > 0, found " + describeJson(value) + ".");
    }
    return value.get<double>();
  }

  Eigen::Vector3d vector3(const Json& value, const std::string& path) const {
    if (!value.is_array() || value.size() != 3) {
      fail(path, "expected an array of 3 numbers, found " + describeJson(value) + ".");
    }
    Eigen::Vector3d result;
    for (int i = 0; i < 3; ++i) result[i] = finiteNumber(value[i], path + "[" + std::to_string(i) + "]");
    return result;
  }

  int nonNegativeInteger(const Json& value, const std::string& path) const {
    if (value.is_number_unsigned()) {
      if (value.get<std::uint64_t>() > static_cast<std::uint64_t>(INT_MAX)) {
        fail(path, "the number " + value.dump() + " is too large (the largest is " + std::to_string(INT_MAX) + ").");
      }
      return value.get<int>();
    }
    if (value.is_number_integer()) {
      fail(path, "the number " + value.dump() + " is negative; expected an integer k >= 0.");
    }
    fail(path, "expected an integer k >= 0, found " + describeJson(value) + ".");
  }

  FileSelector idFile(const Json& value, const std::string& path) const {
    if (!value.is_string() || value.get<std::string>().empty()) {
      fail(path, "expected the path of a .txt or .dmat file of vertex ids (a non-empty string), found " +
                     describeJson(value) + ".");
    }
    FileSelector file;
    file.name = value.get<std::string>();
    const std::filesystem::path given(file.name);
    file.path = given.is_absolute() ? given : (folder_ / given).lexically_normal();
    const std::string extension = file.path.extension().string();
    try {
      if (extension == ".dmat") {
        for (const int id : readDmatSelection(file.path)) {
          if (id < 0) {
            throw InputError(file.path.string() + ": entry " + std::to_string(file.ids.size()) + " is " +
                             std::to_string(id) + "; a file of vertex ids holds integers >= 0.");
          }
          file.ids.push_back(id);
        }
      } else if (extension == ".txt") {
        readTextIds(file);
      } else {
        throw InputError(file.path.string() + ": expected a .txt or .dmat file of vertex ids, found the extension " +
                         jsonQuoted(extension) + ".");
      }
    } catch (const InputError& error) {
      fail(path, error.what());
    }
    if (file.ids.empty()) fail(path, file.path.string() + " holds no vertex id; the selector would choose nothing.");
    return file;
  }

  static void readTextIds(FileSelector& file) {
    const std::string text = readTextFile(file.path, "vertex id");
    for (const TextLine& line : tokenizedLines(text)) {
      for (const std::string_view token : line.tokens) {
        const auto id = parseInteger(token);
        if (!id || *id < 0 || *id > INT_MAX || token[0] == '+') {
          throw InputError(file.path.string() + ": line " + std::to_string(line.number) + ": " +
                           quoteTokens({token}) + " is not a vertex id (an integer >= 0).");
        }
        file.ids.push_back(static_cast<int>(*id));
        file.lines.push_back(line.number);
      }
    }
  }

  std::string file_;
  std::filesystem::path folder_;
};

/// The bounding box of the rest positions and how its fractions map to points.
struct Bounds {
  Eigen::Vector3d min, max;
  double diagonal;
  double tolerance;

  explicit Bounds(const Positions& positions)
      : min(positions.colwise().minCoeff().transpose()),
        max(positions.colwise().maxCoeff().transpose()),
        diagonal((max - min).norm()),
        tolerance(kOnBoundary * diagonal) {}

  Eigen::Vector3d place(const Eigen::Vector3d& p, SelectorUnits units) const {
    return units == SelectorUnits::Fraction ? Eigen::Vector3d(min + p.cwiseProduct(max - min)) : p;
  }
  double length(double r, SelectorUnits units) const { return units == SelectorUnits::Fraction ? r * diagonal : r; }
};

template <typename Inside>
std::vector<int> verticesWhere(const Positions& positions, Inside inside) {
  std::vector<int> chosen;
  for (Eigen::Index v = 0; v < positions.rows(); ++v) {
    if (inside(Eigen::Vector3d(positions.row(v).transpose()))) chosen.push_back(static_cast<int>(v));
  }
  return chosen;
}

std::vector<int> ringsAround(const RingsSelector& rings, const Positions& positions, const Triangles& triangles,
                             const Bounds& bounds) {
  const Eigen::Vector3d around = bounds.place(rings.around, rings.units);
  Eigen::Index nearest = 0;
  (positions.rowwise() - around.transpose()).rowwise().squaredNorm().minCoeff(&nearest);  // The first on a tie.
  std::vector<std::vector<int>> neighbours(static_cast<std::size_t>(positions.rows()));
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    for (int corner = 0; corner < 3; ++corner) {
      const int a = triangles(t, corner), b = triangles(t, (corner + 1) % 3);
      neighbours[static_cast<std::size_t>(a)].push_back(b);
      neighbours[static_cast<std::size_t>(b)].push_back(a);
    }
  }
  std::vector<int> depth(neighbours.size(), -1);
  std::queue<int> next;
  depth[static_cast<std::size_t>(nearest)] = 0;
  next.push(static_cast<int>(nearest));
  std::vector<int> chosen;
  while (!next.empty()) {
    const int v = next.front();
    next.pop();
    chosen.push_back(v);
    if (depth[static_cast<std::size_t>(v)] == rings.rings) continue;
    for (const int w : neighbours[static_cast<std::size_t>(v)]) {
      if (depth[static_cast<std::size_t>(w)] < 0) {
        depth[static_cast<std::size_t>(w)] = depth[static_cast<std::size_t>(v)] + 1;
        next.push(w);
      }
    }
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

std::vector<int> fileIds(const FileSelector& file, Eigen::Index vertexCount, const std::string& where) {
  for (std::size_t i = 0; i < file.ids.size(); ++i) {
    if (file.ids[i] >= vertexCount) {
      const std::string at =
          file.lines.empty() ? "entry " + std::to_string(i) : "line " + std::to_string(file.lines[i]);
      throw InputError(where + ".file: " + file.path.string() + ": " + at + ": vertex " + std::to_string(file.ids[i]) +
                       " is out of range; the mesh has " + std::to_string(vertexCount) + " vertices (ids 0 to " +
                       std::to_string(vertexCount - 1) + ").");
    }
  }
  std::vector<int> ids = file.ids;
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

std::vector<int> resolvePart(const SelectorPart& part, const Positions& positions, const Triangles& triangles,
                             const Bounds& bounds, const std::string& where) {
  const double tol = bounds.tolerance;
  if (const auto* box = std::get_if<BoxSelector>(&part)) {
    const Eigen::Vector3d low = bounds.place(box->min, box->units), high = bounds.place(box->max, box->units);
    return verticesWhere(positions, [&](const Eigen::Vector3d& x) {
      return (x.array() >= low.array() - tol).all() && (x.array() <= high.array() + tol).all();
    });
  }
  if (const auto* sphere = std::get_if<SphereSelector>(&part)) {
    const Eigen::Vector3d center = bounds.place(sphere->center, sphere->units);
    const double radius = bounds.length(sphere->radius, sphere->units) + tol;
    return verticesWhere(positions, [&](const Eigen::Vector3d& x) { return (x - center).norm() <= radius; });
  }
  if (const auto* plane = std::get_if<PlaneSelector>(&part)) {
    const Eigen::Vector3d p = bounds.place(plane->point, plane->units), n = plane->normal.normalized();
    return verticesWhere(positions, [&](const Eigen::Vector3d& x) { return (x - p).dot(n) >= -tol; });
  }
  if (const auto* side = std::get_if<SideSelector>(&part)) {
    const int a = side->axis;
    const double reach = side->fraction * (bounds.max[a] - bounds.min[a]) + tol;
    return verticesWhere(positions, [&](const Eigen::Vector3d& x) {
      return side->highest ? x[a] >= bounds.max[a] - reach : x[a] <= bounds.min[a] + reach;
    });
  }
  if (const auto* rings = std::get_if<RingsSelector>(&part)) return ringsAround(*rings, positions, triangles, bounds);
  return fileIds(std::get<FileSelector>(part), positions.rows(), where);
}

}  // namespace

std::string describeJson(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return value.get<bool>() ? "true" : "false";
    case Json::value_t::string: return "the string " + value.dump();
    case Json::value_t::array:
      return "an array of " + std::to_string(value.size()) + (value.size() == 1 ? " element" : " elements");
    case Json::value_t::object: return "an object";
    default: return "the number " + value.dump();
  }
}

bool isSelectorJson(const Json& value) {
  if (value.is_object()) return true;
  return value.is_array() && std::any_of(value.begin(), value.end(), [](const Json& item) { return item.is_object(); });
}

bool namesSelectorKind(const Json& value) {
  return value.is_object() && std::any_of(std::begin(kKinds), std::end(kKinds),
                                          [&value](const char* kind) { return value.contains(kind); });
}

VertexSelector readVertexSelector(const Json& value, const std::string& file, const std::string& path,
                                  const std::filesystem::path& folder) {
  const SelectorReader reader(file, folder);
  if (value.is_object()) return VertexSelector({reader.part(value, path)}, false);
  if (!value.is_array() || value.empty()) {
    reader.fail(path, "expected a selector object or an array of them, found " + describeJson(value) + ".");
  }
  std::vector<SelectorPart> parts;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string place = path + "[" + std::to_string(i) + "]";
    if (!value[i].is_object()) {
      reader.fail(place, "expected a selector object, found " + describeJson(value[i]) +
                             "; an array is either vertex ids or selectors, not both.");
    }
    parts.push_back(reader.part(value[i], place));
  }
  return VertexSelector(std::move(parts), true);
}

VertexSelector::VertexSelector(std::vector<SelectorPart> parts, bool listed)
    : parts_(std::move(parts)), listed_(listed) {}

VertexSelector VertexSelector::parse(std::string_view json, const std::string& where,
                                     const std::filesystem::path& folder) {
  Json value;
  try {
    value = Json::parse(json.begin(), json.end());
  } catch (const Json::exception& error) {
    std::string detail = error.what();
    const auto at = detail.find("] ");
    throw InputError(where + ": the selector is not valid JSON (" +
                     (at == std::string::npos ? detail : detail.substr(at + 2)) + ").");
  }
  return readVertexSelector(value, "", where, folder);
}

std::vector<int> VertexSelector::resolve(const Positions& positions, const Triangles& triangles,
                                         const std::string& where) const {
  if (parts_.empty()) throw InputError(where + ": the selector has no part and chooses no vertex.");
  if (positions.rows() == 0) throw InputError(where + ": the mesh has no vertex to choose.");
  const Bounds bounds(positions);
  std::vector<int> chosen;
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    const std::string place = listed_ ? where + "[" + std::to_string(i) + "]" : where;
    const std::vector<int> ids = resolvePart(parts_[i], positions, triangles, bounds, place);
    if (ids.empty()) {
      throw InputError(place + ": " + describeSelectorPart(parts_[i]) +
                       " chose no vertex; widen it, or check it against the mesh's bounding box " +
                       point(bounds.min) + " to " + point(bounds.max) + ".");
    }
    chosen.insert(chosen.end(), ids.begin(), ids.end());
  }
  std::sort(chosen.begin(), chosen.end());
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  return chosen;
}

std::string describeSelectorPart(const SelectorPart& part) {
  if (const auto* box = std::get_if<BoxSelector>(&part)) {
    return "the box from " + point(box->min) + " to " + point(box->max) + unitsSuffix(box->units);
  }
  if (const auto* sphere = std::get_if<SphereSelector>(&part)) {
    return "the sphere of radius " + number(sphere->radius) + " around " + point(sphere->center) +
           unitsSuffix(sphere->units);
  }
  if (const auto* plane = std::get_if<PlaneSelector>(&part)) {
    return "the side of the plane through " + point(plane->point) + unitsSuffix(plane->units) + " that " +
           point(plane->normal) + " points to";
  }
  if (const auto* side = std::get_if<SideSelector>(&part)) {
    const char axis[] = {static_cast<char>('x' + side->axis), '\0'};
    return std::string(side->highest ? "the highest " : "the lowest ") + number(side->fraction * 100) + "% along " +
           axis;
  }
  if (const auto* rings = std::get_if<RingsSelector>(&part)) {
    const std::string nearest = "the vertex nearest " + point(rings->around) + unitsSuffix(rings->units);
    if (rings->rings == 0) return nearest;
    return nearest + " with " + counted(rings->rings, "ring", "rings") + " around it";
  }
  return "the ids in " + std::get<FileSelector>(part).name;
}

std::string VertexSelector::description() const {
  if (parts_.size() == 1) return describeSelectorPart(parts_.front());
  std::string text = "the union of ";
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    text += (i == 0 ? "" : i + 1 == parts_.size() ? " and " : ", ") + describeSelectorPart(parts_[i]);
  }
  return text;
}

}  // namespace arap
