// The gmsh ASCII .msh reader, versions 2.2 and 4.1 (gmsh reference manual, "MSH file format"): sections from $Name
// to $EndName; 4-node tetrahedra are read, points, lines and triangles checked and kept, every other section kept
// in the text, which the writer gives back with only the node coordinates changed. `#` is no comment in gmsh (a
// physical name may hold one), so lines are cut here rather than by tokenizedLines.

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <optional>
#include <unordered_map>

#include "arap/errors.h"
#include "text_file.h"
#include "volume_layout.h"

namespace arap {
namespace {

/// gmsh's element types, by number (the manual's list), as messages name them.
const char* elementTypeName(std::int64_t type) {
  switch (type) {
    case 1:
      return "2-node line";
    case 2:
      return "3-node triangle";
    case 3:
      return "4-node quadrangle";
    case 4:
      return "4-node tetrahedron";
    case 5:
      return "8-node hexahedron";
    case 6:
      return "6-node prism";
    case 7:
      return "5-node pyramid";
    case 8:
      return "3-node second-order line";
    case 9:
      return "6-node second-order triangle";
    case 10:
      return "9-node second-order quadrangle";
    case 11:
      return "10-node second-order tetrahedron";
    case 12:
      return "27-node second-order hexahedron";
    case 13:
      return "18-node second-order prism";
    case 14:
      return "14-node second-order pyramid";
    case 15:
      return "1-node point";
    case 16:
      return "8-node second-order quadrangle";
    case 17:
      return "20-node second-order hexahedron";
    case 18:
      return "15-node second-order prism";
    case 19:
      return "13-node second-order pyramid";
    default:
      return nullptr;
  }
}

/// The nodes of the element types that are read (points, lines and triangles are kept, tetrahedra deformed), or 0.
int nodesOf(std::int64_t type) {
  switch (type) {
    case 15:
      return 1;
    case 1:
      return 2;
    case 2:
      return 3;
    case 4:
      return 4;
    default:
      return 0;
  }
}

struct RawLine {
  int number = 0;
  std::vector<std::string_view> tokens;
};

/// The non-blank lines of `text`, cut at spaces, tabs and CRs, with no comment removed.
std::vector<RawLine> rawLines(std::string_view text) {
  std::vector<RawLine> lines;
  int number = 0;
  for (std::size_t at = 0; at < text.size();) {
    ++number;
    const std::size_t before = at;
    RawLine line;
    line.tokens = nextLineWords(text, at);
    line.number = number;
    if (at <= before) break;
    if (!line.tokens.empty()) lines.push_back(std::move(line));
  }
  return lines;
}

class GmshParser {
 public:
  explicit GmshParser(const std::filesystem::path& path) : name_(path.string()) {
    soup_.format = VolumeFormat::Gmsh;
    soup_.source = path;
    soup_.fileName = soup_.tetrahedronFileName = name_;
    soup_.tetrahedronNoun = "element";
    soup_.layout = std::make_shared<VolumeLayout>();
    soup_.layout->text = readWholeFile(path);
    lines_ = rawLines(soup_.layout->text);
  }

