#include "ply_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "arap/errors.h"
#include "file_layout.h"
#include "text_file.h"

namespace arap {
namespace {

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float64;    // The value type (of the items, for a list).
  PlyType countType = PlyType::None;  // The count type of a list; None for a scalar.
};

struct PlyElement {
  std::string name;
  std::int64_t count = 0;
  int line = 0;  // Of its "element" statement.
  std::vector<PlyProperty> properties;
  int find(std::initializer_list<const char*> names) const {
    for (const char* wanted : names) {
      for (std::size_t k = 0; k < properties.size(); ++k) {
        if (properties[k].name == wanted && properties[k].countType == PlyType::None) return static_cast<int>(k);
      }
    }
    return -1;
  }
  int findList(std::initializer_list<const char*> names) const {
    for (const char* wanted : names) {
      for (std::size_t k = 0; k < properties.size(); ++k) {
        if (properties[k].name == wanted && properties[k].countType != PlyType::None) return static_cast<int>(k);
      }
    }
    return -1;
  }
};

std::optional<PlyType> plyTypeNamed(std::string_view type) {
  if (type == "char" || type == "int8") return PlyType::Int8;
  if (type == "uchar" || type == "uint8") return PlyType::UInt8;
  if (type == "short" || type == "int16") return PlyType::Int16;
  if (type == "ushort" || type == "uint16") return PlyType::UInt16;
  if (type == "int" || type == "int32") return PlyType::Int32;
  if (type == "uint" || type == "uint32") return PlyType::UInt32;
  if (type == "float" || type == "float32") return PlyType::Float32;
  if (type == "double" || type == "float64") return PlyType::Float64;
  return std::nullopt;
}

/// The roles of the vertex and face properties the document reads, as property indices (-1 when absent).
struct VertexRoles {
  int position[3], normal[3], colour[4], texCoord[2];
};
struct FaceRoles {
  int indices, colour[4], normal[3], texCoords, texNumber;
};

class PlyParser {
 public:
  explicit PlyParser(const std::filesystem::path& path)
      : name_(path.string()),
        folder_(path.parent_path()),
        layout_(readLayout(path, PlyLayout{})),
        soup_(startSoup(path, MeshFormat::Ply, 0)) {}

  PolygonSoup parse() {
    readHeader();
    findRoles();
    if (layout().encoding == PlyEncoding::Ascii) {
      readAsciiBody();
    } else {
      checkBinarySize();
      readBinaryBody();
    }
    finishAttributes();
    soup_.document.layout = std::move(layout_);
    return std::move(soup_);
  }

 private:
  PlyLayout& layout() { return std::get<PlyLayout>(layout_->details); }
  std::string_view text() const { return layout_->text; }

  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw InputError(name_ + ": line " + std::to_string(line) + ": " + problem);
  }

