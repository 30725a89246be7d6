#include "obj_reader.h"

#include <algorithm>
#include <cctype>
#include <limits>

#include "arap/errors.h"
#include "text_file.h"

namespace arap {
namespace {

/// Statements that carry no geometry the deformation needs; they are skipped without a word. Free-form geometry
/// statements (curves, surfaces) are skipped too, since only the polygonal part of a file is read.
bool isIgnoredStatement(std::string_view keyword) {
  static const std::string_view kIgnored[] = {
      // attributes, grouping and materials
      "vt", "vn", "vp", "o", "g", "s", "mg", "mtllib", "usemtl", "maplib", "usemap", "lod", "bevel", "c_interp",
      "d_interp", "shadow_obj", "trace_obj",
      // elements other than faces
      "l", "p",
      // free-form geometry
      "cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con"};
  return std::find(std::begin(kIgnored), std::end(kIgnored), keyword) != std::end(kIgnored);
}

}  // namespace

PolygonSoup parseObj(const std::filesystem::path& path) {
  const std::string name = path.string();
  const std::string text = readWholeFile(path);
  const auto fail = [&](int line, const std::string& problem) -> void {
    throw InputError(name + ": line " + std::to_string(line) + ": " + problem);
  };

  PolygonSoup soup;
  soup.fileName = name;
  soup.indexBase = 1;
  // Indices are resolved after the whole file is read, so that the message can give the final vertex count; a
  // negative index is resolved at once against the vertices defined so far, as the format says.
  struct RawFace {
    int line;
    std::vector<std::int64_t> indices;  // 0-based when resolved from a negative index, else 1-based as written
    std::vector<bool> relative;
  };
  std::vector<RawFace> faces;

  for (const TextLine& line : tokenizedLines(text)) {
    const std::string_view keyword = line.tokens[0];
    if (keyword == "v") {
      if (line.tokens.size() < 4 || line.tokens.size() > 8) {
        fail(line.number, "a vertex should be 'v x y z' (optionally followed by w or a colour), but the line reads " +
                              quoteTokens(line.tokens) + ".");
      }
      TriMesh::Point point;
      for (int k = 0; k < 3; ++k) {
        const auto value = parseFiniteDouble(line.tokens[k + 1]);
        if (!value) {
          fail(line.number, "vertex " + std::to_string(soup.points.size() + 1) + " has the coordinate '" +
                                std::string(line.tokens[k + 1]) + "', which is not a finite number.");
        }
        point[k] = *value;
      }
      soup.points.push_back(point);
      soup.pointLines.push_back(line.number);
    } else if (keyword == "f") {
      if (line.tokens.size() < 4) {
        fail(line.number, "face " + std::to_string(faces.size() + 1) + " has " +
                              counted(static_cast<std::int64_t>(line.tokens.size()) - 1, "vertex", "vertices") +
                              ", but a face needs at least 3.");
      }
      RawFace face{line.number, {}, {}};
      for (std::size_t k = 1; k < line.tokens.size(); ++k) {
        const std::string_view corner = line.tokens[k];
        const std::string_view vertexPart = corner.substr(0, corner.find('/'));
        auto index = parseInteger(vertexPart);
        // The texture and normal parts, when present, must be numbers too, or the line is not what it claims.
        bool wellFormed = index.has_value();
        std::size_t slash = corner.find('/');
        int parts = 1;
        while (wellFormed && slash != std::string_view::npos) {
          const std::size_t nextSlash = corner.find('/', slash + 1);
          const std::string_view part = corner.substr(slash + 1, nextSlash == std::string_view::npos
                                                                      ? std::string_view::npos
                                                                      : nextSlash - slash - 1);
          ++parts;
          // Only the texture part may be empty (a//c).
          wellFormed = parts <= 3 && (parseInteger(part).has_value() || (part.empty() && parts == 2 &&
                                                                        nextSlash != std::string_view::npos));
          slash = nextSlash;
        }
        if (!wellFormed) {
          fail(line.number, "face " + std::to_string(faces.size() + 1) + " has the vertex '" + std::string(corner) +
                                "', which is not of the form a, a/b, a/b/c or a//c with whole numbers.");
        }
        if (*index == 0) {
          fail(line.number, "face " + std::to_string(faces.size() + 1) +
                                " refers to vertex 0, but OBJ indices start at 1 (or count back from -1).");
        }
        const bool relative = *index < 0;
        if (relative) {
          const auto defined = static_cast<std::int64_t>(soup.points.size());
          // Compared as index < -defined: negating the index itself overflows for INT64_MIN.
          if (*index < -defined) {
            fail(line.number, "face " + std::to_string(faces.size() + 1) + " refers to vertex " +
                                  std::to_string(*index) + " (counting back), but only " + std::to_string(defined) +
                                  " vertices are defined before this line.");
          }
          index = defined + *index;
        }
        face.indices.push_back(*index);
        face.relative.push_back(relative);
      }
      faces.push_back(std::move(face));
    } else if (isIgnoredStatement(keyword)) {
      continue;
    } else {
      fail(line.number, "this is not an OBJ statement: " + quoteTokens(line.tokens) +
                            " (expected v, f or one of vt, vn, vp, o, g, s, mtllib, usemtl, l).");
    }
  }

  const auto vertexCount = static_cast<std::int64_t>(soup.points.size());
  soup.faceLines.reserve(faces.size());
  std::vector<int> polygon;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const RawFace& face = faces[f];
    const std::string faceName = "face " + std::to_string(f + 1);
    polygon.clear();
    for (std::size_t k = 0; k < face.indices.size(); ++k) {
      std::int64_t index = face.indices[k];
      if (!face.relative[k]) {
        if (index > vertexCount) {
          fail(face.line, faceName + " refers to vertex " + std::to_string(index) + ", but the file defines " +
                              std::to_string(vertexCount) + " vertices.");
        }
        --index;
      }
      const int vertex = static_cast<int>(index);
      if (std::find(polygon.begin(), polygon.end(), vertex) != polygon.end()) {
        fail(face.line, faceName + " uses vertex " + std::to_string(vertex + 1) + " more than once.");
      }
      polygon.push_back(vertex);
    }
    soup.faceLines.push_back(face.line);
    appendFan(soup, polygon, static_cast<int>(f));
  }
  return soup;
}

}  // namespace arap
