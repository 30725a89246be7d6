#include "off_reader.h"

#include <algorithm>
#include <limits>
#include <optional>

#include "arap/errors.h"
#include "file_layout.h"
#include "text_file.h"

namespace arap {
namespace {

/// The smallest vertex line ("0 0 0" and a newline) and face line ("3 0 1 2" and a newline) in bytes: what the file's
/// size allows of the header's counts.
constexpr std::uintmax_t kMinVertexBytes = 6;
constexpr std::uintmax_t kMinFaceBytes = 8;

class OffParser {
 public:
  explicit OffParser(const std::filesystem::path& path) : name_(path.string()),
        layout_(readLayout(path, OffLayout{})),
        soup_(startSoup(path, MeshFormat::Off, 0)) {
    lines_ = tokenizedLines(layout_->text);
  }

  PolygonSoup parse() {
    readHeader();
    readVertices();
    readFaces();
    OffLayout& layout = std::get<OffLayout>(layout_->details);
    const auto empty = [](const TextSpan& span) { return span.size == 0; };
    if (std::all_of(layout.vertexTails.begin(), layout.vertexTails.end(), empty)) layout.vertexTails.clear();
    if (std::all_of(layout.faceTails.begin(), layout.faceTails.end(), empty)) layout.faceTails.clear();
    finishAttributes();
    soup_.document.layout = std::move(layout_);
    if (next_ < lines_.size()) {
      const TextLine& extra = lines_[next_];
      fail(extra.number, "the header (line " + std::to_string(headerLine_) + ") declares " + counts() +
                             ", but the file holds more data after the last face (" + quoteTokens(extra.tokens) +
                             "); the header counts do not match the content.");
    }
    return std::move(soup_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw InputError(name_ + ": line " + std::to_string(line) + ": " + problem);
  }

  std::string counts() const {
    return std::to_string(vertexCount_) + (vertexCount_ == 1 ? " vertex and " : " vertices and ") +
           std::to_string(faceCount_) + (faceCount_ == 1 ? " face" : " faces");
  }

  void readHeader() {
    if (lines_.empty()) throw InputError(name_ + ": not an OFF file: it holds only comments and blank lines.");
    const TextLine& first = lines_[0];
    const std::string_view keyword = first.tokens[0];
    headerLine_ = first.number;
    if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF") {
      fail(first.number, "not an OFF file: the first line should start with OFF (or COFF, NOFF, STOFF), but reads " +
                             quoteTokens(first.tokens) + ".");
    }
    std::string_view prefix = keyword.substr(0, keyword.size() - 3);
    if (prefix.find('4') != std::string_view::npos || prefix.find('n') != std::string_view::npos) {
      fail(first.number, "the " + std::string(keyword) +
                             " variant (4D or n-dimensional vertices) is not supported; only 3D OFF, COFF, NOFF and "
                             "STOFF are.");
    }
    for (const std::string_view part : {"ST", "C", "N"}) {
      if (prefix.substr(0, part.size()) == part) prefix.remove_prefix(part.size());
    }
    if (!prefix.empty()) {
      fail(first.number, "not an OFF file: the keyword '" + std::string(keyword) +
                             "' is not OFF with the prefixes ST, C or N.");
    }
    plain_ = keyword == "OFF";
    OffLayout& layout = std::get<OffLayout>(layout_->details);
    layout.keyword = std::string(keyword);
    const std::string_view prefixes = keyword.substr(0, keyword.size() - 3);
    hasTexCoords_ = prefixes.substr(0, 2) == "ST";
    hasColours_ = prefixes.find('C') != std::string_view::npos;
    layout.normals = hasNormals_ = prefixes.find('N') != std::string_view::npos;
    std::vector<std::string_view> countTokens(first.tokens.begin() + 1, first.tokens.end());
    if (!countTokens.empty() && countTokens[0] == "BINARY") {
      fail(first.number, "binary OFF is not supported; convert the file to ASCII OFF.");
    }
    int countLine = first.number;
    next_ = 1;
    if (countTokens.empty()) {
      if (next_ >= lines_.size()) fail(first.number, "the file ends after the OFF keyword, without the counts line.");
      countTokens = lines_[next_].tokens;
      countLine = lines_[next_].number;
      ++next_;
    }
    if (countTokens.size() < 2 || countTokens.size() > 3) {
      fail(countLine, "the counts should be 3 whole numbers (vertices, faces, edges), but the line reads " +
                          quoteTokens(countTokens) + ".");
    }
    const auto vertices = parseInteger(countTokens[0]);
    const auto faces = parseInteger(countTokens[1]);
    if (!vertices || !faces || *vertices < 0 || *faces < 0) {
      fail(countLine, "the vertex and face counts should be whole numbers of at least 0, but the line reads " +
                          quoteTokens(countTokens) + ".");
    }
    constexpr std::int64_t kMaxCount = std::numeric_limits<int>::max();
    if (*vertices > kMaxCount || *faces > kMaxCount) {
      fail(countLine, "the header declares " + std::to_string(*vertices) + " vertices and " +
                          counted(*faces, "face", "faces") +
                          ", more than the " + std::to_string(kMaxCount) + " this tool can index.");
    }
    // Reserve no more than the file can hold: a corrupt count must not allocate gigabytes before the truncation is
    // found (and reported with its line).
    const auto size = static_cast<std::uintmax_t>(layout_->text.size());
    vertexReserve_ = static_cast<std::size_t>(std::min<std::uintmax_t>(*vertices, size / kMinVertexBytes + 1));
    faceReserve_ = static_cast<std::size_t>(std::min<std::uintmax_t>(*faces, size / kMinFaceBytes + 1));
    headerLine_ = countLine;
    if (countTokens.size() == 3) layout.edgeCount = std::string(countTokens[2]);
    vertexCount_ = static_cast<int>(*vertices);
    faceCount_ = static_cast<int>(*faces);
  }