  // OpenMesh 9.0 loops for ever on a header that never ends, and reserves what a header declares; both are
  // checked here before anything is allocated.
  void readHeader() {
    std::size_t at = 0;
    int line = 0;
    std::string format;
    while (at < text().size()) {
      ++line;
      const std::vector<std::string_view> tokens = nextLineWords(text(), at);
      if (line == 1) {
        if (tokens.size() != 1 || tokens[0] != "ply") {
          fail(line, "a PLY file starts with the line 'ply', but this one reads " + quoteTokens(tokens) +
                         "; it is not a PLY file.");
        }
        continue;
      }
      // MeshLab's (and trimesh's) texture image: 'comment TextureFile NAME', relative to the file's folder.
      if (tokens.size() == 3 && tokens[0] == "comment" && tokens[1] == "TextureFile") {
        layout().textureFiles.emplace_back(tokens[2]);
      }
      if (tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info") continue;
      if (tokens[0] == "end_header") {
        if (format.empty()) fail(line, "the header ends without a 'format' line.");
        for (const char* needed : {"vertex", "face"}) {
          const auto declares = [&](const PlyElement& element) { return element.name == needed; };
          if (std::none_of(elements_.begin(), elements_.end(), declares)) {
            fail(line, std::string("the header ends without declaring the '") + needed + "' element.");
          }
        }
        layout().bodyStart = std::min(at, text().size());
        bodyLine_ = line + 1;
        return;
      }
      if (tokens[0] == "format") {
        if (tokens.size() != 3 || tokens[2] != "1.0" ||
            (tokens[1] != "ascii" && tokens[1] != "binary_little_endian" && tokens[1] != "binary_big_endian")) {
          fail(line, "the format line reads " + quoteTokens(tokens) +
                         ", not 'format ascii|binary_little_endian|binary_big_endian 1.0'.");
        }
        format = tokens[1];
        layout().encoding = format == "ascii"                  ? PlyEncoding::Ascii
                            : format == "binary_little_endian" ? PlyEncoding::BinaryLittleEndian
                                                               : PlyEncoding::BinaryBigEndian;
      } else if (tokens[0] == "element") {
        const auto count = tokens.size() == 3 ? parseInteger(tokens[2]) : std::nullopt;
        if (!count || *count < 0) {
          fail(line,
               "the element line reads " + quoteTokens(tokens) + ", not 'element NAME COUNT' with a whole COUNT >= 0.");
        }
        elements_.push_back({std::string(tokens[1]), *count, line, {}});
      } else if (tokens[0] == "property") {
        if (elements_.empty()) fail(line, "a property comes before any element.");
        PlyProperty property;
        bool valid = false;
        if (tokens.size() == 5 && tokens[1] == "list") {
          const auto count = plyTypeNamed(tokens[2]), type = plyTypeNamed(tokens[3]);
          valid = count && type && *count != PlyType::Float32 && *count != PlyType::Float64;
          if (valid) property = {std::string(tokens[4]), *type, *count};
        } else if (tokens.size() == 3 && tokens[1] != "list") {
          const auto type = plyTypeNamed(tokens[1]);
          valid = type.has_value();
          if (valid) property = {std::string(tokens[2]), *type, PlyType::None};
        }
        if (!valid) {
          fail(line, "the property line reads " + quoteTokens(tokens) +
                         ", not 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME' with PLY's types "
                         "(char, uchar, short, ushort, int, uint, float, double).");
        }
        elements_.back().properties.push_back(std::move(property));
      } else {
        fail(line, "the header has " + quoteTokens({tokens[0]}) +
                       ", which is not a PLY header keyword (format, element, property, comment, obj_info, "
                       "end_header).");
      }
    }
    fail(line, "the header has no 'end_header' line; the file is truncated or not a PLY file.");
  }

  void findRoles() {
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      const PlyElement& element = elements_[e];
      if (element.name == "vertex" && vertexElement_ < 0) {
        vertexElement_ = static_cast<int>(e);
        VertexRoles& r = vertexRoles_;
        r.position[0] = element.find({"x"});
        r.position[1] = element.find({"y"});
        r.position[2] = element.find({"z"});
        r.normal[0] = element.find({"nx", "normal_x"});
        r.normal[1] = element.find({"ny", "normal_y"});
        r.normal[2] = element.find({"nz", "normal_z"});
        r.colour[0] = element.find({"red", "r", "diffuse_red"});
        r.colour[1] = element.find({"green", "g", "diffuse_green"});
        r.colour[2] = element.find({"blue", "b", "diffuse_blue"});
        r.colour[3] = element.find({"alpha", "a", "diffuse_alpha"});
        r.texCoord[0] = element.find({"u", "s", "texture_u", "texture_s"});
        r.texCoord[1] = element.find({"v", "t", "texture_v", "texture_t"});
        for (int k = 0; k < 3; ++k) {
          if (r.position[k] < 0) {
            fail(element.line, std::string("the vertex element has no '") + "xyz"[k] +
                                   "' property; a mesh needs x, y and z for each vertex.");
          }
        }
      } else if (element.name == "face" && faceElement_ < 0) {
        faceElement_ = static_cast<int>(e);
        FaceRoles& r = faceRoles_;
        r.indices = element.findList({"vertex_indices", "vertex_index"});
        r.colour[0] = element.find({"red", "r", "diffuse_red"});
        r.colour[1] = element.find({"green", "g", "diffuse_green"});
        r.colour[2] = element.find({"blue", "b", "diffuse_blue"});
        r.colour[3] = element.find({"alpha", "a", "diffuse_alpha"});
        r.normal[0] = element.find({"nx"});
        r.normal[1] = element.find({"ny"});
        r.normal[2] = element.find({"nz"});
        r.texCoords = element.findList({"texcoord"});
        r.texNumber = element.find({"texnumber"});
        if (r.indices < 0) {
          fail(element.line,
               "the face element has no 'vertex_indices' (or 'vertex_index') list; a mesh needs the "
               "vertices of each face.");
        }
      }
    }
    hasNormals_ =
        std::all_of(std::begin(vertexRoles_.normal), std::end(vertexRoles_.normal), [](int k) { return k >= 0; });
    hasFaceNormals_ =
        std::all_of(std::begin(faceRoles_.normal), std::end(faceRoles_.normal), [](int k) { return k >= 0; });
    hasColours_ = vertexRoles_.colour[0] >= 0 && vertexRoles_.colour[1] >= 0 && vertexRoles_.colour[2] >= 0;
    hasFaceColours_ = faceRoles_.colour[0] >= 0 && faceRoles_.colour[1] >= 0 && faceRoles_.colour[2] >= 0;
    hasTexCoords_ = vertexRoles_.texCoord[0] >= 0 && vertexRoles_.texCoord[1] >= 0;
    const auto vertexCount = static_cast<std::size_t>(elements_[vertexElement_].count);
    // Reserve no more than the file can hold (a byte per value at least): a corrupt count must not allocate
    // gigabytes before the truncation is found.
    const std::size_t cap = text().size() / 2 + 1;
    soup_.points.reserve(std::min(vertexCount, cap));
  }

