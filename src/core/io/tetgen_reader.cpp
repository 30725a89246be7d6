// The TetGen .node/.ele reader (TetGen's manual, "File formats"): a .node file of points, an .ele file of
// tetrahedra with the same stem, and an optional .face file, which is kept for writing back. Points are numbered
// consecutively from 0 or 1, the first point's number choosing; `#` starts a comment.

#include <algorithm>
#include <array>
#include <limits>

#include "arap/errors.h"
#include "text_file.h"
#include "volume_layout.h"

namespace arap {
namespace {

class TetGenParser {
 public:
  explicit TetGenParser(const std::filesystem::path& path) {
    // The companions are named in the case of the given extension: mesh.ELE goes with mesh.NODE.
    const std::string extension = path.extension().string();
    const bool upper = extension == ".NODE" || extension == ".ELE";
    const bool givenNode = extension.size() == 5 && (extension[1] == 'n' || extension[1] == 'N');
    nodePath_ = givenNode ? path : std::filesystem::path(path).replace_extension(upper ? ".NODE" : ".node");
    elePath_ = givenNode ? std::filesystem::path(path).replace_extension(upper ? ".ELE" : ".ele") : path;
    facePath_ = std::filesystem::path(path).replace_extension(upper ? ".FACE" : ".face");
    soup_.format = VolumeFormat::TetGen;
    soup_.source = path;
    soup_.fileName = nodePath_.string();
    soup_.tetrahedronFileName = elePath_.string();
    soup_.layout = std::make_shared<VolumeLayout>();
    const std::filesystem::path& other = givenNode ? elePath_ : nodePath_;
    std::error_code error;
    if (!std::filesystem::exists(other, error)) {
      throw InputError(path.string() + ": the " + (givenNode ? std::string("tetrahedra") : "points") + " file " +
                       other.string() + " is missing; a TetGen mesh is a .node and an .ele file with the same name.");
    }
    soup_.layout->text = readWholeFile(nodePath_);
    soup_.layout->eleText = readWholeFile(elePath_);
    if (std::filesystem::is_regular_file(facePath_, error)) {
      soup_.layout->faceText = readWholeFile(facePath_);
      soup_.layout->hasFace = true;
      soup_.layout->extras.push_back("the .face file");
    }
  }

  VolumeSoup parse() {
    readNodes();
    readElements();
    return std::move(soup_);
  }

 private:
  [[noreturn]] static void fail(const std::filesystem::path& file, int line, const std::string& problem) {
    throw InputError(file.string() + ": line " + std::to_string(line) + ": " + problem);
  }

  static std::int64_t integerOf(const std::filesystem::path& file, const TextLine& line, std::size_t k,
                                const std::string& what, std::int64_t least, std::int64_t most) {
    const auto value = parseInteger(line.tokens[k]);
    if (!value || *value < least || *value > most) {
      fail(file, line.number,
           what + " should be a whole number from " + std::to_string(least) + " to " + std::to_string(most) +
               ", but reads " + quoteTokens({line.tokens[k]}) + ".");
    }
    return *value;
  }

  /// The header line of `file`: `count` whole numbers at least (the rest optional, 0 when absent).
  static std::vector<std::int64_t> header(const std::filesystem::path& file, const std::vector<TextLine>& lines,
                                          std::size_t least, const std::string& layout) {
    if (lines.empty()) throw InputError(file.string() + ": the file holds only comments and blank lines.");
    const TextLine& line = lines[0];
    if (line.tokens.size() < least || line.tokens.size() > 4) {
      fail(file, line.number, "the header should be '" + layout + "', but reads " + quoteTokens(line.tokens) + ".");
    }
    std::vector<std::int64_t> values(4, 0);
    for (std::size_t k = 0; k < line.tokens.size(); ++k) {
      values[k] =
          integerOf(file, line, k, "the header's value " + std::to_string(k + 1), 0, std::numeric_limits<int>::max());
    }
    return values;
  }

  /// The records after the header: exactly `count` lines, refusing fewer or more.
  static void checkRecordCount(const std::filesystem::path& file, const std::vector<TextLine>& lines,
                               std::int64_t count, const std::string& what) {
    const auto found = static_cast<std::int64_t>(lines.size()) - 1;
    if (found < count) {
      fail(file, lines.back().number,
           "the header (line " + std::to_string(lines[0].number) + ") declares " +
               counted(count, what, what == "point" ? "points" : "tetrahedra") + ", but the file ends after " +
               std::to_string(found) + "; it is truncated or the count is wrong.");
    }
    if (found > count) {
      fail(file, lines[static_cast<std::size_t>(count) + 1].number,
           "the header (line " + std::to_string(lines[0].number) + ") declares " +
               counted(count, what, what == "point" ? "points" : "tetrahedra") +
               ", but the file holds more lines after them (" +
               quoteTokens(lines[static_cast<std::size_t>(count) + 1].tokens) + ").");
    }
  }

