// The MEDIT ASCII .mesh reader (libMeshb's keywords, Inria): a file is a sequence of sections, each a keyword, a
// count and that many records of whitespace-separated values; line breaks carry no meaning. Vertices and Tetrahedra
// are read; every other section is kept in the text, which the writer gives back with only the coordinates changed.

#include <algorithm>
#include <cctype>
#include <limits>
#include <optional>

#include "arap/errors.h"
#include "text_file.h"
#include "volume_layout.h"

namespace arap {
namespace {

/// A section the reader keeps without reading: its values per record, and what its records are called in the
/// warning of a conversion (empty: "the NAME section").
struct KeptSection {
  const char* keyword;
  int values;
  const char* singular;
  const char* plural;
};

/// libMeshb's record sizes in three dimensions (an element's vertices then its reference).
constexpr KeptSection kKeptSections[] = {
    {"Edges", 3, "edge", "edges"},
    {"Triangles", 4, "triangle", "triangles"},
    {"Quadrilaterals", 5, "quadrilateral", "quadrilaterals"},
    {"EdgesP2", 4, "second-order edge", "second-order edges"},
    {"TrianglesP2", 7, "second-order triangle", "second-order triangles"},
    {"QuadrilateralsQ2", 10, "second-order quadrilateral", "second-order quadrilaterals"},
    {"Corners", 1, "", ""},
    {"Ridges", 1, "", ""},
    {"RequiredVertices", 1, "", ""},
    {"RequiredEdges", 1, "", ""},
    {"RequiredTriangles", 1, "", ""},
    {"RequiredQuadrilaterals", 1, "", ""},
    {"RequiredTetrahedra", 1, "", ""},
    {"Normals", 3, "", ""},
    {"Tangents", 3, "", ""},
    {"NormalAtVertices", 2, "", ""},
    {"TangentAtVertices", 2, "", ""},
    {"NormalAtTriangleVertices", 3, "", ""},
    {"NormalAtQuadrilateralVertices", 3, "", ""},
    {"TangentAtEdgeVertices", 3, "", ""},
};

/// Volume elements other than linear tetrahedra: refused, since arap deforms tetrahedra only.
constexpr const char* kRefusedElements[] = {"Hexahedra",    "Prisms",       "Pyramids",    "TetrahedraP2",
                                            "TetrahedraP3", "TetrahedraP4", "HexahedraQ2", "HexahedraQ3",
                                            "PrismsP2",     "PyramidsP2"};

bool sameWord(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

struct Token {
  std::string_view text;
  int line;
};

class MeditParser {
 public:
  explicit MeditParser(const std::filesystem::path& path) : name_(path.string()) {
    soup_.format = VolumeFormat::Medit;
    soup_.source = path;
    soup_.fileName = soup_.tetrahedronFileName = name_;
    soup_.layout = std::make_shared<VolumeLayout>();
    soup_.layout->text = readWholeFile(path);
    for (const TextLine& line : tokenizedLines(soup_.layout->text)) {
      for (const auto token : line.tokens) tokens_.push_back({token, line.number});
    }
  }

  VolumeSoup parse() {
    readVersion();
    while (next_ < tokens_.size()) {
      const Token keyword = tokens_[next_++];
      if (sameWord(keyword.text, "End")) break;
      readSection(keyword);
    }
    if (!verticesLine_) {
      throw InputError(name_ + ": the file has no Vertices section; a volume mesh needs its vertices.");
    }
    if (!tetrahedraLine_) {
      throw InputError(name_ + ": the file has no Tetrahedra section; arap deforms tetrahedral meshes (a surface " +
                       "mesh is read from .off, .obj, .ply or .stl).");
    }
    const auto vertexCount = static_cast<std::int64_t>(soup_.points.size());
    for (std::size_t t = 0; t < soup_.tetrahedra.size(); ++t) {
      for (int& corner : soup_.tetrahedra[t]) {
        if (corner < 1 || corner > vertexCount) {
          fail(soup_.tetrahedronLines[t], "tetrahedron " + std::to_string(t + 1) + " refers to vertex " +
                                              std::to_string(corner) + ", but the file has " +
                                              counted(vertexCount, "vertex", "vertices") + " (numbered from 1).");
        }
        --corner;
      }
    }
    return std::move(soup_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw InputError(name_ + ": line " + std::to_string(line) + ": " + problem);
  }

  int lastLine() const { return tokens_.empty() ? 1 : tokens_.back().line; }

  void readVersion() {
    const std::string& text = soup_.layout->text;
    if (text.find('\0') != std::string::npos) {
      throw InputError(name_ + ": the file holds binary data, but only ASCII MEDIT files are read; convert the " +
                       "binary .meshb file to ASCII .mesh.");
    }
    if (tokens_.empty()) throw InputError(name_ + ": not a MEDIT file: it holds only comments and blank lines.");
    const Token& first = tokens_[0];
    if (!sameWord(first.text, "MeshVersionFormatted")) {
      fail(first.line,
           "not a MEDIT file: it should start with MeshVersionFormatted, but reads " + quoteTokens({first.text}) + ".");
    }
    if (tokens_.size() < 2) fail(first.line, "the file ends after MeshVersionFormatted, without the version.");
    const auto version = parseInteger(tokens_[1].text);
    if (!version || (*version != 1 && *version != 2)) {
      fail(tokens_[1].line, "the MEDIT version is " + quoteTokens({tokens_[1].text}) +
                                ", but only versions 1 and 2 (ASCII, 32-bit indices) are read.");
    }
    next_ = 2;
  }

  /// The count after a section's keyword.
  std::int64_t readCount(const Token& keyword) {
    if (next_ >= tokens_.size()) {
      fail(keyword.line, "the file ends after " + std::string(keyword.text) + ", without its count.");
    }
    const Token& token = tokens_[next_++];
    const auto count = parseInteger(token.text);
    constexpr std::int64_t kMaxCount = std::numeric_limits<int>::max();
    if (!count || *count < 0 || *count > kMaxCount) {
      fail(token.line, "the " + std::string(keyword.text) + " section should give its count as a whole number " +
                           "from 0 to " + std::to_string(kMaxCount) + ", but reads " + quoteTokens({token.text}) + ".");
    }
    return *count;
  }

  /// The next `values` tokens, record `index` (0-based) of `count` in the section at `keyword`.
  const Token* record(const Token& keyword, std::int64_t index, std::int64_t count, int values) {
    // Built only for a message: a file has millions of records.
    const auto declared = [&] {
      return "the " + std::string(keyword.text) + " section (line " + std::to_string(keyword.line) + ") declares " +
             std::to_string(count) + (count == 1 ? " record" : " records");
    };
    for (std::size_t k = 0; k < static_cast<std::size_t>(values); ++k) {
      if (next_ + k >= tokens_.size()) {
        fail(lastLine(), declared() + ", but the file ends after " + std::to_string(index) +
                             "; it is truncated or the count is wrong.");
      }
      const Token& token = tokens_[next_ + k];
      if (!parseFiniteDouble(token.text)) {
        fail(token.line, declared() + " of " + std::to_string(values) + " numbers each, but record " +
                             std::to_string(index + 1) + " holds " + quoteTokens({token.text}) +
                             "; the count is wrong or a value is not a number.");
      }
    }
    const Token* first = &tokens_[next_];
    next_ += static_cast<std::size_t>(values);
    return first;
  }

  int integerOf(const Token& token, const std::string& what) const {
    const auto value = parseInteger(token.text);
    if (!value || *value < std::numeric_limits<int>::min() || *value > std::numeric_limits<int>::max()) {
      fail(token.line, what + " should be a whole number, but reads " + quoteTokens({token.text}) + ".");
    }
    return static_cast<int>(*value);
  }

  void readSection(const Token& keyword) {
    if (parseFiniteDouble(keyword.text)) {
      fail(keyword.line, "a section keyword was expected, but the line holds the number " +
                             quoteTokens({keyword.text}) +
                             "; a section before it has more records than its count says.");
    }
    for (const char* refused : kRefusedElements) {
      if (sameWord(keyword.text, refused)) {
        fail(keyword.line, "the file holds " + std::string(refused) +
                               ", but arap deforms linear tetrahedra only; remove them or split them into "
                               "tetrahedra.");
      }
    }
    if (sameWord(keyword.text, "Dimension")) {
      if (next_ >= tokens_.size()) fail(keyword.line, "the file ends after Dimension, without the dimension.");
      const Token& value = tokens_[next_++];
      if (value.text != "3") {
        fail(value.line,
             "the dimension is " + quoteTokens({value.text}) + ", but a tetrahedral mesh needs Dimension 3.");
      }
      dimension_ = true;
      return;
    }
    if (sameWord(keyword.text, "Vertices")) return readVertices(keyword);
    if (sameWord(keyword.text, "Tetrahedra")) return readTetrahedra(keyword);
    for (const KeptSection& kept : kKeptSections) {
      if (!sameWord(keyword.text, kept.keyword)) continue;
      const std::int64_t count = readCount(keyword);
      for (std::int64_t k = 0; k < count; ++k) record(keyword, k, count, kept.values);
      if (count > 0) {
        soup_.layout->extras.push_back(*kept.singular ? counted(count, kept.singular, kept.plural)
                                                      : "the " + std::string(kept.keyword) + " section");
      }
      return;
    }
    // A section this reader does not know (solutions, a Geometry name …): kept in the text, its values skipped up to
    // the next word.
    while (next_ < tokens_.size() && parseFiniteDouble(tokens_[next_].text)) ++next_;
    soup_.layout->extras.push_back("the " + std::string(keyword.text) + " section");
  }

  void requireOnce(const Token& keyword, std::optional<int>& seen) {
    if (!dimension_) {
      fail(keyword.line, std::string(keyword.text) + " comes before the Dimension line; a MEDIT file gives " +
                             "'Dimension 3' first.");
    }
    if (seen) {
      fail(keyword.line, "a second " + std::string(keyword.text) + " section (the first is on line " +
                             std::to_string(*seen) + "); a file may have one.");
    }
    seen = keyword.line;
  }

  void readVertices(const Token& keyword) {
    requireOnce(keyword, verticesLine_);
    const std::int64_t count = readCount(keyword);
    const std::size_t reserve = reservable(count, soup_.layout->text.size(), 4);
    soup_.points.reserve(reserve);
    soup_.pointNumbers.reserve(reserve);
    soup_.vertexLabels.reserve(reserve);
    soup_.layout->coordinates.reserve(reserve);
    for (std::int64_t v = 0; v < count; ++v) {
      const Token* values = record(keyword, v, count, 4);
      soup_.points.emplace_back(*parseFiniteDouble(values[0].text), *parseFiniteDouble(values[1].text),
                                *parseFiniteDouble(values[2].text));
      soup_.pointNumbers.push_back(v + 1);
      soup_.vertexLabels.push_back(integerOf(values[3], "the reference of vertex " + std::to_string(v + 1)));
      soup_.layout->coordinates.push_back(soup_.layout->spanOf(values[0].text, values[2].text));
    }
  }

  void readTetrahedra(const Token& keyword) {
    requireOnce(keyword, tetrahedraLine_);
    const std::int64_t count = readCount(keyword);
    const std::size_t reserve = reservable(count, soup_.layout->text.size(), 5);
    soup_.tetrahedra.reserve(reserve);
    soup_.tetrahedronLines.reserve(reserve);
    soup_.tetrahedronNumbers.reserve(reserve);
    soup_.tetrahedronLabels.reserve(reserve);
    for (std::int64_t t = 0; t < count; ++t) {
      const Token* values = record(keyword, t, count, 5);
      const std::string name = "tetrahedron " + std::to_string(t + 1);
      std::array<int, 4> corners;
      for (int k = 0; k < 4; ++k) corners[k] = integerOf(values[k], "corner " + std::to_string(k + 1) + " of " + name);
      soup_.tetrahedra.push_back(corners);
      soup_.tetrahedronLines.push_back(values[0].line);
      soup_.tetrahedronNumbers.push_back(t + 1);
      soup_.tetrahedronLabels.push_back(integerOf(values[4], "the reference of " + name));
    }
  }

  std::string name_;
  std::vector<Token> tokens_;
  std::size_t next_ = 0;
  bool dimension_ = false;
  std::optional<int> verticesLine_, tetrahedraLine_;
  VolumeSoup soup_;
};

}  // namespace

VolumeSoup parseMedit(const std::filesystem::path& path) { return MeditParser(path).parse(); }

}  // namespace arap