  VolumeSoup parse() {
    readFormat();
    while (next_ < lines_.size()) {
      const RawLine& start = lines_[next_++];
      const std::string_view word = start.tokens[0];
      if (word.size() < 2 || word[0] != '$' || start.tokens.size() != 1) {
        fail(start.number, "a section such as $Nodes or $Elements was expected, but the line reads " +
                               quoteTokens(start.tokens) + "; a section before it may hold more than its count says.");
      }
      const std::string name(word.substr(1));
      if (name.rfind("End", 0) == 0) {
        fail(start.number, "'" + std::string(word) + "' ends a section that was not started.");
      }
      if (name == "MeshFormat") fail(start.number, "a second $MeshFormat section; a file has one, first.");
      if (name == "PhysicalNames") {
        readPhysicalNames(start);
      } else if (name == "Entities" && version4_) {
        readEntities(start);
      } else if (name == "Nodes") {
        once(start, nodesLine_);
        version4_ ? readNodes4(start) : readNodes2(start);
      } else if (name == "Elements") {
        once(start, elementsLine_);
        if (!nodesLine_) fail(start.number, "the $Elements section comes before the $Nodes section.");
        version4_ ? readElements4(start) : readElements2(start);
      } else {
        skipSection(start, name);
        continue;
      }
      expectEnd(start, name);
    }
    if (!nodesLine_) throw InputError(name_ + ": the file has no $Nodes section; a volume mesh needs its nodes.");
    if (!elementsLine_) {
      throw InputError(name_ + ": the file has no $Elements section; a volume mesh needs its tetrahedra.");
    }
    for (const auto& [what, count] : keptElements_) {
      if (count > 0) soup_.layout->extras.push_back(counted(count, what, what + "s"));
    }
    return std::move(soup_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw InputError(name_ + ": line " + std::to_string(line) + ": " + problem);
  }

  /// The next line of the section that `start` opened; refuses the end of the file.
  const RawLine& nextLine(const RawLine& start) {
    if (next_ >= lines_.size()) {
      fail(lines_.back().number, "the file ends inside the " + std::string(start.tokens[0]) + " section (line " +
                                     std::to_string(start.number) + "); it is truncated or a count is wrong.");
    }
    return lines_[next_++];
  }

  std::int64_t integerOf(const RawLine& line, std::size_t k, const std::string& what, std::int64_t least = 0,
                         std::int64_t most = std::numeric_limits<int>::max()) const {
    if (k >= line.tokens.size()) {
      fail(line.number, what + " is missing: the line reads " + quoteTokens(line.tokens) + ".");
    }
    const auto value = parseInteger(line.tokens[k]);
    if (!value || *value < least || *value > most) {
      fail(line.number, what + " should be a whole number from " + std::to_string(least) + " to " +
                            std::to_string(most) + ", but reads " + quoteTokens({line.tokens[k]}) + ".");
    }
    return *value;
  }

  void expectTokens(const RawLine& line, std::size_t count, const std::string& what) const {
    if (line.tokens.size() != count) {
      fail(line.number, what + " should be " + std::to_string(count) + " values, but the line has " +
                            std::to_string(line.tokens.size()) + " (" + quoteTokens(line.tokens) + ").");
    }
  }

  void once(const RawLine& start, std::optional<int>& seen) {
    if (seen) {
      fail(start.number, "a second " + std::string(start.tokens[0]) + " section (the first is on line " +
                             std::to_string(*seen) + "); a file may have one.");
    }
    seen = start.number;
  }

  void expectEnd(const RawLine& start, const std::string& name) {
    const RawLine& end = nextLine(start);
    if (end.tokens.size() != 1 || end.tokens[0] != "$End" + name) {
      fail(end.number, "the $" + name + " section (line " + std::to_string(start.number) + ") should end with $End" +
                           name + " here, but the line reads " + quoteTokens(end.tokens) +
                           "; its count does not match its content.");
    }
  }

  void readFormat() {
    if (lines_.empty()) throw InputError(name_ + ": not a gmsh file: it holds only blank lines.");
    const RawLine& first = lines_[0];
    if (first.tokens.size() != 1 || first.tokens[0] != "$MeshFormat") {
      fail(first.number,
           "not a gmsh file: it should start with $MeshFormat, but reads " + quoteTokens(first.tokens) + ".");
    }
    if (lines_.size() < 2) fail(first.number, "the file ends after $MeshFormat.");
    const RawLine& format = lines_[1];
    if (format.tokens.size() != 3) {
      fail(format.number, "the format line should be 'version file-type data-size' (e.g. '4.1 0 8'), but reads " +
                              quoteTokens(format.tokens) + ".");
    }
    const std::string_view version = format.tokens[0];
    if (format.tokens[1] == "1") {
      fail(format.number, "this is a binary gmsh file, which is not read; save it as ASCII (gmsh: File > Export, " +
                              std::string("or -format msh41 without -bin)."));
    }
    if (format.tokens[1] != "0") {
      fail(format.number, "the file type should be 0 (ASCII), but reads " + quoteTokens({format.tokens[1]}) + ".");
    }
    if (version == "2.2") {
      version4_ = false;
    } else if (version == "4.1") {
      version4_ = true;
    } else {
      fail(format.number, "the file is in MSH version " + quoteTokens({version}) +
                              ", which is not read; save it as version 4.1 or 2.2 (gmsh -format msh41 or msh22).");
    }
    integerOf(format, 2, "the data size", 1, 16);
    next_ = 2;
    expectEnd(first, "MeshFormat");
  }

  void skipSection(const RawLine& start, const std::string& name) {
    const std::string end = "$End" + name;
    while (true) {
      const RawLine& line = nextLine(start);
      if (line.tokens.size() == 1 && line.tokens[0] == end) break;
    }
    soup_.layout->extras.push_back("the " + std::string(start.tokens[0]) + " section");
  }

  void readPhysicalNames(const RawLine& start) {
    const RawLine& countLine = nextLine(start);
    expectTokens(countLine, 1, "the number of physical names");
    const std::int64_t count = integerOf(countLine, 0, "the number of physical names");
    for (std::int64_t k = 0; k < count; ++k) {
      const RawLine& line = nextLine(start);
      if (line.tokens.size() < 3 || line.tokens[2].front() != '"') {
        fail(line.number, "a physical name should be 'dimension tag \"name\"', but the line reads " +
                              quoteTokens(line.tokens) + ".");
      }
      integerOf(line, 0, "the dimension of a physical name", 0, 3);
      integerOf(line, 1, "the tag of a physical name", std::numeric_limits<int>::min());
    }
    if (count > 0) soup_.layout->extras.push_back(counted(count, "physical name", "physical names"));
  }

  void readEntities(const RawLine& start) {
    const RawLine& counts = nextLine(start);
    expectTokens(counts, 4, "the entity counts (points, curves, surfaces, volumes)");
    for (int dimension = 0; dimension < 4; ++dimension) {
      const std::int64_t count = integerOf(counts, static_cast<std::size_t>(dimension), "an entity count");
      for (std::int64_t k = 0; k < count; ++k) {
        const RawLine& line = nextLine(start);
        // A point: tag x y z; a curve, surface or volume: tag and its bounding box. Then the physical tags.
        const std::size_t physicalAt = dimension == 0 ? 4 : 7;
        for (std::size_t j = 1; j < physicalAt && j < line.tokens.size(); ++j) {
          if (!parseFiniteDouble(line.tokens[j])) {
            fail(line.number,
                 "an entity's coordinates should be numbers, but the line reads " + quoteTokens(line.tokens) + ".");
          }
        }
        const std::int64_t tag = integerOf(line, 0, "an entity's tag", std::numeric_limits<int>::min());
        const std::int64_t physicals = integerOf(line, physicalAt, "the number of physical tags of an entity");
        if (line.tokens.size() < physicalAt + 1 + static_cast<std::size_t>(physicals)) {
          fail(line.number, "the entity declares " + std::to_string(physicals) + " physical tags but lists fewer (" +
                                quoteTokens(line.tokens) + ").");
        }
        for (std::int64_t p = 0; p < physicals; ++p) {
          integerOf(line, physicalAt + 1 + static_cast<std::size_t>(p), "a physical tag",
                    std::numeric_limits<int>::min());
        }
        if (dimension == 3 && physicals > 0) {
          volumePhysicals_[tag] = static_cast<int>(*parseInteger(line.tokens[physicalAt + 1]));
        }
      }
    }
  }

  void addNode(const RawLine& line, std::int64_t tag, std::size_t first) {
    Eigen::Vector3d point;
    for (int k = 0; k < 3; ++k) {
      const auto value = parseFiniteDouble(line.tokens[first + static_cast<std::size_t>(k)]);
      if (!value) {
        fail(line.number, "node " + std::to_string(tag) + " has the coordinate " +
                              quoteTokens({line.tokens[first + static_cast<std::size_t>(k)]}) +
                              ", which is not a finite number.");
      }
      point[k] = *value;
    }
    const auto [where, added] = nodeIndex_.emplace(tag, static_cast<int>(soup_.points.size()));
    if (!added) fail(line.number, "node " + std::to_string(tag) + " is defined a second time.");
    soup_.points.push_back(point);
    soup_.pointNumbers.push_back(tag);
    soup_.layout->coordinates.push_back(soup_.layout->spanOf(line.tokens[first], line.tokens[first + 2]));
  }

  void reserveNodes(std::int64_t count) {
    const std::size_t reserve = reservable(count, soup_.layout->text.size(), 4);
    soup_.points.reserve(reserve);
    soup_.pointNumbers.reserve(reserve);
    soup_.layout->coordinates.reserve(reserve);
  }

  void readNodes2(const RawLine& start) {
    const RawLine& countLine = nextLine(start);
    expectTokens(countLine, 1, "the number of nodes");
    const std::int64_t count = integerOf(countLine, 0, "the number of nodes");
    reserveNodes(count);
    for (std::int64_t k = 0; k < count; ++k) {
      const RawLine& line = nextLine(start);
      expectTokens(line, 4, "a node (its tag, x, y and z)");
      addNode(line, integerOf(line, 0, "a node's tag", 1), 1);
    }
  }

  void readNodes4(const RawLine& start) {
    const RawLine& header = nextLine(start);
    expectTokens(header, 4, "the node counts (entity blocks, nodes, smallest and largest tag)");
    const std::int64_t blocks = integerOf(header, 0, "the number of node blocks");
    const std::int64_t count = integerOf(header, 1, "the number of nodes");
    integerOf(header, 2, "the smallest node tag");
    integerOf(header, 3, "the largest node tag");
    reserveNodes(count);
    std::vector<std::int64_t> tags;
    for (std::int64_t b = 0; b < blocks; ++b) {
      const RawLine& blockLine = nextLine(start);
      expectTokens(blockLine, 4, "a node block's header (entity dimension, entity tag, parametric, nodes)");
      const std::int64_t dimension = integerOf(blockLine, 0, "the entity dimension of a node block", 0, 3);
      integerOf(blockLine, 1, "the entity tag of a node block", std::numeric_limits<int>::min());
      const std::int64_t parametric = integerOf(blockLine, 2, "the parametric flag of a node block", 0, 1);
      const std::int64_t size = integerOf(blockLine, 3, "the number of nodes in a block");
      if (static_cast<std::int64_t>(soup_.points.size()) + size > count) {
        fail(blockLine.number, "the node blocks hold more nodes than the " + std::to_string(count) +
                                   " the section's header (line " + std::to_string(header.number) + ") declares.");
      }
      tags.clear();
      for (std::int64_t k = 0; k < size; ++k) {
        const RawLine& line = nextLine(start);
        expectTokens(line, 1, "a node tag");
        tags.push_back(integerOf(line, 0, "a node tag", 1, std::numeric_limits<std::int64_t>::max()));
      }
      // The coordinates, then the parametric coordinates on the entity (u, v, w as its dimension asks), kept.
      const std::size_t values = 3 + static_cast<std::size_t>(parametric * dimension);
      for (std::int64_t k = 0; k < size; ++k) {
        const RawLine& line = nextLine(start);
        expectTokens(line, values, "node " + std::to_string(tags[static_cast<std::size_t>(k)]) + "'s coordinates");
        for (std::size_t j = 3; j < values; ++j) {
          if (!parseFiniteDouble(line.tokens[j])) {
            fail(line.number, "node " + std::to_string(tags[static_cast<std::size_t>(k)]) +
                                  " has the parametric coordinate " + quoteTokens({line.tokens[j]}) +
                                  ", which is not a finite number.");
          }
        }
        addNode(line, tags[static_cast<std::size_t>(k)], 0);
      }
    }
    if (static_cast<std::int64_t>(soup_.points.size()) != count) {
      fail(header.number, "the header declares " + counted(count, "node", "nodes") + ", but its blocks hold " +
                              std::to_string(soup_.points.size()) + ".");
    }
  }

  /// Checks an element of `type` whose nodes are tokens [first, first + nodes) of `line`, and keeps a tetrahedron.
  void addElement(const RawLine& line, std::int64_t tag, std::int64_t type, std::size_t first, int physical) {
    const int nodes = nodesOf(type);
    if (nodes == 0) {
      const char* name = elementTypeName(type);
      // "an 8-node hexahedron", "an 18-node second-order prism", "a 6-node prism".
      const std::string article = name && (name[0] == '8' || std::string(name).rfind("18", 0) == 0) ? "an " : "a ";
      fail(line.number, "element " + std::to_string(tag) + " is " +
                            (name ? article + std::string(name) : "of the element type") + " (type " +
                            std::to_string(type) + "), which arap cannot deform; only 4-node tetrahedra (type 4) " +
                            "are read, with points, lines and triangles beside them.");
    }
    expectTokens(line, first + static_cast<std::size_t>(nodes),
                 "element " + std::to_string(tag) + " (a " + elementTypeName(type) + ")");
    std::array<int, 4> corners{};
    for (int k = 0; k < nodes; ++k) {
      const auto node = parseInteger(line.tokens[first + static_cast<std::size_t>(k)]);
      const auto found = node ? nodeIndex_.find(*node) : nodeIndex_.end();
      if (found == nodeIndex_.end()) {
        fail(line.number, "element " + std::to_string(tag) + " refers to node " +
                              quoteTokens({line.tokens[first + static_cast<std::size_t>(k)]}) +
                              ", which the $Nodes section does not define.");
      }
      corners[static_cast<std::size_t>(k)] = found->second;
    }
    if (type != 4) {
      ++keptElements_[type == 15 ? "point" : type == 1 ? "line" : "triangle"];
      return;
    }
    soup_.tetrahedra.push_back(corners);
    soup_.tetrahedronNumbers.push_back(tag);
    soup_.tetrahedronLines.push_back(line.number);
    soup_.tetrahedronLabels.push_back(physical);
  }

  void reserveElements(std::int64_t count) {
    const std::size_t reserve = reservable(count, soup_.layout->text.size(), 5);
    soup_.tetrahedra.reserve(reserve);
    soup_.tetrahedronNumbers.reserve(reserve);
    soup_.tetrahedronLines.reserve(reserve);
    soup_.tetrahedronLabels.reserve(reserve);
  }

  void readElements2(const RawLine& start) {
    const RawLine& countLine = nextLine(start);
    expectTokens(countLine, 1, "the number of elements");
    const std::int64_t count = integerOf(countLine, 0, "the number of elements");
    reserveElements(count);
    for (std::int64_t k = 0; k < count; ++k) {
      const RawLine& line = nextLine(start);
      const std::int64_t tag = integerOf(line, 0, "an element's tag", 1);
      const std::int64_t type = integerOf(line, 1, "the type of element " + std::to_string(tag), 1);
      const std::int64_t tags = integerOf(line, 2, "the number of tags of element " + std::to_string(tag), 0, 64);
      for (std::int64_t j = 0; j < tags; ++j) {
        integerOf(line, 3 + static_cast<std::size_t>(j), "a tag of element " + std::to_string(tag),
                  std::numeric_limits<int>::min());
      }
      // The first tag is the physical group, the second the elementary entity (gmsh manual, MSH 2).
      const int physical = tags > 0 ? static_cast<int>(*parseInteger(line.tokens[3])) : 0;
      addElement(line, tag, type, 3 + static_cast<std::size_t>(tags), physical);
    }
  }

  void readElements4(const RawLine& start) {
    const RawLine& header = nextLine(start);
    expectTokens(header, 4, "the element counts (entity blocks, elements, smallest and largest tag)");
    const std::int64_t blocks = integerOf(header, 0, "the number of element blocks");
    const std::int64_t count = integerOf(header, 1, "the number of elements");
    integerOf(header, 2, "the smallest element tag");
    integerOf(header, 3, "the largest element tag");
    reserveElements(count);
    std::int64_t total = 0;
    for (std::int64_t b = 0; b < blocks; ++b) {
      const RawLine& blockLine = nextLine(start);
      expectTokens(blockLine, 4, "an element block's header (entity dimension, entity tag, element type, elements)");
      const std::int64_t dimension = integerOf(blockLine, 0, "the entity dimension of an element block", 0, 3);
      const std::int64_t entity =
          integerOf(blockLine, 1, "the entity tag of an element block", std::numeric_limits<int>::min());
      const std::int64_t type = integerOf(blockLine, 2, "the element type of a block", 1);
      const std::int64_t size = integerOf(blockLine, 3, "the number of elements in a block");
      total += size;
      if (total > count) {
        fail(blockLine.number, "the element blocks hold more elements than the " + std::to_string(count) +
                                   " the section's header (line " + std::to_string(header.number) + ") declares.");
      }
      const auto physical = dimension == 3 ? volumePhysicals_.find(entity) : volumePhysicals_.end();
      for (std::int64_t k = 0; k < size; ++k) {
        const RawLine& line = nextLine(start);
        const std::int64_t tag = integerOf(line, 0, "an element's tag", 1, std::numeric_limits<std::int64_t>::max());
        addElement(line, tag, type, 1, physical == volumePhysicals_.end() ? 0 : physical->second);
      }
    }
    if (total != count) {
      fail(header.number, "the header declares " + counted(count, "element", "elements") + ", but its blocks hold " +
                              std::to_string(total) + ".");
    }
  }

  std::string name_;
  std::vector<RawLine> lines_;
  std::size_t next_ = 0;
  bool version4_ = false;
  std::optional<int> nodesLine_, elementsLine_;
  std::unordered_map<std::int64_t, int> nodeIndex_;        // Node tag -> vertex index.
  std::unordered_map<std::int64_t, int> volumePhysicals_;  // Volume entity tag -> its first physical tag (4.1).
  std::map<std::string, std::int64_t> keptElements_;       // Points, lines and triangles, for the extras.
  VolumeSoup soup_;
};

}  // namespace

VolumeSoup parseGmsh(const std::filesystem::path& path) { return GmshParser(path).parse(); }

}  // namespace arap
