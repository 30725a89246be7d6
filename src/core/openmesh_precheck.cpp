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

std::string lowercase(std::string_view word) {
  std::string lower(word);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}


}  // namespace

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
  bool open = false;  // Inside a facet, between 'facet' and 'endfacet'.
  std::string last = "solid";
  std::size_t at = 0;
  int line = 0;
  while (at < text.size()) {
    ++line;
    const std::vector<std::string_view> tokens = nextLineWords(text, at);
    if (tokens.empty()) continue;
    last = lowercase(tokens[0]);
    const auto refuse = [&](const std::string& problem) {
      throw InputError(name + ": line " + std::to_string(line) + ": " + problem);
    };
    if (last == "facet") {
      // OpenMesh reads an unclosed facet's vertices into the next one: each facet must end before another starts.
      if (open) refuse("facet " + std::to_string(facets) + " starts before facet " + std::to_string(facets - 1) +
                       " ends with 'endfacet'; the file is broken.");
      open = true;
      ++facets;
      facetVertices = 0;
    } else if (last == "vertex" && !open) {
      refuse("a vertex outside any facet (" + quoteTokens(tokens) + "); the file is broken.");
    } else if (last == "endsolid" && open) {
      refuse("the solid ends inside facet " + std::to_string(facets - 1) + ", before its 'endfacet'.");
    } else if (last == "vertex") {
      ++facetVertices;
      const bool finite = tokens.size() == 4 && std::all_of(tokens.begin() + 1, tokens.end(), [](std::string_view t) {
                            return parseFiniteDouble(t).has_value();
                          });
      if (!finite) {
        throw InputError(name + ": line " + std::to_string(line) + ": a vertex should be 3 finite numbers, but reads " +
                         quoteTokens(tokens) + ".");
      }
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