  /// Takes what the document reads from row `values` (one per property; lists are stored as they come) of element
  /// `e`, whose fields in the file are `fields`.
  void finishRow(int e, const std::vector<double>& values, const std::vector<PlyField>& fields) {
    const auto colourOf = [&](const int(&roles)[4]) {
      Eigen::Vector4f colour(0, 0, 0, 1);
      for (int k = 0; k < 4; ++k) {
        if (roles[k] < 0) continue;
        const PlyType type = elements_[e].properties[roles[k]].type;
        const bool isFloat = type == PlyType::Float32 || type == PlyType::Float64;
        colour[k] = static_cast<float>(isFloat ? values[roles[k]] : values[roles[k]] / 255.0);
      }
      return colour;
    };
    if (e == vertexElement_) {
      const VertexRoles& r = vertexRoles_;
      soup_.points.emplace_back(values[r.position[0]], values[r.position[1]], values[r.position[2]]);
      for (const int k : r.position) layout().positionFields.push_back(fields[k]);
      if (hasNormals_) {
        normals_.emplace_back(values[r.normal[0]], values[r.normal[1]], values[r.normal[2]]);
        for (const int k : r.normal) layout().normalFields.push_back(fields[k]);
      }
      if (hasColours_) colours_.push_back(colourOf(r.colour));
      if (hasTexCoords_) texCoords_.emplace_back(values[r.texCoord[0]], values[r.texCoord[1]]);
    } else if (e == faceElement_) {
      if (hasFaceColours_) faceColours_.push_back(colourOf(faceRoles_.colour));
      if (faceRoles_.texNumber >= 0) texNumbers_.push_back(values[faceRoles_.texNumber]);
      if (hasFaceNormals_) {
        for (const int k : faceRoles_.normal) layout().faceNormalFields.push_back(fields[k]);
      }
    }
  }

