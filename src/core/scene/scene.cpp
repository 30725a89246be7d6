#include "arap/scene.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "arap/atomic_file.h"
#include "arap/errors.h"
#include "arap/selection_io.h"
#include "text_file.h"
#include "vertex_selector_json.h"

namespace arap {
namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

/// How close rotationAboutAxis(axis, degrees) must rebuild a handle's linear part for it to be written as "rotate":
/// the round-trip promise of writeScene.
constexpr double kRotationRoundTrip = 1e-12;

/// Flat arrays are wrapped once a line is this long, so that long vertex lists stay readable.
constexpr std::size_t kWrapColumn = 100;

std::string quoted(const std::string& text) { return Json(text).dump(); }

/// A JSON value as a message names it (describeJson, shared with the selector reader).
std::string describe(const Json& value) { return describeJson(value); }

std::string join(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : ", ") + word;
  return text;
}

/// Reads the parts of a scene; every message names the scene file and the JSON path of the problem.
class SceneReader {
 public:
  explicit SceneReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw InputError(file_ + ": " + (path.empty() ? std::string("top level") : path) + ": " + problem);
  }

  void requireObject(const Json& value, const std::string& path, const char* what) const {
    if (!value.is_object()) {
      fail(path, std::string("expected ") + what + " (a JSON object), found " + describe(value) + ".");
    }
  }

  void checkKeys(const Json& object, const std::string& path, const std::vector<std::string>& allowed) const {
    for (const auto& item : object.items()) {
      const bool known =
          std::any_of(allowed.begin(), allowed.end(), [&](const std::string& key) { return item.key() == key; });
      if (!known) fail(path, "unknown key " + quoted(item.key()) + "; expected " + join(allowed) + ".");
    }
  }

  double finiteNumber(const Json& value, const std::string& path) const {
    if (!value.is_number()) fail(path, "expected a number, found " + describe(value) + ".");
    const double number = value.get<double>();
    if (!std::isfinite(number)) fail(path, "the number " + value.dump() + " is not finite.");
    return number;
  }

  Eigen::Vector3d vector3(const Json& value, const std::string& path) const {
    if (!value.is_array() || value.size() != 3) {
      fail(path, "expected an array of 3 numbers, found " + describe(value) + ".");
    }
    Eigen::Vector3d result;
    for (std::size_t i = 0; i < 3; ++i) {
      result[static_cast<Eigen::Index>(i)] = finiteNumber(value[i], path + "[" + std::to_string(i) + "]");
    }
    return result;
  }

  /// A vertex id or group number: a JSON integer in [0, INT_MAX].
  int nonNegativeInteger(const Json& value, const std::string& path, const char* what) const {
    if (value.is_number_unsigned()) {
      const auto number = value.get<std::uint64_t>();
      if (number > static_cast<std::uint64_t>(INT_MAX)) {
        fail(path, std::string(what) + " " + value.dump() + " is too large (the largest is " + std::to_string(INT_MAX) +
                       ").");
      }
      return static_cast<int>(number);
    }
    if (value.is_number_integer()) {
      fail(path, std::string(what) + " " + value.dump() + " is negative; expected an integer >= 0.");
    }
    fail(path, std::string("expected ") + what + " (an integer >= 0), found " + describe(value) + ".");
  }

  /// An array of distinct vertex ids.
  std::vector<int> idList(const Json& value, const std::string& path) const {
    if (!value.is_array()) fail(path, "expected an array of vertex ids, found " + describe(value) + ".");
    std::vector<int> ids;
    std::map<int, std::size_t> firstAt;
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string place = path + "[" + std::to_string(i) + "]";
      const int id = nonNegativeInteger(value[i], place, "a vertex id");
      const auto [it, inserted] = firstAt.emplace(id, i);
      if (!inserted) {
        fail(place, "vertex " + std::to_string(id) + " is listed twice (also at " + path + "[" +
                        std::to_string(it->second) + "]).");
      }
      ids.push_back(id);
    }
    return ids;
  }

  /// Refuses `value` unless it is an array of `count` points, one per `each` ("vertex of the handle"); the points
  /// themselves are read by points().
  void requirePointCount(const Json& value, const std::string& path, std::size_t count, const char* each) const {
    if (!value.is_array() || value.size() != count) {
      fail(path, "expected an array of " + std::to_string(count) + " points, one per " + each + ", found " +
                     describe(value) + ".");
    }
  }

  /// The points [x, y, z] of an array.
  std::vector<Eigen::Vector3d> points(const Json& value, const std::string& path) const {
    std::vector<Eigen::Vector3d> result;
    for (std::size_t k = 0; k < value.size(); ++k) {
      result.push_back(vector3(value[k], path + "[" + std::to_string(k) + "]"));
    }
    return result;
  }

  std::string nonEmptyString(const Json& value, const std::string& path, const char* what) const {
    if (!value.is_string() || value.get<std::string>().empty()) {
      fail(path, std::string("expected ") + what + " (a non-empty string), found " + describe(value) + ".");
    }
    return value.get<std::string>();
  }

  Eigen::Matrix3d matrix3(const Json& value, const std::string& path) const {
    if (!value.is_array() || value.size() != 3) {
      fail(path, "expected 3 rows of 3 numbers ([[a, b, c], [d, e, f], [g, h, i]]), found " + describe(value) + ".");
    }
    Eigen::Matrix3d result;
    for (std::size_t row = 0; row < 3; ++row) {
      const Eigen::Vector3d entries = vector3(value[row], path + "[" + std::to_string(row) + "]");
      result.row(static_cast<Eigen::Index>(row)) = entries.transpose();
    }
    return result;
  }

  SolverOverrides solver(const Json& value, const std::string& path) const {
    requireObject(value, path, "the solver settings");
    std::vector<std::string> keys;
    for (const SolverSetting& setting : solverSettings()) keys.emplace_back(setting.key);
    checkKeys(value, path, keys);
    SolverOverrides overrides;
    for (const SolverSetting& setting : solverSettings()) {
      const std::string key(setting.key);
      if (!value.contains(key)) continue;
      const Json& item = value[key];
      const std::string place = path + "." + key;
      std::string text;
      if (setting.kind == SettingKind::Choice) {
        if (!item.is_string()) fail(place, "expected one of " + listedAsSentence(setting.choices) +
                                               " (a string), found " + describe(item) + ".");
        text = item.get<std::string>();
      } else {
        if (!item.is_number()) fail(place, "expected a number, found " + describe(item) + ".");
        text = item.dump();
      }
      if (const auto problem = setting.check(text)) fail(place, *problem + ".");
      overrides.values.emplace_back(key, text);
    }
    return overrides;
  }

  /// The motion keys of a handle ("translate", "rotate", "matrix", "center").
  HandleMotion motion(const Json& handle, const std::string& path) const {
    HandleMotion motion;
    if (handle.contains("translate")) motion.translation = vector3(handle["translate"], path + ".translate");
    const bool rotates = handle.contains("rotate");
    const bool hasMatrix = handle.contains("matrix");
    if (rotates && hasMatrix) fail(path, "give either \"rotate\" or \"matrix\", not both.");
    if (handle.contains("center") && !hasMatrix) {
      fail(path + ".center", "a handle-level \"center\" goes with \"matrix\"; the centre of a rotation goes inside "
                             "\"rotate\".");
    }
    if (rotates) {
      const Json& rotate = handle["rotate"];
      const std::string place = path + ".rotate";
      requireObject(rotate, place, "a rotation");
      checkKeys(rotate, place, {"axis", "degrees", "center"});
      if (!rotate.contains("axis")) fail(place, "the rotation has no \"axis\"; give three numbers, e.g. [0, 0, 1].");
      if (!rotate.contains("degrees")) fail(place, "the rotation has no \"degrees\"; give its angle in degrees.");
      const Eigen::Vector3d axis = vector3(rotate["axis"], place + ".axis");
      if (axis.isZero(0)) fail(place + ".axis", "the rotation axis is the zero vector; give a non-zero direction.");
      const double degrees = finiteNumber(rotate["degrees"], place + ".degrees");
      motion.linear = HandleMotion::rotationAboutAxis(axis, degrees);
      if (rotate.contains("center")) motion.center = vector3(rotate["center"], place + ".center");
    }
    if (hasMatrix) {
      motion.linear = matrix3(handle["matrix"], path + ".matrix");
      if (handle.contains("center")) motion.center = vector3(handle["center"], path + ".center");
    }
    return motion;
  }

 private:
  std::string file_;
};

