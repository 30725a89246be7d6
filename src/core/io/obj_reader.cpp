#include "obj_reader.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <map>

#include "arap/errors.h"
#include "file_layout.h"
#include "material_library.h"
#include "text_file.h"

namespace arap {
namespace {

/// Statements the project keeps verbatim without reading them: other elements and free-form geometry.
bool isVerbatimStatement(std::string_view keyword) {
  static const std::string_view kVerbatim[] = {
      "vp",         "s",         "mg",   "maplib", "usemap", "lod",  "bevel", "c_interp", "d_interp",
      "shadow_obj", "trace_obj", "l",    "p",      "cstype", "deg",  "bmat",  "step",     "curv",
      "curv2",      "surf",      "parm", "trim",   "hole",   "scrv", "sp",    "end",      "con"};
  return std::find(std::begin(kVerbatim), std::end(kVerbatim), keyword) != std::end(kVerbatim);
}

/// One of the three index pools a face corner refers to (v, vt, vn) as the file defines it so far.
struct IndexPool {
  const char* element;  // "vertex", "texture coordinate", "normal"
  const char* plural;
  std::int64_t defined = 0;
};

/// A face corner as written: 0-based indices into the three pools, -1 for a missing texture coordinate or normal.
/// A positive index is checked once the whole file is read, so that the message can give the final count.
struct RawCorner {
  std::int64_t vertex, texCoord, normal;
};

class ObjParser {
 public:
  explicit ObjParser(const std::filesystem::path& path)
      : path_(path),
        name_(path.string()),
        layout_(readLayout(path, ObjLayout{})),
        soup_(startSoup(path, MeshFormat::Obj, 1)) {}