  /// Stores the items of list property `p` of a row of element `e`.
  void storeList(int e, int p, std::int64_t row, const std::vector<double>& items, int line) {
    if (e != faceElement_) return;
    if (p == faceRoles_.indices) {
      const std::int64_t vertexCount = elements_[vertexElement_].count;
      polygon_.clear();
      const std::string face = "face " + std::to_string(row);
      if (items.size() < 3) {
        failAt(line, face + " has " + counted(static_cast<std::int64_t>(items.size()), "vertex", "vertices") +
                         ", but a face needs at least 3; if the row is a vertex, the header's counts do not match "
                         "the content.");
      }
      for (const double item : items) {
        const auto index = static_cast<std::int64_t>(item);
        if (index < 0 || index >= vertexCount) {
          failAt(line, face + " refers to vertex " + std::to_string(index) + ", but the header declares " +
                           std::to_string(vertexCount) + " vertices.");
        }
        if (std::find(polygon_.begin(), polygon_.end(), static_cast<int>(index)) != polygon_.end()) {
          failAt(line, face + " uses vertex " + std::to_string(index) + " more than once.");
        }
        polygon_.push_back(static_cast<int>(index));
      }
      appendPolygon(soup_, polygon_);
      if (line > 0) soup_.faceLines.push_back(line);
    } else if (p == faceRoles_.texCoords) {
      cornerTexCoordLists_.push_back(items);
    }
  }

  /// Fails at an ASCII line, or naming the element where a binary file has no lines.
  [[noreturn]] void failAt(int line, const std::string& problem) const {
    if (line > 0) fail(line, problem);
    throw InputError(name_ + ": " + problem);
  }