  void readNodes() {
    const std::vector<TextLine> lines = tokenizedLines(soup_.layout->text);
    const auto values = header(nodePath_, lines, 2, "points dimension attributes boundary-markers");
    const std::int64_t count = values[0], attributes = values[2], markers = values[3];
    if (count == 0) {
      fail(nodePath_, lines[0].number,
           "the file declares 0 points (the points of a .poly file are not read); a "
           "tetrahedral mesh needs its points here.");
    }
    if (values[1] != 3) {
      fail(nodePath_, lines[0].number,
           "the points have dimension " + std::to_string(values[1]) + ", but a tetrahedral mesh needs 3.");
    }
    if (markers > 1) {
      fail(nodePath_, lines[0].number,
           "the header declares " + std::to_string(markers) + " boundary markers per point, but TetGen has 0 or 1.");
    }
    if (attributes > 0) {
      soup_.layout->extras.push_back(counted(attributes, "attribute", "attributes") + " per point");
    }
    checkRecordCount(nodePath_, lines, count, "point");
    const std::size_t perLine = 4 + static_cast<std::size_t>(attributes + markers);
    soup_.points.reserve(static_cast<std::size_t>(count));
    soup_.pointNumbers.reserve(static_cast<std::size_t>(count));
    soup_.layout->coordinates.reserve(static_cast<std::size_t>(count));
    for (std::int64_t p = 0; p < count; ++p) {
      const TextLine& line = lines[static_cast<std::size_t>(p) + 1];
      if (line.tokens.size() != perLine) {
        fail(nodePath_, line.number,
             "a point should be " + std::to_string(perLine) + " values (its number, x, y, z, " +
                 std::to_string(attributes) + " attributes and " + std::to_string(markers) +
                 " boundary marker), but the line has " + std::to_string(line.tokens.size()) + " (" +
                 quoteTokens(line.tokens) + ").");
      }
      const std::int64_t number = integerOf(nodePath_, line, 0, "a point's number", 0, std::numeric_limits<int>::max());
      if (p == 0) {
        if (number > 1) {
          fail(nodePath_, line.number,
               "the first point is numbered " + std::to_string(number) + ", but TetGen numbers points from 0 or 1.");
        }
        base_ = number;
      } else if (number != base_ + p) {
        fail(nodePath_, line.number,
             "point " + std::to_string(base_ + p) + " was expected here, but the line is " + "numbered " +
                 std::to_string(number) + "; TetGen numbers points consecutively.");
      }
      Eigen::Vector3d point;
      for (int k = 0; k < 3; ++k) {
        const auto value = parseFiniteDouble(line.tokens[static_cast<std::size_t>(k) + 1]);
        if (!value) {
          fail(nodePath_, line.number,
               "point " + std::to_string(number) + " has the coordinate " +
                   quoteTokens({line.tokens[static_cast<std::size_t>(k) + 1]}) + ", which is not a finite number.");
        }
        point[k] = *value;
      }
      for (std::size_t k = 4; k < 4 + static_cast<std::size_t>(attributes); ++k) {
        if (!parseFiniteDouble(line.tokens[k])) {
          fail(nodePath_, line.number,
               "point " + std::to_string(number) + " has the attribute " + quoteTokens({line.tokens[k]}) +
                   ", which is not a finite number.");
        }
      }
      if (markers == 1) {
        soup_.vertexLabels.push_back(static_cast<int>(
            integerOf(nodePath_, line, perLine - 1, "the boundary marker of point " + std::to_string(number),
                      std::numeric_limits<int>::min(), std::numeric_limits<int>::max())));
      }
      soup_.points.push_back(point);
      soup_.pointNumbers.push_back(number);
      soup_.layout->coordinates.push_back(soup_.layout->spanOf(line.tokens[1], line.tokens[3]));
    }
  }