  PolygonSoup parse() {
    ObjLayout& layout = std::get<ObjLayout>(layout_->details);
    for (const TextLine& line : tokenizedLines(layout_->text)) {
      const std::string_view keyword = line.tokens[0];
      if (keyword == "v") {
        readVertex(line, layout);
      } else if (keyword == "vt") {
        readTexCoord(line);
        keepVerbatim(line, layout);
      } else if (keyword == "vn") {
        readNormal(line);
        layout.statements.push_back({ObjStatement::Kind::Normal, static_cast<int>(normals_.size()) - 1, 0, {}});
      } else if (keyword == "f") {
        readFace(line);
        keepVerbatim(line, layout);
      } else if (keyword == "mtllib") {
        const int first = static_cast<int>(soup_.document.materialLibraries.size());
        for (std::size_t k = 1; k < line.tokens.size(); ++k) {
          soup_.document.materialLibraries.emplace_back(line.tokens[k]);
          libraryLines_.push_back(line.number);
        }
        layout.statements.push_back(
            {ObjStatement::Kind::MaterialLibrary, first, static_cast<int>(line.tokens.size()) - 1, {}});
      } else if (keyword == "usemtl") {
        currentMaterial_ = line.tokens.size() > 1 ? materialIndex(std::string(line.tokens[1])) : -1;
        keepVerbatim(line, layout);
      } else if (keyword == "g" || keyword == "o") {
        for (std::size_t k = 1; k < line.tokens.size(); ++k) addGroup(std::string(line.tokens[k]));
        keepVerbatim(line, layout);
      } else if (isVerbatimStatement(keyword)) {
        keepVerbatim(line, layout);
      } else {
        fail(line.number, "this is not an OBJ statement: " + quoteTokens(line.tokens) +
                              " (expected v, f or one of vt, vn, vp, o, g, s, mtllib, usemtl, l).");
      }
    }
    resolveFaces();
    finishAttributes();
    soup_.document.layout = std::move(layout_);
    return std::move(soup_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw InputError(name_ + ": line " + std::to_string(line) + ": " + problem);
  }

  /// Keeps the statement as written, without its comment; a run of such statements is one span (comments and
  /// blank lines between them included), so that a million faces cost one entry.
  void keepVerbatim(const TextLine& line, ObjLayout& layout) {
    const TextSpan span = layout_->spanOf(line.tokens.front(), line.tokens.back());
    if (!layout.statements.empty() && layout.statements.back().kind == ObjStatement::Kind::Verbatim) {
      TextSpan& previous = layout.statements.back().text;
      previous.size = span.begin + span.size - previous.begin;
      return;
    }
    layout.statements.push_back({ObjStatement::Kind::Verbatim, 0, 0, span});
  }

  double number(const TextLine& line, std::size_t k, const std::string& what) const {
    const auto value = parseFiniteDouble(line.tokens[k]);
    if (!value) {
      fail(line.number, what + " has the value '" + std::string(line.tokens[k]) + "', which is not a finite number.");
    }
    return *value;
  }

  void readVertex(const TextLine& line, ObjLayout& layout) {
    const std::size_t size = line.tokens.size();
    if (size < 4 || size > 8) {
      fail(line.number, "a vertex should be 'v x y z' (optionally followed by w or a colour), but the line reads " +
                            quoteTokens(line.tokens) + ".");
    }
    const std::string what = "vertex " + std::to_string(soup_.points.size() + 1);
    Eigen::Vector3d point;
    for (int k = 0; k < 3; ++k) point[k] = number(line, static_cast<std::size_t>(k) + 1, what);
    // After x y z: w (one value) or a colour r g b [a] (three or four), which the common extension writes in [0, 1].
    Eigen::Vector4f colour(0, 0, 0, 1);
    bool coloured = size == 7 || size == 8;
    for (std::size_t k = 4; coloured && k < size; ++k) {
      const auto value = parseFiniteDouble(line.tokens[k]);
      coloured = value.has_value();
      if (coloured) colour[static_cast<int>(k - 4)] = static_cast<float>(*value);
    }
    if (coloured) {
      colours_.push_back(colour);
    } else {
      allColoured_ = false;
    }
    const TextSpan tail = size > 4 ? layout_->spanOf(line.tokens[4], line.tokens.back()) : TextSpan{};
    layout.statements.push_back({ObjStatement::Kind::Vertex, static_cast<int>(soup_.points.size()), 0, tail});
    soup_.points.push_back(point);
    soup_.pointLines.push_back(line.number);
  }

  void readTexCoord(const TextLine& line) {
    if (line.tokens.size() < 2 || line.tokens.size() > 4) {
      fail(line.number,
           "a texture coordinate should be 'vt u [v [w]]', but the line reads " + quoteTokens(line.tokens) + ".");
    }
    const std::string what = "texture coordinate " + std::to_string(texCoords_.size() + 1);
    Eigen::Vector2d uv(number(line, 1, what), 0.0);
    if (line.tokens.size() > 2) uv[1] = number(line, 2, what);
    if (line.tokens.size() > 3) number(line, 3, what);
    texCoords_.push_back(uv);
  }

  void readNormal(const TextLine& line) {
    if (line.tokens.size() != 4) {
      fail(line.number, "a normal should be 'vn x y z', but the line reads " + quoteTokens(line.tokens) + ".");
    }
    const std::string what = "normal " + std::to_string(normals_.size() + 1);
    normals_.emplace_back(number(line, 1, what), number(line, 2, what), number(line, 3, what));
  }

  /// The 0-based index that the corner part `part` (1-based, or negative counting back) names in `pool`; a
  /// positive index is checked once the whole file is read, so that the message can give the final count.
  std::int64_t cornerIndex(const TextLine& line, std::string_view corner, std::string_view part, const IndexPool& pool,
                           int face) const {
    const auto index = parseInteger(part);
    if (!index) {
      fail(line.number, "face " + std::to_string(face) + " has the vertex '" + std::string(corner) +
                            "', which is not of the form a, a/b, a/b/c or a//c with whole numbers.");
    }
    if (*index == 0) {
      fail(line.number, "face " + std::to_string(face) + " refers to " + pool.element +
                            " 0, but OBJ indices start at 1 (or count back from -1).");
    }
    if (*index > 0) return *index - 1;
    // Compared as index < -defined: negating the index itself overflows for INT64_MIN.
    if (*index < -pool.defined) {
      fail(line.number,
           "face " + std::to_string(face) + " refers to " + pool.element + " " + std::to_string(*index) +
               " (counting back), but only " + std::to_string(pool.defined) + " " +
               (pool.defined == 1 ? std::string(pool.element) + " is" : std::string(pool.plural) + " are") +
               " defined before this line.");
    }
    return pool.defined + *index;
  }

  void readFace(const TextLine& line) {
    const int face = static_cast<int>(faceLines_.size()) + 1;
    if (line.tokens.size() < 4) {
      fail(line.number, "face " + std::to_string(face) + " has " +
                            counted(static_cast<std::int64_t>(line.tokens.size()) - 1, "vertex", "vertices") +
                            ", but a face needs at least 3.");
    }
    const IndexPool vertices{"vertex", "vertices", static_cast<std::int64_t>(soup_.points.size())};
    const IndexPool texCoords{"texture coordinate", "texture coordinates",
                              static_cast<std::int64_t>(texCoords_.size())};
    const IndexPool normals{"normal", "normals", static_cast<std::int64_t>(normals_.size())};
    for (std::size_t k = 1; k < line.tokens.size(); ++k) {
      const std::string_view corner = line.tokens[k];
      const std::size_t first = corner.find('/');
      const std::size_t second = first == std::string_view::npos ? first : corner.find('/', first + 1);
      const std::string_view vertexPart = corner.substr(0, first);
      const std::string_view texPart =
          first == std::string_view::npos ? std::string_view() : corner.substr(first + 1, second - first - 1);
      const std::string_view normalPart =
          second == std::string_view::npos ? std::string_view() : corner.substr(second + 1);
      // Only the texture part may be empty (a//c); a third slash is not OBJ.
      const bool wellFormed =
          (first == std::string_view::npos || !texPart.empty() || second != std::string_view::npos) &&
          (second == std::string_view::npos || (!normalPart.empty() && normalPart.find('/') == std::string_view::npos));
      if (!wellFormed) {
        fail(line.number, "face " + std::to_string(face) + " has the vertex '" + std::string(corner) +
                              "', which is not of the form a, a/b, a/b/c or a//c with whole numbers.");
      }
      corners_.push_back({cornerIndex(line, corner, vertexPart, vertices, face),
                          texPart.empty() ? -1 : cornerIndex(line, corner, texPart, texCoords, face),
                          normalPart.empty() ? -1 : cornerIndex(line, corner, normalPart, normals, face)});
    }
    faceLines_.push_back(line.number);
    faceCornerEnds_.push_back(corners_.size());
    faceMaterials_.push_back(currentMaterial_);
  }

  int materialIndex(const std::string& name) {
    const auto [found, added] = materialsByName_.emplace(name, static_cast<int>(usedMaterials_.size()));
    if (added) usedMaterials_.push_back(name);
    return found->second;
  }

  void addGroup(const std::string& name) {
    auto& groups = soup_.document.groups;
    if (std::find(groups.begin(), groups.end(), name) == groups.end()) groups.push_back(name);
  }

  /// Checks every index against the final counts and builds the polygons and their corner attributes.
  void resolveFaces() {
    const auto check = [&](int line, std::int64_t index, std::size_t count, const IndexPool& pool, int face) {
      if (index < static_cast<std::int64_t>(count)) return;
      fail(line, "face " + std::to_string(face) + " refers to " + pool.element + " " + std::to_string(index + 1) +
                     ", but the file defines " + std::to_string(count) + " " +
                     (count == 1 ? pool.element : pool.plural) + ".");
    };
    const IndexPool vertices{"vertex", "vertices", 0}, texCoords{"texture coordinate", "texture coordinates", 0},
        normals{"normal", "normals", 0};
    MeshDocument& document = soup_.document;
    bool anyTexCoord = false, anyNormal = false;
    document.cornerTexCoords.reserve(corners_.size());
    document.cornerNormals.reserve(corners_.size());
    soup_.cornerVertices.reserve(corners_.size());
    std::vector<int> polygon;
    std::size_t begin = 0;
    for (std::size_t f = 0; f < faceLines_.size(); ++f) {
      const int line = faceLines_[f], face = static_cast<int>(f) + 1;
      polygon.clear();
      for (std::size_t k = begin; k < faceCornerEnds_[f]; ++k) {
        const RawCorner& corner = corners_[k];
        check(line, corner.vertex, soup_.points.size(), vertices, face);
        check(line, corner.texCoord, texCoords_.size(), texCoords, face);
        check(line, corner.normal, normals_.size(), normals, face);
        const int vertex = static_cast<int>(corner.vertex);
        if (std::find(polygon.begin(), polygon.end(), vertex) != polygon.end()) {
          fail(line,
               "face " + std::to_string(face) + " uses vertex " + std::to_string(vertex + 1) + " more than once.");
        }
        polygon.push_back(vertex);
        document.cornerTexCoords.push_back(static_cast<int>(corner.texCoord));
        document.cornerNormals.push_back(static_cast<int>(corner.normal));
        anyTexCoord = anyTexCoord || corner.texCoord >= 0;
        anyNormal = anyNormal || corner.normal >= 0;
      }
      begin = faceCornerEnds_[f];
      appendPolygon(soup_, polygon);
    }
    soup_.faceLines = std::move(faceLines_);
    if (!anyTexCoord) document.cornerTexCoords.clear();
    if (!anyNormal) document.cornerNormals.clear();
    if (std::any_of(faceMaterials_.begin(), faceMaterials_.end(), [](int m) { return m >= 0; })) {
      document.faceMaterials = std::move(faceMaterials_);
    }
  }

  /// The attribute pools as matrices, and the materials: those of the libraries, then any `usemtl` names that no
  /// library defines (drawn in the default colour), with the faces' indices renumbered into that list.
  void finishAttributes() {
    MeshDocument& document = soup_.document;
    document.texCoords = stackedRows<Eigen::MatrixX2d>(texCoords_);
    document.normals = stackedRows<Eigen::MatrixX3d>(normals_);
    if (allColoured_ && !colours_.empty()) {
      document.vertexColors = stackedRows<Eigen::MatrixX4f>(colours_);
    }
    ObjLayout& layout = std::get<ObjLayout>(layout_->details);
    for (std::size_t k = 0; k < document.materialLibraries.size(); ++k) {
      const std::string where = name_ + ": line " + std::to_string(libraryLines_[k]);
      MaterialLibrary library =
          readMaterialLibrary(path_.parent_path() / document.materialLibraries[k], where, soup_.readerWarnings);
      for (Material& material : library.materials) document.materials.push_back(std::move(material));
      library.materials.clear();
      layout.libraries.push_back(std::move(library));
    }
    std::vector<int> renumbered(usedMaterials_.size());
    for (std::size_t k = 0; k < usedMaterials_.size(); ++k) {
      const auto known = std::find_if(document.materials.begin(), document.materials.end(),
                                      [&](const Material& m) { return m.name == usedMaterials_[k]; });
      if (known != document.materials.end()) {
        renumbered[k] = static_cast<int>(known - document.materials.begin());
      } else {
        renumbered[k] = static_cast<int>(document.materials.size());
        document.materials.push_back(Material{usedMaterials_[k], {0.8f, 0.8f, 0.8f}, {}});
      }
    }
    for (int& material : document.faceMaterials) {
      if (material >= 0) material = renumbered[material];
    }
  }

  std::filesystem::path path_;
  std::string name_;
  std::shared_ptr<FileLayout> layout_;
  PolygonSoup soup_;
  std::vector<RawCorner> corners_;
  std::vector<std::size_t> faceCornerEnds_;  // Face f's corners end at corners_[faceCornerEnds_[f]].
  std::vector<int> faceLines_;
  std::vector<int> faceMaterials_;  // Into usedMaterials_, or -1.
  std::vector<Eigen::Vector2d> texCoords_;
  std::vector<Eigen::Vector3d> normals_;
  std::vector<Eigen::Vector4f> colours_;
  bool allColoured_ = true;
  std::vector<int> libraryLines_;  // The line of each materialLibraries entry.
  std::vector<std::string> usedMaterials_;
  std::map<std::string, int> materialsByName_;
  int currentMaterial_ = -1;
};

}  // namespace

PolygonSoup parseObj(const std::filesystem::path& path) { return ObjParser(path).parse(); }

}  // namespace arap
