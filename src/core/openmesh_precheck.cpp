#include "openmesh_precheck.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "arap/errors.h"
#include "text_file.h"

namespace arap {
namespace {

constexpr std::string_view kSpace = " \t\r\n\v\f";

std::string lowercase(std::string_view word) {
  std::string lower(word);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}

/// Walks the words of a text, counting lines, without keeping them.
class WordCursor {
 public:
  explicit WordCursor(std::string_view text, int firstLine = 1) : text_(text), line_(firstLine) {}
  std::optional<std::string_view> next() {
    while (at_ < text_.size() && kSpace.find(text_[at_]) != std::string_view::npos) {
      if (text_[at_++] == '\n') ++line_;
    }
    if (at_ == text_.size()) return std::nullopt;
    const std::size_t start = at_;
    while (at_ < text_.size() && kSpace.find(text_[at_]) == std::string_view::npos) ++at_;
    wordLine_ = line_;
    return text_.substr(start, at_ - start);
  }
  /// The line of the last word read (the line before the first one until then).
  int line() const { return wordLine_; }

 private:
  std::string_view text_;
  std::size_t at_ = 0;
  int line_;
  int wordLine_ = line_ - 1;
};

/// The words of the line that starts at `at`, which then moves to the next line.
std::vector<std::string_view> nextLineWords(std::string_view text, std::size_t& at) {
  std::size_t end = text.find('\n', at);
  if (end == std::string_view::npos) end = text.size();
  WordCursor words(text.substr(at, end - at));
  at = end + 1;
  std::vector<std::string_view> tokens;
  while (const auto word = words.next()) tokens.push_back(*word);
  return tokens;
}

struct PlyProperty {
  std::string name;
  std::string type;       ///< The value type (of the items, for a list).
  std::string countType;  ///< The count type of a list; empty for a scalar.
};

struct PlyElement {
  std::string name;
  std::int64_t count = 0;
  int line = 0;  ///< Of its "element" statement.
  std::vector<PlyProperty> properties;
};

/// Bytes of a binary PLY scalar type, or 0 for a name OpenMesh would refuse anyway.
int plyTypeBytes(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32") {
    return 4;
  }
  if (type == "double" || type == "float64") return 8;
  return 0;
}

bool isFloatType(const std::string& type) {
  return type == "float" || type == "double" || type == "float32" || type == "float64";
}

void checkBinaryPlySize(const std::string& name, const std::vector<PlyElement>& elements, std::size_t bodyBytes) {
  long double needed = 0;
  for (const auto& element : elements) {
    int bytes = 0;
    for (const auto& property : element.properties) {
      bytes += plyTypeBytes(property.countType.empty() ? property.type : property.countType);
    }
    needed += static_cast<long double>(element.count) * bytes;
    if (needed > static_cast<long double>(bodyBytes)) {
      throw InputError(name + ": line " + std::to_string(element.line) + ": the header declares " +
                       std::to_string(element.count) + " " + element.name + " elements, more than the " +
                       std::to_string(bodyBytes) + " bytes after the header can hold; it is truncated or the counts "
                       "are wrong.");
    }
  }
}

void checkAsciiPlyBody(const std::string& name, const std::vector<PlyElement>& elements, std::string_view body,
                       int bodyLine) {
  WordCursor words(body, bodyLine);
  std::int64_t vertexCount = -1;
  for (const auto& element : elements) {
    if (element.name == "vertex") vertexCount = element.count;
    const bool isFace = element.name == "face";
    for (std::int64_t i = 0; i < element.count; ++i) {
      const std::string where = name + ": line " + std::to_string(words.line()) + ": " + element.name + " " +
                                std::to_string(i);
      auto value = [&](const PlyProperty& property, const std::string& type, bool isIndex) {
        const auto word = words.next();
        if (!word) {
          throw InputError(name + ": line " + std::to_string(words.line()) + ": the file ends after " +
                           std::to_string(i) + " of the " + std::to_string(element.count) + " " + element.name +
                           " elements that the header declares on line " + std::to_string(element.line) +
                           "; it is truncated or the counts are wrong.");
        }
        const std::string at = name + ": line " + std::to_string(words.line()) + ": " + element.name + " " +
                               std::to_string(i);
        if (isFloatType(type)) {
          if (!parseFiniteDouble(*word)) {
            throw InputError(at + " has " + quoteTokens({*word}) + " for " + property.name +
                             ", which is not a finite number.");
          }
          return std::int64_t{0};
        }
        const auto integer = parseInteger(*word);
        if (!integer) {
          throw InputError(at + " has " + quoteTokens({*word}) + " for " + property.name +
                           ", which is not a whole number.");
        }
        if (isIndex && vertexCount >= 0 && (*integer < 0 || *integer >= vertexCount)) {
          throw InputError(at + " refers to vertex " + std::to_string(*integer) + ", but the header declares " +
                           std::to_string(vertexCount) + " vertices.");
        }
        return *integer;
      };
      for (const auto& property : element.properties) {
        if (property.countType.empty()) {
          value(property, property.type, false);
          continue;
        }
        const std::int64_t n = value(property, property.countType, false);
        if (n < 0) throw InputError(where + " has a list of " + std::to_string(n) + " values for " + property.name + ".");
        const bool indices = isFace && (property.name == "vertex_indices" || property.name == "vertex_index");
        for (std::int64_t k = 0; k < n; ++k) value(property, property.type, indices);
      }
    }
  }
  if (words.next()) {
    std::string declared;
    for (const auto& element : elements) {
      declared += (declared.empty() ? "" : " and ") + std::to_string(element.count) + " " + element.name;
    }
    throw InputError(name + ": line " + std::to_string(words.line()) + ": the file has more data after the " +
                     declared + " elements that the header declares; the counts are wrong.");
  }
}

}  // namespace