  [[noreturn]] void failTruncated(const std::string& found) const {
    const int lastLine = lines_.empty() ? 1 : lines_.back().number;
    fail(lastLine, "the header (line " + std::to_string(headerLine_) + ") declares " + counts() +
                       ", but the file ends after " + found + "; it is truncated or the counts are wrong.");
  }

  static bool looksLikeFace(const TextLine& line) {
    const auto n = parseInteger(line.tokens[0]);
    if (!n || *n < 3 || static_cast<std::size_t>(*n) + 1 > line.tokens.size()) return false;
    return std::all_of(line.tokens.begin(), line.tokens.end(),
                       [](std::string_view token) { return parseInteger(token).has_value(); });
  }

  /// The span of the tokens from `first` to the end of the line, or an empty span.
  TextSpan tailOf(const TextLine& line, std::size_t first) const {
    if (first >= line.tokens.size()) return {};
    return layout_->spanOf(line.tokens[first], line.tokens.back());
  }

  /// The colour in tokens [first, end) when they are 3 or 4 numbers: integers above 1 are read as 0–255.
  static std::optional<Eigen::Vector4f> colourOf(const TextLine& line, std::size_t first, std::size_t end) {
    if (end - first != 3 && end - first != 4) return std::nullopt;
    Eigen::Vector4f colour(0, 0, 0, 1);
    bool bytes = false;
    for (std::size_t k = first; k < end; ++k) {
      const auto value = parseFiniteDouble(line.tokens[k]);
      if (!value) return std::nullopt;
      colour[static_cast<int>(k - first)] = static_cast<float>(*value);
      bytes = bytes || (*value > 1 && parseInteger(line.tokens[k]).has_value());
    }
    if (bytes) colour /= 255.0f;
    return colour;
  }