/// Parses `text`, refusing a key written twice in one object (nlohmann::json would silently keep the last one).
Json parseSceneJson(const std::string& text, const std::string& file) {
  // One frame per open object or array: the keys seen so far, and the key or index being read, to name the path.
  struct Frame {
    bool isArray = false;
    std::set<std::string> keys;
    std::string key;
    long index = -1;
  };
  std::vector<Frame> open;
  // The path of the innermost open object or array (`frames` = open.size() - 1), or of the value being read in it
  // (`frames` = open.size(), counting an array's next element).
  auto pathOf = [&open](std::size_t frames, bool nextElement) {
    std::string path;
    for (std::size_t i = 0; i < frames && i < open.size(); ++i) {
      const long index = open[i].index + (nextElement && i + 1 == open.size() ? 1 : 0);
      path += open[i].isArray ? "[" + std::to_string(index) + "]" : (path.empty() ? "" : ".") + open[i].key;
    }
    return path.empty() ? std::string("top level") : path;
  };
  const Json::parser_callback_t callback = [&](int, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        if (!open.empty() && open.back().isArray) ++open.back().index;
        open.push_back(Frame{event == Json::parse_event_t::array_start, {}, {}, -1});
        break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        if (!open.empty()) open.pop_back();
        break;
      case Json::parse_event_t::key: {
        const std::string key = parsed.get<std::string>();
        if (!open.back().keys.insert(key).second) {
          throw InputError(file + ": " + pathOf(open.size() - 1, false) + ": the key " + quoted(key) +
                           " is written twice; keep one.");
        }
        open.back().key = key;
        break;
      }
      case Json::parse_event_t::value:
        if (!open.empty() && open.back().isArray) ++open.back().index;
        break;
    }
    return true;
  };
  try {
    return Json::parse(text, callback);
  } catch (const Json::parse_error& error) {
    // nlohmann's message reads "[json.exception.parse_error.101] parse error at line 3, column 14: syntax error ...";
    // keep the part from "line" on.
    std::string detail = error.what();
    const auto at = detail.find("at line ");
    detail = at == std::string::npos ? detail : detail.substr(at + 3);
    throw InputError(file + ": " + detail + " (the scene file is not valid JSON).");
  } catch (const Json::out_of_range& error) {
    // nlohmann refuses a number too large for a double ("1e999") without a position; the open frames know the path.
    std::string detail = error.what();
    const auto first = detail.find('\''), last = detail.rfind('\'');
    const std::string number = first < last ? detail.substr(first + 1, last - first - 1) : detail;
    throw InputError(file + ": " + pathOf(open.size(), true) + ": the number " + number +
                     " is too large to be finite.");
  }
}