void precheckPly(const std::filesystem::path& path, std::string_view text) {
  const std::string name = path.string();
  std::vector<PlyElement> elements;
  std::string format;
  std::size_t at = 0;
  int line = 0;
  // OpenMesh 9.0 loops for ever on a header that never ends, so the whole header is checked here.
  const auto refuse = [&](const std::string& problem) {
    throw InputError(name + ": line " + std::to_string(line) + ": " + problem);
  };
  while (at < text.size()) {
    ++line;
    const std::vector<std::string_view> tokens = nextLineWords(text, at);
    if (line == 1) {
      if (tokens.size() != 1 || tokens[0] != "ply") {
        refuse("a PLY file starts with the line 'ply', but this one reads " + quoteTokens(tokens) +
               "; it is not a PLY file.");
      }
      continue;
    }
    if (tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info") continue;
    if (tokens[0] == "end_header") {
      if (format.empty()) refuse("the header ends without a 'format' line.");
      for (const char* needed : {"vertex", "face"}) {
        const auto declares = [&](const PlyElement& element) { return element.name == needed; };
        if (std::none_of(elements.begin(), elements.end(), declares)) {
          refuse(std::string("the header ends without declaring the '") + needed + "' element.");
        }
      }
      if (format == "ascii") {
        checkAsciiPlyBody(name, elements, text.substr(std::min(at, text.size())), line + 1);
      } else {
        checkBinaryPlySize(name, elements, text.size() - std::min(at, text.size()));
      }
      return;
    }
    if (tokens[0] == "format") {
      if (tokens.size() != 3 || tokens[2] != "1.0" ||
          (tokens[1] != "ascii" && tokens[1] != "binary_little_endian" && tokens[1] != "binary_big_endian")) {
        refuse("the format line reads " + quoteTokens(tokens) +
               ", not 'format ascii|binary_little_endian|binary_big_endian 1.0'.");
      }
      format = tokens[1];
    } else if (tokens[0] == "element") {
      const auto count = tokens.size() == 3 ? parseInteger(tokens[2]) : std::nullopt;
      if (!count || *count < 0) {
        refuse("the element line reads " + quoteTokens(tokens) + ", not 'element NAME COUNT' with a whole COUNT >= 0.");
      }
      elements.push_back({std::string(tokens[1]), *count, line, {}});
    } else if (tokens[0] == "property") {
      if (elements.empty()) refuse("a property comes before any element.");
      if (tokens.size() == 5 && tokens[1] == "list") {
        elements.back().properties.push_back({std::string(tokens[4]), std::string(tokens[3]), std::string(tokens[2])});
      } else if (tokens.size() == 3 && tokens[1] != "list") {
        elements.back().properties.push_back({std::string(tokens[2]), std::string(tokens[1]), ""});
      } else {
        refuse("the property line reads " + quoteTokens(tokens) +
               ", not 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'.");
      }
    } else {
      refuse("the header has " + quoteTokens({tokens[0]}) +
             ", which is not a PLY header keyword (format, element, property, comment, obj_info, end_header).");
    }
  }
  refuse("the header has no 'end_header' line; the file is truncated or not a PLY file.");
}

void precheckStl(const std::filesystem::path& path, std::string_view text) {
  const std::string name = path.string();
  if (text.size() >= 84) {
    std::uint64_t declared = 0;
    for (int k = 3; k >= 0; --k) declared = declared << 8 | static_cast<unsigned char>(text[80 + k]);
    if (84 + 50 * declared == text.size()) return;  // A binary STL of the size its header declares.
  }
  WordCursor words(text);
  const auto first = words.next();
  if (!first || lowercase(*first) != "solid") {
    std::string binary = "it is too short for a binary STL (84 bytes at least)";
    if (text.size() >= 84) {
      std::uint64_t declared = 0;
      for (int k = 3; k >= 0; --k) declared = declared << 8 | static_cast<unsigned char>(text[80 + k]);
      binary = "as a binary STL its header declares " + std::to_string(declared) + " triangles, which take " +
               std::to_string(84 + 50 * declared) + " bytes";
    }
    throw InputError(name + ": this is not an ASCII STL (it does not start with 'solid'), and " + binary +
                     ", but the file has " + std::to_string(text.size()) + " bytes; it is truncated or not an STL "
                     "file.");
  }
  // Statement by statement: the keyword opens a line, and "vertex" takes the line's next three words.
  int facets = 0, facetVertices = 0;
  std::string last = "solid";
  std::size_t at = 0;
  int line = 0;
  while (at < text.size()) {
    ++line;
    const std::vector<std::string_view> tokens = nextLineWords(text, at);
    if (tokens.empty()) continue;
    last = lowercase(tokens[0]);
    if (last == "facet") {
      ++facets;
      facetVertices = 0;
    } else if (last == "vertex") {
      ++facetVertices;
      const bool finite = tokens.size() == 4 && std::all_of(tokens.begin() + 1, tokens.end(), [](std::string_view t) {
                            return parseFiniteDouble(t).has_value();
                          });
      if (!finite) {
        throw InputError(name + ": line " + std::to_string(line) + ": a vertex should be 3 finite numbers, but reads " +
                         quoteTokens(tokens) + ".");
      }
    } else if (last == "endfacet" && facetVertices != 3) {
      throw InputError(name + ": line " + std::to_string(line) + ": facet " + std::to_string(facets - 1) + " has " +
                       std::to_string(facetVertices) + " vertices, but an STL facet has 3.");
    }
  }
  if (last != "endsolid") {
    throw InputError(name + ": line " + std::to_string(line) + ": the file ends after " + std::to_string(facets) +
                     " facets without 'endsolid'; it is truncated.");
  }
}

}  // namespace arap
