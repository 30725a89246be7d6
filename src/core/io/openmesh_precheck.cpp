#include "openmesh_precheck.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "arap/errors.h"
#include "text_file.h"

namespace arap {
namespace {

std::string lowercase(std::string_view word) {
  std::string lower(word);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}


// OpenMesh's STL reader merges the points whose coordinates all differ by at most FLT_MIN (1.2e-38), through a
// std::map ordered by that comparison; among coordinates this close to 0 "equal" is not transitive, so which points
// it merges depends on the order of the facets, and a mesh written back can read as other triangles. Two different
// floats of at least this magnitude (or 0) always differ by more than FLT_MIN.
constexpr double kSmallestSeparableCoordinate = 0x1p-100;

bool tooCloseToZero(double coordinate) {
  return coordinate != 0 && std::fabs(coordinate) < kSmallestSeparableCoordinate;
}

std::string tooCloseToZeroProblem(double coordinate) {
  char text[160];
  std::snprintf(text, sizeof text,
                "the coordinate %.3g is not 0 but smaller than %.2g (2^-100), where OpenMesh's STL reader cannot "
                "tell which points are the same; write it as 0.",
                coordinate, kSmallestSeparableCoordinate);
  return text;
}

// A binary STL's corners: a coordinate too close to 0 is refused, naming the triangle and corner.
void precheckBinaryStl(const std::string& name, std::string_view text, std::uint64_t triangles) {
  for (std::uint64_t t = 0; t < triangles; ++t) {
    const char* corners = text.data() + 84 + 50 * t + 12;  // After the facet's normal.
    for (int k = 0; k < 9; ++k) {
      float coordinate;
      std::memcpy(&coordinate, corners + 4 * k, 4);
      if (tooCloseToZero(coordinate)) {
        throw InputError(name + ": triangle " + std::to_string(t) + ", corner " + std::to_string(k / 3) + ": " +
                         tooCloseToZeroProblem(coordinate));
      }
    }
  }
}

}  // namespace

void precheckStl(const std::filesystem::path& path, std::string_view text) {
  const std::string name = path.string();
  if (text.size() >= 84) {
    std::uint64_t declared = 0;
    for (int k = 3; k >= 0; --k) declared = declared << 8 | static_cast<unsigned char>(text[80 + k]);
    if (84 + 50 * declared == text.size()) {  // A binary STL of the size its header declares.
      precheckBinaryStl(name, text, declared);
      return;
    }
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
  // Statement by statement, as OpenMesh 9.0 reads them: any line holding "outer" or "OUTER" opens a triangle, and the
  // next three lines, whatever they say, are its corners (their first word skipped). So such a line must be a facet's
  // one 'outer loop', and the three lines after it its vertices.
  int facets = 0, facetVertices = 0;
  bool open = false;       // Inside a facet, between 'facet' and 'endfacet'.
  bool looped = false;     // The open facet has had its 'outer loop'.
  int cornersToRead = 0;   // Lines OpenMesh reads as corners next.
  std::string last = "solid";
  std::size_t at = 0;
  int line = 0;
  while (at < text.size()) {
    ++line;
    const std::size_t lineStart = at;
    const std::vector<std::string_view> tokens = nextLineWords(text, at);
    const std::string_view lineText = text.substr(lineStart, std::min(at, text.size()) - lineStart);
    const auto refuse = [&](const std::string& problem) {
      throw InputError(name + ": line " + std::to_string(line) + ": " + problem);
    };
    // A vertex line's 3 coordinates, when it has exactly 3 and each is a finite number.
    const auto vertexCoordinates = [&]() -> std::optional<std::array<double, 3>> {
      if (tokens.size() != 4) return std::nullopt;
      std::array<double, 3> coordinates{};
      for (int k = 0; k < 3; ++k) {
        const auto value = parseFiniteDouble(tokens[k + 1]);
        if (!value) return std::nullopt;
        coordinates[k] = *value;
      }
      return coordinates;
    };
    if (cornersToRead > 0) {
      --cornersToRead;
      if (tokens.empty() || lowercase(tokens[0]) != "vertex") {
        refuse("OpenMesh reads the 3 lines after 'outer loop' as the facet's vertices, but this one reads " +
               quoteTokens(tokens) + "; the file is broken.");
      }
      const auto coordinates = vertexCoordinates();
      if (!coordinates) refuse("a vertex should be 3 finite numbers, but reads " + quoteTokens(tokens) + ".");
      for (const double coordinate : *coordinates) {
        if (tooCloseToZero(coordinate)) refuse(tooCloseToZeroProblem(coordinate));
      }
      ++facetVertices;
      last = "vertex";
      continue;
    }
    const bool opensTriangle =
        lineText.find("outer") != std::string_view::npos || lineText.find("OUTER") != std::string_view::npos;
    if (tokens.empty()) continue;
    last = lowercase(tokens[0]);
    if (opensTriangle) {
      if (last == "solid" || last == "endsolid") {
        refuse("the solid's name holds the word 'outer', which OpenMesh reads as the start of a triangle; rename "
               "the solid.");
      }
      if (last != "outer" || !open || looped) {
        refuse(quoteTokens(tokens) + " holds the word 'outer', which OpenMesh reads as the start of a "
               "triangle, but it is not the 'outer loop' of a facet; the file is broken.");
      }
      looped = true;
      cornersToRead = 3;
    } else if (last == "outer") {
      refuse("OpenMesh reads 'outer loop' only in lower or upper case, not as " + quoteTokens(tokens) + ".");
    } else if (last == "facet") {
      // OpenMesh reads an unclosed facet's vertices into the next one: each facet must end before another starts.
      if (open) refuse("facet " + std::to_string(facets) + " starts before facet " + std::to_string(facets - 1) +
                       " ends with 'endfacet'; the file is broken.");
      open = true;
      looped = false;
      ++facets;
      facetVertices = 0;
    } else if (last == "vertex") {
      refuse("a vertex outside the 3 lines after a facet's 'outer loop' (" + quoteTokens(tokens) +
             "); the file is broken.");
    } else if (last == "endsolid" && open) {
      refuse("the solid ends inside facet " + std::to_string(facets - 1) + ", before its 'endfacet'.");
    } else if (last == "endfacet") {
      if (!open) refuse("'endfacet' without a facet; the file is broken.");
      if (facetVertices != 3) {
        refuse("facet " + std::to_string(facets - 1) + " has " + std::to_string(facetVertices) +
               " vertices, but an STL facet has 3.");
      }
      open = false;
    }
  }
  if (last != "endsolid") {
    throw InputError(name + ": line " + std::to_string(line) + ": the file ends after " + std::to_string(facets) +
                     " facets without 'endsolid'; it is truncated.");
  }
}

}  // namespace arap