std::filesystem::path resolveAgainst(const std::filesystem::path& folder, const std::string& path) {
  const std::filesystem::path given(path);
  return given.is_absolute() ? given : (folder / given).lexically_normal();
}

/// Writes `value` as indented JSON, with arrays that hold no objects on one (wrapped) line.
void emit(std::ostream& out, const OrderedJson& value, int indent, std::size_t& column) {
  const auto text = [&out, &column](const std::string& piece) {
    out << piece;
    const auto newline = piece.rfind('\n');
    column = newline == std::string::npos ? column + piece.size() : piece.size() - newline - 1;
  };
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  const std::string inner(static_cast<std::size_t>(indent) + 2, ' ');
  if (value.is_object()) {
    if (value.empty()) return text("{}");
    text("{\n");
    std::size_t i = 0;
    for (const auto& item : value.items()) {
      text(inner + quoted(item.key()) + ": ");
      emit(out, item.value(), indent + 2, column);
      text(++i < value.size() ? ",\n" : "\n");
    }
    return text(pad + "}");
  }
  if (value.is_array()) {
    const bool flat =
        std::none_of(value.begin(), value.end(), [](const OrderedJson& item) { return item.is_object(); });
    if (!flat) {
      text("[\n");
      for (std::size_t i = 0; i < value.size(); ++i) {
        text(inner);
        emit(out, value[i], indent + 2, column);
        text(i + 1 < value.size() ? ",\n" : "\n");
      }
      return text(pad + "]");
    }
    text("[");
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (i > 0) text(column >= kWrapColumn ? ",\n" + inner : ", ");
      emit(out, value[i], indent + 2, column);
    }
    return text("]");
  }
  text(value.dump());
}

void requireFinite(bool finite, const std::filesystem::path& path, const std::string& what) {
  if (!finite) {
    throw OutputError("Could not write " + path.string() + ": " + what +
                      " is not finite, and JSON cannot hold it; no file was changed.");
  }
}

OrderedJson vectorJson(const Eigen::Vector3d& v) { return OrderedJson::array({v.x(), v.y(), v.z()}); }