  void readElements() {
    const std::vector<TextLine> lines = tokenizedLines(soup_.layout->eleText);
    const auto values = header(elePath_, lines, 2, "tetrahedra nodes-per-tetrahedron attributes");
    const std::int64_t count = values[0], attributes = values[2];
    if (values[1] == 10) {
      fail(elePath_, lines[0].number,
           "the tetrahedra have 10 nodes (second order), but arap deforms 4-node "
           "tetrahedra only; run TetGen without -o2.");
    }
    if (values[1] != 4) {
      fail(elePath_, lines[0].number,
           "the header declares " + std::to_string(values[1]) + " nodes per tetrahedron, but TetGen has 4 (or 10).");
    }
    if (values[3] != 0 || lines[0].tokens.size() > 3) {
      fail(elePath_, lines[0].number,
           "the header should be 'tetrahedra nodes-per-tetrahedron attributes', but "
           "reads " +
               quoteTokens(lines[0].tokens) + ".");
    }
    checkRecordCount(elePath_, lines, count, "tetrahedron");
    const std::size_t perLine = 5 + static_cast<std::size_t>(attributes);
    // The first attribute is TetGen's region attribute (-A): the tetrahedra's label when all are whole numbers.
    bool integerRegions = attributes > 0;
    if (attributes > 1) {
      soup_.layout->extras.push_back(counted(attributes - 1, "further attribute", "further attributes") +
                                     " per tetrahedron");
    }
    std::int64_t base = 0;
    for (std::int64_t t = 0; t < count; ++t) {
      const TextLine& line = lines[static_cast<std::size_t>(t) + 1];
      if (line.tokens.size() != perLine) {
        fail(elePath_, line.number,
             "a tetrahedron should be " + std::to_string(perLine) + " values (its number, 4 corners and " +
                 std::to_string(attributes) + " attributes), but the line has " + std::to_string(line.tokens.size()) +
                 " (" + quoteTokens(line.tokens) + ").");
      }
      const std::int64_t number =
          integerOf(elePath_, line, 0, "a tetrahedron's number", 0, std::numeric_limits<int>::max());
      if (t == 0) {
        if (number > 1) {
          fail(
              elePath_, line.number,
              "the first tetrahedron is numbered " + std::to_string(number) + ", but TetGen numbers them from 0 or 1.");
        }
        base = number;
      } else if (number != base + t) {
        fail(elePath_, line.number,
             "tetrahedron " + std::to_string(base + t) + " was expected here, but the line is numbered " +
                 std::to_string(number) + "; TetGen numbers tetrahedra consecutively.");
      }
      std::array<int, 4> corners;
      const std::int64_t last = base_ + static_cast<std::int64_t>(soup_.points.size()) - 1;
      for (std::size_t k = 0; k < 4; ++k) {
        const auto corner = parseInteger(line.tokens[k + 1]);
        if (!corner || *corner < base_ || *corner > last) {
          fail(elePath_, line.number,
               "tetrahedron " + std::to_string(number) + " refers to point " + quoteTokens({line.tokens[k + 1]}) +
                   ", but " + nodePath_.string() + " has the points " + std::to_string(base_) + " to " +
                   std::to_string(last) + ".");
        }
        corners[k] = static_cast<int>(*corner - base_);
      }
      int region = 0;
      for (std::size_t k = 5; k < perLine; ++k) {
        if (!parseFiniteDouble(line.tokens[k])) {
          fail(elePath_, line.number,
               "tetrahedron " + std::to_string(number) + " has the attribute " + quoteTokens({line.tokens[k]}) +
                   ", which is not a finite number.");
        }
      }
      if (attributes > 0) {
        const auto whole = parseInteger(line.tokens[5]);
        if (whole && *whole >= std::numeric_limits<int>::min() && *whole <= std::numeric_limits<int>::max()) {
          region = static_cast<int>(*whole);
        } else {
          integerRegions = false;
        }
      }
      soup_.tetrahedra.push_back(corners);
      soup_.tetrahedronNumbers.push_back(number);
      soup_.tetrahedronLines.push_back(line.number);
      soup_.tetrahedronLabels.push_back(region);
    }
    if (attributes > 0 && !integerRegions) {
      soup_.tetrahedronLabels.clear();
      soup_.layout->extras.push_back("the region attribute of each tetrahedron");
    }
  }

  std::filesystem::path nodePath_, elePath_, facePath_;
  std::int64_t base_ = 0;
  VolumeSoup soup_;
};

}  // namespace

VolumeSoup parseTetGen(const std::filesystem::path& path) { return TetGenParser(path).parse(); }

}  // namespace arap