  void readAsciiBody() {
    WordCursor words(text(), layout().bodyStart, bodyLine_);
    std::vector<double> items;
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      const PlyElement& element = elements_[e];
      std::vector<double> values(element.properties.size());
      std::vector<PlyField> fields(element.properties.size());
      for (std::int64_t i = 0; i < element.count; ++i) {
        auto value = [&](const PlyProperty& property, PlyType type, PlyField& field) {
          const auto word = words.next();
          if (!word) {
            fail(words.line(), "the file ends after " + std::to_string(i) + " of the " + std::to_string(element.count) +
                                   " " + element.name + " elements that the header declares on line " +
                                   std::to_string(element.line) + "; it is truncated or the counts are wrong.");
          }
          field = {static_cast<std::size_t>(word->data() - text().data()), static_cast<std::uint32_t>(word->size()),
                   type};
          const std::string at = element.name + " " + std::to_string(i);
          if (type == PlyType::Float32 || type == PlyType::Float64) {
            const auto number = parseFiniteDouble(*word);
            if (!number) {
              fail(words.line(),
                   at + " has " + quoteTokens({*word}) + " for " + property.name + ", which is not a finite number.");
            }
            if (!fitsPlyType(*number, type)) {
              fail(words.line(), at + " has " + quoteTokens({*word}) + " for " + property.name +
                                     ", beyond the range of its type, " + plyTypeName(type) + ".");
            }
            return *number;
          }
          const auto integer = parseInteger(*word);
          if (!integer) {
            fail(words.line(),
                 at + " has " + quoteTokens({*word}) + " for " + property.name + ", which is not a whole number.");
          }
          if (!fitsPlyType(static_cast<double>(*integer), type)) {
            fail(words.line(), at + " has " + quoteTokens({*word}) + " for " + property.name +
                                   ", beyond the range of its type, " + plyTypeName(type) + ".");
          }
          return static_cast<double>(*integer);
        };
        for (std::size_t p = 0; p < element.properties.size(); ++p) {
          const PlyProperty& property = element.properties[p];
          PlyField field;
          if (property.countType == PlyType::None) {
            values[p] = value(property, property.type, fields[p]);
            continue;
          }
          const double n = value(property, property.countType, field);
          const int line = words.line();
          if (n < 0) {
            fail(line, element.name + " " + std::to_string(i) + " has a list of " + std::to_string(n) + " values for " +
                           property.name + ".");
          }
          items.clear();
          for (std::int64_t k = 0; k < static_cast<std::int64_t>(n); ++k) {
            items.push_back(value(property, property.type, field));
          }
          storeList(static_cast<int>(e), static_cast<int>(p), i, items, line);
        }
        finishRow(static_cast<int>(e), values, fields);
      }
    }
    if (words.next()) {
      std::string declared;
      for (const auto& element : elements_) {
        declared += (declared.empty() ? "" : " and ") + std::to_string(element.count) + " " + element.name;
      }
      fail(words.line(), "the file has more data after the " + declared +
                             " elements that the header declares; the counts are wrong.");
    }
  }

  /// Refuses a body too short for the declared counts before anything is reserved for them.
  void checkBinarySize() const {
    const std::size_t bodyBytes = text().size() - std::get<PlyLayout>(layout_->details).bodyStart;
    long double needed = 0;
    for (const auto& element : elements_) {
      int bytes = 0;
      for (const auto& property : element.properties) {
        bytes += plyTypeBytes(property.countType == PlyType::None ? property.type : property.countType);
      }
      needed += static_cast<long double>(element.count) * bytes;
      if (needed > static_cast<long double>(bodyBytes)) {
        fail(element.line, "the header declares " + std::to_string(element.count) + " " + element.name +
                               " elements, more than the " + std::to_string(bodyBytes) +
                               " bytes after the header can hold; it is truncated or the counts are wrong.");
      }
    }
  }

  void readBinaryBody() {
    const bool swap = layout().encoding == PlyEncoding::BinaryBigEndian;
    std::size_t at = layout().bodyStart;
    std::vector<double> items;
    const auto read = [&](PlyType type, const PlyElement& element, std::int64_t row, PlyField& field) {
      const int bytes = plyTypeBytes(type);
      if (at + static_cast<std::size_t>(bytes) > text().size()) {
        throw InputError(name_ + ": the file ends in " + element.name + " " + std::to_string(row) + " of the " +
                         std::to_string(element.count) + " that the header declares on line " +
                         std::to_string(element.line) + "; it is truncated or the counts are wrong.");
      }
      field = {at, static_cast<std::uint32_t>(bytes), type};
      const double value = decodePlyValue(text().data() + at, type, swap);
      at += static_cast<std::size_t>(bytes);
      return value;
    };
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      const PlyElement& element = elements_[e];
      std::vector<double> values(element.properties.size());
      std::vector<PlyField> fields(element.properties.size());
      for (std::int64_t i = 0; i < element.count; ++i) {
        for (std::size_t p = 0; p < element.properties.size(); ++p) {
          const PlyProperty& property = element.properties[p];
          PlyField field;
          if (property.countType == PlyType::None) {
            values[p] = read(property.type, element, i, fields[p]);
            if (!std::isfinite(values[p])) {
              throw InputError(name_ + ": " + element.name + " " + std::to_string(i) + " has " +
                               std::to_string(values[p]) + " for " + property.name + ", which is not a finite number.");
            }
            continue;
          }
          const double n = read(property.countType, element, i, field);
          if (n < 0) {
            throw InputError(name_ + ": " + element.name + " " + std::to_string(i) + " has a list of " +
                             std::to_string(static_cast<std::int64_t>(n)) + " values for " + property.name + ".");
          }
          items.clear();
          for (std::int64_t k = 0; k < static_cast<std::int64_t>(n); ++k) {
            items.push_back(read(property.type, element, i, field));
          }
          storeList(static_cast<int>(e), static_cast<int>(p), i, items, 0);
        }
        finishRow(static_cast<int>(e), values, fields);
      }
    }
    if (at != text().size()) {
      throw InputError(name_ + ": the file has " + std::to_string(text().size() - at) +
                       " bytes more than the elements its header declares; the counts are wrong.");
    }
  }

  void finishAttributes() {
    MeshDocument& document = soup_.document;
    if (hasNormals_) {
      document.vertexNormals = stackedRows<Eigen::MatrixX3d>(normals_);
    }
    if (hasColours_) {
      document.vertexColors = stackedRows<Eigen::MatrixX4f>(colours_);
    }
    if (hasTexCoords_) {
      document.vertexTexCoords = stackedRows<Eigen::MatrixX2d>(texCoords_);
    }
    const int faceCount = static_cast<int>(soup_.faceStarts.size()) - 1;
    if (hasFaceColours_) {
      document.faceColors = stackedRows<Eigen::MatrixX4f>(faceColours_);
    }
    // MeshLab's texcoord list: u v per corner. Used only when every face has one of the right length.
    bool cornerTexCoords =
        !cornerTexCoordLists_.empty() && cornerTexCoordLists_.size() == static_cast<std::size_t>(faceCount);
    for (int f = 0; cornerTexCoords && f < faceCount; ++f) {
      cornerTexCoords =
          cornerTexCoordLists_[f].size() == 2 * static_cast<std::size_t>(soup_.faceStarts[f + 1] - soup_.faceStarts[f]);
    }
    // Each TextureFile a white material of that texture (named as MeshLab's OBJ export names them); a face's is its
    // `texnumber` (none when out of range), or the first when there is no such property.
    const std::vector<std::string>& textureFiles = layout().textureFiles;
    for (std::size_t k = 0; k < textureFiles.size(); ++k) {
      document.materials.push_back(
          Material{"material_" + std::to_string(k), {1.0f, 1.0f, 1.0f}, folder_ / textureFiles[k]});
    }
    if (!textureFiles.empty()) {
      document.faceMaterials.assign(static_cast<std::size_t>(faceCount), 0);
      for (std::size_t f = 0; f < texNumbers_.size() && f < document.faceMaterials.size(); ++f) {
        const double number = texNumbers_[f];
        const bool known = number >= 0 && number < static_cast<double>(textureFiles.size());
        document.faceMaterials[f] = known ? static_cast<int>(number) : -1;
      }
    }
    if (cornerTexCoords) {
      const int corners = soup_.faceStarts.back();
      document.texCoords.resize(corners, 2);
      document.cornerTexCoords.resize(static_cast<std::size_t>(corners));
      for (int f = 0; f < faceCount; ++f) {
        for (int c = soup_.faceStarts[f]; c < soup_.faceStarts[f + 1]; ++c) {
          const std::size_t k = 2 * static_cast<std::size_t>(c - soup_.faceStarts[f]);
          document.texCoords.row(c) << cornerTexCoordLists_[f][k], cornerTexCoordLists_[f][k + 1];
          document.cornerTexCoords[c] = c;
        }
      }
    }
  }

  std::string name_;
  std::filesystem::path folder_;
  std::shared_ptr<FileLayout> layout_;
  PolygonSoup soup_;
  std::vector<PlyElement> elements_;
  int bodyLine_ = 0;
  int vertexElement_ = -1, faceElement_ = -1;
  VertexRoles vertexRoles_{};  // Set by findRoles, which the header's checks guarantee finds both elements.
  FaceRoles faceRoles_{};
  bool hasNormals_ = false, hasFaceNormals_ = false, hasColours_ = false, hasFaceColours_ = false,
       hasTexCoords_ = false;
  std::vector<Eigen::Vector3d> normals_;
  std::vector<Eigen::Vector4f> colours_, faceColours_;
  std::vector<Eigen::Vector2d> texCoords_;
  std::vector<std::vector<double>> cornerTexCoordLists_;
  std::vector<double> texNumbers_;  // Each face's `texnumber`, when the face element has one.
  std::vector<int> polygon_;
};

}  // namespace

PolygonSoup parsePly(const std::filesystem::path& path) { return PlyParser(path).parse(); }

}  // namespace arap