/// An array of points [x, y, z]; refuses a point that is not finite, calling it `what`.
OrderedJson pointsJson(const std::vector<Eigen::Vector3d>& points, const std::filesystem::path& path,
                       const std::string& what) {
  OrderedJson array = OrderedJson::array();
  for (const auto& p : points) {
    requireFinite(p.allFinite(), path, what);
    array.push_back(vectorJson(p));
  }
  return array;
}

/// `value` rounded to `digits` significant decimal digits.
double roundToDigits(double value, int digits) {
  std::ostringstream text;
  text.precision(digits);
  text << value;
  return std::stod(text.str());
}

/// The handle's linear part as axis and degrees, when rotationAboutAxis rebuilds it to kRotationRoundTrip.
std::optional<std::pair<Eigen::Vector3d, double>> asRotation(const Eigen::Matrix3d& linear) {
  // A rotation has orthonormal columns; anything else (a scale, a shear, a reflection) is left to "matrix".
  if (!(linear.transpose() * linear).isIdentity(1e-9) || linear.determinant() < 0) return std::nullopt;
  const Eigen::AngleAxisd angleAxis(linear);
  if (!angleAxis.axis().allFinite() || !std::isfinite(angleAxis.angle())) return std::nullopt;
  // AngleAxis gives 29.999999999999993 for a rotation read as 30 degrees; write the shortest decimals that still
  // rebuild the matrix to kRotationRoundTrip, so that a person reading the file sees 30. At 17 digits the values are
  // AngleAxis's own.
  for (int digits = 6; digits <= 17; ++digits) {
    Eigen::Vector3d axis;
    for (int i = 0; i < 3; ++i) axis[i] = roundToDigits(angleAxis.axis()[i], digits);
    const double degrees = roundToDigits(angleAxis.angle() * 180.0 / M_PI, digits);
    if (axis.isZero(0)) continue;
    const Eigen::Matrix3d rebuilt = HandleMotion::rotationAboutAxis(axis, degrees);
    if ((rebuilt - linear).cwiseAbs().maxCoeff() <= kRotationRoundTrip) return std::make_pair(axis, degrees);
  }
  return std::nullopt;
}

/// The mesh path as the scene file writes it: relative to the scene's folder when the two share a folder below the
/// root, absolute otherwise (a path up to the root and down again helps nobody).
std::string meshPathForScene(const std::filesystem::path& mesh, const std::filesystem::path& scenePath) {
  const auto folder = std::filesystem::absolute(scenePath).parent_path().lexically_normal();
  const auto absolute = std::filesystem::absolute(mesh).lexically_normal();
  auto f = folder.begin();
  auto m = absolute.begin();
  int shared = 0;
  for (; f != folder.end() && m != absolute.end() && *f == *m; ++f, ++m) ++shared;
  const auto relative = absolute.lexically_relative(folder);
  // `shared` counts the root ("/") too.
  return (shared >= 2 && !relative.empty() ? relative : absolute).generic_string();
}

}  // namespace

SolverOverrides SolverOverrides::allOf(const SolverOptions& options) {
  SolverOverrides overrides;
  for (const SolverSetting& setting : solverSettings()) overrides.values.emplace_back(setting.key, setting.get(options));
  return overrides;
}

std::optional<std::string> SolverOverrides::value(std::string_view key) const {
  for (const auto& [name, text] : values) {
    if (name == key) return text;
  }
  return std::nullopt;
}

void SolverOverrides::applyTo(SolverOptions& options) const {
  for (const auto& [key, text] : values) {
    const SolverSetting* setting = findSolverSetting(key);
    if (setting && !setting->check(text)) setting->set(options, text);
  }
}