  void readVertexAttributes(const TextLine& line, int v) {
    OffLayout& layout = std::get<OffLayout>(layout_->details);
    std::size_t next = 3;
    if (hasNormals_) {
      if (line.tokens.size() < 6) {
        fail(line.number, "vertex " + std::to_string(v) + " should be followed by its normal (the " + layout.keyword +
                              " header says so), but the line has " + std::to_string(line.tokens.size()) +
                              " values (" + quoteTokens(line.tokens) + ").");
      }
      Eigen::Vector3d normal;
      for (int k = 0; k < 3; ++k) {
        const auto value = parseFiniteDouble(line.tokens[3 + k]);
        if (!value) {
          fail(line.number, "vertex " + std::to_string(v) + " has the normal component '" +
                                std::string(line.tokens[3 + k]) + "', which is not a finite number.");
        }
        normal[k] = *value;
      }
      normals_.push_back(normal);
      next = 6;
    }
    layout.vertexTails.push_back(tailOf(line, next));
    // After the normal: a colour (C), then texture coordinates (ST), the last two values.
    const std::size_t end = line.tokens.size() - (hasTexCoords_ ? 2 : 0);
    if (hasTexCoords_) {
      const auto s = parseFiniteDouble(line.tokens[line.tokens.size() - 2]);
      const auto t = parseFiniteDouble(line.tokens.back());
      if (line.tokens.size() >= next + 2 && s && t) {
        texCoords_.emplace_back(*s, *t);
      } else {
        allTexCoords_ = false;
      }
    }
    if (hasColours_) {
      const auto colour = end >= next ? colourOf(line, next, end) : std::nullopt;
      if (colour) {
        colours_.push_back(*colour);
      } else {
        allColours_ = false;
      }
    }
  }

  void finishAttributes() {
    MeshDocument& document = soup_.document;
    const auto vertexCount = static_cast<std::size_t>(vertexCount_);
    if (hasNormals_) {
      document.vertexNormals = stackedRows<Eigen::MatrixX3d>(normals_);
    }
    if (hasColours_ && allColours_ && colours_.size() == vertexCount) {
      document.vertexColors = stackedRows<Eigen::MatrixX4f>(colours_);
    }
    if (hasTexCoords_ && allTexCoords_ && texCoords_.size() == vertexCount) {
      document.vertexTexCoords = stackedRows<Eigen::MatrixX2d>(texCoords_);
    }
    if (!faceColours_.empty() && faceColours_.size() == static_cast<std::size_t>(faceCount_)) {
      document.faceColors = stackedRows<Eigen::MatrixX4f>(faceColours_);
    }
  }

  void readVertices() {
    soup_.points.reserve(vertexReserve_);
    soup_.pointLines.reserve(vertexReserve_);
    for (int v = 0; v < vertexCount_; ++v, ++next_) {
      if (next_ >= lines_.size()) {
        failTruncated(std::to_string(v) + (v == 1 ? " vertex" : " vertices"));
      }
      const TextLine& line = lines_[next_];
      const bool wrongCount = plain_ ? line.tokens.size() != 3 : line.tokens.size() < 3;
      if (wrongCount) {
        if (looksLikeFace(line)) {
          fail(line.number, "vertex " + std::to_string(v) + " was expected, but the line looks like a face (" +
                                quoteTokens(line.tokens) + "): the header declares more vertices (" +
                                std::to_string(vertexCount_) + ") than the file has (" + std::to_string(v) + ").");
        }
        fail(line.number, "vertex " + std::to_string(v) + " should be 3 numbers, but the line has " +
                              std::to_string(line.tokens.size()) + " (" + quoteTokens(line.tokens) + ").");
      }
      Eigen::Vector3d point;
      for (int k = 0; k < 3; ++k) {
        const auto value = parseFiniteDouble(line.tokens[k]);
        if (!value) {
          fail(line.number, "vertex " + std::to_string(v) + " has the coordinate '" + std::string(line.tokens[k]) +
                                "', which is not a finite number.");
        }
        point[k] = *value;
      }
      readVertexAttributes(line, v);
      soup_.points.push_back(point);
      soup_.pointLines.push_back(line.number);
    }
  }