std::vector<std::string> Scene::resolveSelectors(const Positions& positions, const Triangles& triangles) {
  // Every selector first, so that a refused one leaves the scene as it was.
  std::vector<std::vector<int>> chosen;
  for (const SceneSelector& kept : selectors) {
    chosen.push_back(kept.selector.resolve(positions, triangles, kept.file + ": " + kept.key));
  }
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < selectors.size(); ++i) {
    const SceneSelector& kept = selectors[i];
    std::vector<int>& ids = chosen[i];
    lines.push_back(kept.key + ": " + kept.selector.description() + " chose " +
                    counted(static_cast<std::int64_t>(ids.size()), "vertex", "vertices") + ".");
    Constraints& stage = kept.stage < 0 ? constraints : baked.at(static_cast<std::size_t>(kept.stage));
    if (kept.joinsRegion && stage.region) {
      std::vector<int>& region = *stage.region;
      region.insert(region.end(), ids.begin(), ids.end());
      std::sort(region.begin(), region.end());
      region.erase(std::unique(region.begin(), region.end()), region.end());
    }
    switch (kept.target) {
      case SceneSelector::Target::Fixed: {
        // The stable groups of a selection, appended when the scene was read, stay after the chosen vertices.
        const std::set<int> taken(ids.begin(), ids.end());
        for (const int v : stage.stable) {
          if (!taken.count(v)) ids.push_back(v);
        }
        stage.stable = std::move(ids);
        break;
      }
      case SceneSelector::Target::Handle: stage.handles.at(kept.handle).vertices = std::move(ids); break;
      case SceneSelector::Target::Region: stage.region = std::move(ids); break;
    }
  }
  selectors.clear();
  return lines;
}

void Scene::validate(int vertexCount, const std::filesystem::path& scenePath) const {
  if (!selectors.empty()) {
    throw InputError(scenePath.string() + ": " + selectors.front().key + ": " +
                     selectors.front().selector.description() +
                     " is a selector not yet resolved against the mesh; resolve the scene's selectors "
                     "(Scene::resolveSelectors) before using its constraints.");
  }
  if (selectionLength && *selectionLength != vertexCount) {
    throw InputError(scenePath.string() + ": selection: the selection file has " + std::to_string(*selectionLength) +
                     " entries, but the mesh has " + std::to_string(vertexCount) +
                     " vertices; it needs one entry per vertex (is it the selection of another mesh?).");
  }
  for (std::size_t i = 0; i < baked.size(); ++i) {
    baked[i].validate(vertexCount, scenePath.string() + ": baked[" + std::to_string(i) + "]");
  }
  constraints.validate(vertexCount, scenePath.string());
}

namespace {

/// Where a stage's selectors go: the scene's list, the stage's index (-1 for the scene's own constraints) and the
/// folder their files are found in.
struct SelectorSink {
  std::vector<SceneSelector>& selectors;
  int stage;
  std::filesystem::path folder;

  /// Keeps `value` at `key` as a selector for `target` (handle `handle`) when it is one; false for an id list.
  bool keep(const SceneReader& reader, const Json& value, const std::string& key, SceneSelector::Target target,
            std::size_t handle = 0) {
    if (!isSelectorJson(value)) return false;
    SceneSelector kept;
    kept.file = reader.file();
    kept.key = key;
    kept.stage = stage;
    kept.target = target;
    kept.handle = handle;
    kept.selector = readVertexSelector(value, reader.file(), key, folder);
    selectors.push_back(std::move(kept));
    return true;
  }
};

/// The scene's selection as its constraints read it: the group of each vertex (-1 for none), read from the file
/// `name`; `given` when the scene names one.
struct SceneSelection {
  std::vector<int> groups;
  std::string name;
  bool given = false;
};

/// Why positions cannot go with a selector: they go one per listed id. `key` holds the selector; `what` names the
/// positions ("fixed", "start").
std::string positionsBesideSelector(const char* key, const char* what) {
  return std::string("cannot be combined with a selector in \"") + key + "\"; " + what +
         " positions go one per listed id, so list the ids instead.";
}

/// Reads the constraint keys of one object (the scene, or one of its "baked" stages) against the scene's selection,
/// JSON paths written after `prefix`; selectors go to `sink`, their lists left empty. One reader per object.
class ConstraintsReader {
 public:
  ConstraintsReader(const SceneReader& reader, std::string prefix, const SceneSelection& selection, SelectorSink& sink)
      : reader_(reader),
        prefix_(std::move(prefix)),
        selection_(selection),
        sink_(sink),
        firstSelector_(sink.selectors.size()) {}

  Constraints read(const Json& object) {
    if (object.contains("fixed")) readFixed(object["fixed"]);
    if (object.contains("fixed_positions")) readFixedPositions(object["fixed_positions"]);
    if (object.contains("handles")) readHandles(object["handles"]);
    if (object.contains("region")) readRegion(object["region"]);
    holdUnmovedGroups();
    if (regionGroup_) addConstrainedToRegion();
    return std::move(constraints_);
  }

 private:
  void readFixed(const Json& fixed) {
    fixedBySelector_ = sink_.keep(reader_, fixed, prefix_ + "fixed", SceneSelector::Target::Fixed);
    if (!fixedBySelector_) constraints_.stable = reader_.idList(fixed, prefix_ + "fixed");
  }

  void readFixedPositions(const Json& positions) {
    const std::string key = prefix_ + "fixed_positions";
    if (fixedBySelector_) reader_.fail(key, positionsBesideSelector("fixed", "fixed"));
    reader_.requirePointCount(positions, key, constraints_.stable.size(), "\"fixed\" vertex");
    if (selection_.given) {
      reader_.fail(key, "cannot be combined with a \"selection\", whose unmoved groups stay at rest.");
    }
    constraints_.stablePositions = reader_.points(positions, key);
  }

  void readHandles(const Json& handles) {
    if (!handles.is_array()) {
      reader_.fail(prefix_ + "handles", "expected an array of handle objects, found " + describe(handles) + ".");
    }
    for (std::size_t i = 0; i < handles.size(); ++i) constraints_.handles.push_back(readHandle(handles[i], i));
  }

  HandleGroup readHandle(const Json& handle, std::size_t i) {
    const std::string place = handlePath(i);
    reader_.requireObject(handle, place, "a handle");
    reader_.checkKeys(handle, place,
                      {"vertices", "group", "start_positions", "translate", "rotate", "matrix", "center"});
    const bool listed = handle.contains("vertices");
    const bool grouped = handle.contains("group");
    if (listed == grouped) {
      reader_.fail(place, listed ? "give either \"vertices\" or \"group\", not both."
                                 : "a handle needs \"vertices\" (a list of vertex ids) or \"group\" (a group number "
                                   "of the scene's selection).");
    }
    HandleGroup group;
    bool bySelector = false;
    if (listed) {
      const std::string key = place + ".vertices";
      bySelector = sink_.keep(reader_, handle["vertices"], key, SceneSelector::Target::Handle, i);
      if (!bySelector) {
        group.vertices = reader_.idList(handle["vertices"], key);
        if (group.vertices.empty()) reader_.fail(key, "the list is empty; a handle needs at least one vertex.");
      }
    } else {
      group.vertices = handleGroupVertices(handle["group"], place + ".group", i);
    }
    if (handle.contains("start_positions")) {
      const std::string key = place + ".start_positions";
      if (bySelector) reader_.fail(key, positionsBesideSelector("vertices", "start"));
      reader_.requirePointCount(handle["start_positions"], key, group.vertices.size(), "vertex of the handle");
      group.startPositions = reader_.points(handle["start_positions"], key);
    }
    group.motion = reader_.motion(handle, place);
    return group;
  }

  // The vertices of the selection group that handle `i` moves, read at `place`; a group belongs to one handle.
  std::vector<int> handleGroupVertices(const Json& value, const std::string& place, std::size_t i) {
    const int k = groupNumber(value, place, "list the \"vertices\"");
    const auto [owner, inserted] = groupOwner_.emplace(k, i);
    if (!inserted) {
      reader_.fail(place, "group " + std::to_string(k) + " is already moved by " + handlePath(owner->second) +
                              "; a group belongs to one handle only.");
    }
    return groupVertices(k, place);
  }

  // The region: listed, chosen by a selector, or a selection group (which then is no stable group) that every
  // constrained vertex joins (addConstrainedToRegion).
  void readRegion(const Json& region) {
    const std::string place = prefix_ + "region";
    // An object is a group ({"group": k}) unless it names a selector kind.
    const bool bySelector = (!region.is_object() || (!region.contains("group") && namesSelectorKind(region))) &&
                            sink_.keep(reader_, region, place, SceneSelector::Target::Region);
    if (bySelector) return;  // Chosen once the mesh is known.
    if (!region.is_object()) {
      constraints_.region = reader_.idList(region, place);
      return;
    }
    reader_.checkKeys(region, place, {"group"});
    if (!region.contains("group")) {
      reader_.fail(place, "expected an array of vertex ids or {\"group\": k} (a group of the scene's selection).");
    }
    const int k = groupNumber(region["group"], place + ".group", "list the region's vertices");
    if (groupOwner_.count(k)) {
      reader_.fail(place + ".group", "group " + std::to_string(k) + " is moved by " + handlePath(groupOwner_.at(k)) +
                                         "; the region is the group that may move.");
    }
    regionGroup_ = k;
    regionGroupVertices_ = groupVertices(k, place + ".group");
  }