  void readFaces() {
    soup_.faceLines.reserve(faceReserve_);
    soup_.faceStarts.reserve(faceReserve_ + 1);
    soup_.cornerVertices.reserve(3 * faceReserve_);
    std::vector<int> polygon;
    for (int f = 0; f < faceCount_; ++f, ++next_) {
      if (next_ >= lines_.size()) failTruncated(std::to_string(f) + (f == 1 ? " face" : " faces"));
      const TextLine& line = lines_[next_];
      // A face line that reads like "x y z" means the header declared too few vertices.
      const bool vertexLike =
          line.tokens.size() == 3 && std::all_of(line.tokens.begin(), line.tokens.end(), [](std::string_view token) {
            return parseFiniteDouble(token).has_value();
          });
      const std::string hint = vertexLike ? "; the line looks like a vertex: the header may declare fewer vertices (" +
                                                std::to_string(vertexCount_) + ") than the file has"
                                          : "";
      const std::string face = "face " + std::to_string(f);
      const auto n = parseInteger(line.tokens[0]);
      if (!n) {
        fail(line.number, face + " should start with its number of vertices, but reads " + quoteTokens(line.tokens) +
                              hint + ".");
      }
      if (*n < 3) {
        fail(line.number, face + " has " + counted(*n, "vertex", "vertices") + ", but a face needs at least 3" + hint + ".");
      }
      if (static_cast<std::size_t>(*n) + 1 > line.tokens.size()) {
        fail(line.number, face + " declares " + std::to_string(*n) + " vertices but lists only " +
                              std::to_string(line.tokens.size() - 1) + hint + ".");
      }
      polygon.clear();
      for (std::int64_t k = 1; k <= *n; ++k) {
        const auto index = parseInteger(line.tokens[k]);
        if (!index) {
          fail(line.number, face + " has the vertex index '" + std::string(line.tokens[k]) +
                                "', which is not a whole number" + hint + ".");
        }
        if (*index < 0 || *index >= vertexCount_) {
          fail(line.number, face + " refers to vertex " + std::to_string(*index) + ", but the file declares " +
                                std::to_string(vertexCount_) + " vertices (indices 0 to " +
                                std::to_string(vertexCount_ - 1) + ")" + hint + ".");
        }
        const int vertex = static_cast<int>(*index);
        if (std::find(polygon.begin(), polygon.end(), vertex) != polygon.end()) {
          fail(line.number, face + " uses vertex " + std::to_string(vertex) + " more than once.");
        }
        polygon.push_back(vertex);
      }
      // Tokens after the indices are a colour (3 or 4 values, or one colour-map index), kept as written.
      std::get<OffLayout>(layout_->details).faceTails.push_back(tailOf(line, static_cast<std::size_t>(*n) + 1));
      if (const auto colour = colourOf(line, static_cast<std::size_t>(*n) + 1, line.tokens.size())) {
        faceColours_.push_back(*colour);
      }
      soup_.faceLines.push_back(line.number);
      appendPolygon(soup_, polygon);
    }
  }

  std::string name_;
  std::shared_ptr<FileLayout> layout_;
  std::vector<TextLine> lines_;
  std::size_t next_ = 0;
  int headerLine_ = 0;
  int vertexCount_ = 0;
  int faceCount_ = 0;
  std::size_t vertexReserve_ = 0;
  std::size_t faceReserve_ = 0;
  bool plain_ = true;  // no prefix: a vertex line holds exactly 3 numbers
  bool hasNormals_ = false, hasColours_ = false, hasTexCoords_ = false;  // The N, C and ST prefixes.
  std::vector<Eigen::Vector3d> normals_;
  std::vector<Eigen::Vector4f> colours_, faceColours_;
  std::vector<Eigen::Vector2d> texCoords_;
  bool allColours_ = true, allTexCoords_ = true;
  PolygonSoup soup_;
};

}  // namespace

PolygonSoup parseOff(const std::filesystem::path& path) { return OffParser(path).parse(); }

}  // namespace arap