  // Every selection group that no handle moves and that is not the region stays where it is (libigl's tutorial 405
  // constrains every S >= 0).
  void holdUnmovedGroups() {
    const std::vector<int>& selection = selection_.groups;
    if (selection.empty()) return;
    std::set<int> stable(constraints_.stable.begin(), constraints_.stable.end());
    std::map<int, std::vector<int>> unmoved;
    for (std::size_t v = 0; v < selection.size(); ++v) {
      const int k = selection[v];
      const int vertex = static_cast<int>(v);
      if (k >= 0 && k != regionGroup_ && !groupOwner_.count(k) && !stable.count(vertex)) unmoved[k].push_back(vertex);
    }
    for (const auto& [k, vertices] : unmoved) {
      constraints_.stable.insert(constraints_.stable.end(), vertices.begin(), vertices.end());
    }
  }

  // The region of a selection group: its vertices and every constrained one; the vertices this object's selectors
  // choose join it when they are resolved (joinsRegion).
  void addConstrainedToRegion() {
    std::vector<int> region = constraints_.constrainedVertices();
    region.insert(region.end(), regionGroupVertices_.begin(), regionGroupVertices_.end());
    std::sort(region.begin(), region.end());
    constraints_.region = std::move(region);
    for (std::size_t i = firstSelector_; i < sink_.selectors.size(); ++i) sink_.selectors[i].joinsRegion = true;
  }

  // A group number at `place`, of the scene's selection; `instead` is the remedy for a scene without one.
  int groupNumber(const Json& value, const std::string& place, const char* instead) const {
    const int k = reader_.nonNegativeInteger(value, place, "a group number");
    if (!selection_.given) {
      reader_.fail(place, "the scene has no \"selection\" to take group " + std::to_string(k) +
                              " from; add \"selection\": \"file.dmat\" or " + instead + ".");
    }
    return k;
  }

  // The vertices of selection group `k` (read at `place`), sorted; refuses an empty group.
  std::vector<int> groupVertices(int k, const std::string& place) const {
    std::vector<int> vertices;
    for (std::size_t v = 0; v < selection_.groups.size(); ++v) {
      if (selection_.groups[v] == k) vertices.push_back(static_cast<int>(v));
    }
    if (vertices.empty()) {
      reader_.fail(place, "the selection " + selection_.name + " has no vertex in group " + std::to_string(k) + ".");
    }
    return vertices;
  }

  std::string handlePath(std::size_t i) const { return prefix_ + "handles[" + std::to_string(i) + "]"; }

  const SceneReader& reader_;
  const std::string prefix_;
  const SceneSelection& selection_;
  SelectorSink& sink_;
  const std::size_t firstSelector_;  // The first of sink_'s selectors that this object adds.

  Constraints constraints_;
  bool fixedBySelector_ = false;
  std::map<int, std::size_t> groupOwner_;  // Selection group -> index of the handle that moves it.
  std::optional<int> regionGroup_;         // The selection group that is the region, if one is.
  std::vector<int> regionGroupVertices_;   // ... and its vertices.
};

}  // namespace

Scene readScene(const std::filesystem::path& path) {
  const std::string file = path.string();
  const Json root = parseSceneJson(readTextFile(path, "scene"), file);
  const SceneReader reader(file);
  reader.requireObject(root, "", "a scene");
  reader.checkKeys(root, "",
                   {"mesh", "selection", "fixed", "fixed_positions", "handles", "region", "baked", "solver"});
  const std::filesystem::path folder = path.parent_path();

  Scene scene;
  if (root.contains("mesh")) {
    scene.mesh = resolveAgainst(folder, reader.nonEmptyString(root["mesh"], "mesh", "a mesh path"));
  }

  SceneSelection selection;
  if (root.contains("selection")) {
    const auto selectionPath =
        resolveAgainst(folder, reader.nonEmptyString(root["selection"], "selection", "a .dmat path"));
    selection.name = selectionPath.string();
    selection.given = true;
    try {
      selection.groups = readDmatSelection(selectionPath);
    } catch (const InputError& error) {
      reader.fail("selection", error.what());
    }
    scene.selectionLength = static_cast<int>(selection.groups.size());
  }

  SelectorSink sink{scene.selectors, -1, folder};
  scene.constraints = ConstraintsReader(reader, "", selection, sink).read(root);
  if (root.contains("baked")) {
    const Json& stages = root["baked"];
    if (!stages.is_array()) {
      reader.fail("baked", "expected an array of earlier edits (objects with fixed, handles, region), found " +
                               describe(stages) + ".");
    }
    for (std::size_t i = 0; i < stages.size(); ++i) {
      const std::string place = "baked[" + std::to_string(i) + "]";
      reader.requireObject(stages[i], place, "an earlier edit");
      reader.checkKeys(stages[i], place, {"fixed", "fixed_positions", "handles", "region"});
      SelectorSink stageSink{scene.selectors, static_cast<int>(i), folder};
      scene.baked.push_back(ConstraintsReader(reader, place + ".", selection, stageSink).read(stages[i]));
    }
  }
  if (root.contains("solver")) scene.solver = reader.solver(root["solver"], "solver");
  return scene;
}

namespace {

// The constraint keys of `constraints` into `object` (the scene, or one of its "baked" stages) written to `path`.
void writeConstraints(OrderedJson& object, const Constraints& constraints, const std::filesystem::path& path) {
  object["fixed"] = constraints.stable;
  if (!constraints.stablePositions.empty()) {
    object["fixed_positions"] = pointsJson(constraints.stablePositions, path, "a fixed position");
  }
  OrderedJson handles = OrderedJson::array();
  for (std::size_t i = 0; i < constraints.handles.size(); ++i) {
    const HandleGroup& group = constraints.handles[i];
    const HandleMotion& motion = group.motion;
    const std::string name = "the motion of handle " + std::to_string(i);
    requireFinite(motion.linear.allFinite() && motion.translation.allFinite() &&
                      (!motion.center || motion.center->allFinite()),
                  path, name);
    OrderedJson handle = OrderedJson::object();
    handle["vertices"] = group.vertices;
    if (!group.startPositions.empty()) {
      handle["start_positions"] = pointsJson(group.startPositions, path, "a start position of handle " + std::to_string(i));
    }
    if (!motion.translation.isZero(0)) handle["translate"] = vectorJson(motion.translation);
    if (motion.linear != Eigen::Matrix3d::Identity() || motion.center) {
      if (const auto rotation = asRotation(motion.linear)) {
        OrderedJson rotate = OrderedJson::object();
        rotate["axis"] = vectorJson(rotation->first);
        rotate["degrees"] = rotation->second;
        if (motion.center) rotate["center"] = vectorJson(*motion.center);
        handle["rotate"] = std::move(rotate);
      } else {
        OrderedJson matrix = OrderedJson::array();
        for (int row = 0; row < 3; ++row) matrix.push_back(vectorJson(motion.linear.row(row).transpose()));
        handle["matrix"] = std::move(matrix);
        if (motion.center) handle["center"] = vectorJson(*motion.center);
      }
    }
    handles.push_back(std::move(handle));
  }
  object["handles"] = std::move(handles);
  if (constraints.region) object["region"] = *constraints.region;
}

}  // namespace

void writeScene(const std::filesystem::path& path, const Scene& scene) {
  if (!scene.selectors.empty()) {
    throw OutputError("Could not write " + path.string() + ": " + scene.selectors.front().key +
                      " is chosen by a selector not yet resolved against the mesh, and the file would lose those "
                      "vertices; resolve the scene's selectors first. No file was changed.");
  }
  OrderedJson root = OrderedJson::object();
  if (scene.mesh) {
    root["mesh"] = meshPathForScene(*scene.mesh, path);
  }
  writeConstraints(root, scene.constraints, path);
  if (!scene.baked.empty()) {
    OrderedJson stages = OrderedJson::array();
    for (const Constraints& stage : scene.baked) {
      OrderedJson object = OrderedJson::object();
      writeConstraints(object, stage, path);
      stages.push_back(std::move(object));
    }
    root["baked"] = std::move(stages);
  }

  OrderedJson settings = OrderedJson::object();
  for (const auto& [key, text] : scene.solver.values) {
    const SolverSetting* setting = findSolverSetting(key);
    if (!setting || setting->check(text)) {
      throw OutputError(path.string() + ": cannot write the solver setting " + key + " = \"" + text +
                        "\"; it is not a valid setting.");
    }
    if (setting->kind == SettingKind::Choice) {
      settings[key] = text;
    } else {
      settings[key] = OrderedJson::parse(text);
    }
  }
  if (!settings.empty()) root["solver"] = std::move(settings);

  writeFileAtomically(path, [&root](std::ostream& out) {
    std::size_t column = 0;
    emit(out, root, 0, column);
    out << "\n";
  });
}

}  // namespace arap
