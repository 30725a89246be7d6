#pragma once
// What a reader keeps of a file beyond the document's data, so that the writer of the same format gives the file
// back as it was: the statements in their order, the text the project does not interpret, verbatim. Internal to the
// core's readers and writers (MeshDocument::layout).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "arap/mesh_document.h"
#include "material_library.h"
#include "ply_format.h"

namespace arap {

// A run of the layout's text: text.substr(begin, size).
struct TextSpan {
  std::size_t begin = 0;
  std::size_t size = 0;
};

// One OBJ statement, in file order.
struct ObjStatement {
  enum class Kind : std::uint8_t {
    Vertex,           // `v`: the document's vertex `index`, then `text` (w or a colour, possibly empty).
    Normal,           // `vn`: the document's normals row `index`, which applyDeformation turns.
    MaterialLibrary,  // `mtllib`: materialLibraries[index .. index + count); the output names its own at the first.
    Verbatim,         // Anything else (`vt`, `f`, `g`, `usemtl` …): `text`, the statement without its comment.
  };
  Kind kind = Kind::Verbatim;
  int index = 0;
  int count = 0;
  TextSpan text;
};

struct ObjLayout {
  std::vector<ObjStatement> statements;
  // Each of the document's materialLibraries as read (its text; its materials are the document's), in order.
  std::vector<MaterialLibrary> libraries;
};

// An OFF file's header and the values after each vertex's position and each face's indices.
struct OffLayout {
  std::string keyword;    // "OFF", "COFF", "NOFF", "STOFF", "CNOFF" … as written.
  bool normals = false;   // N: each vertex line holds its normal after its position (turned by applyDeformation).
  std::string edgeCount;  // The header's third count as written, or empty when it had two.
  std::vector<TextSpan> vertexTails;  // #V: the tokens after the position (and normal), or empty when none has any.
  std::vector<TextSpan> faceTails;    // #F: the tokens after the indices (a colour), or empty when none has any.
};

// Where a value the document changes sits in a PLY body: the bytes of its token (ASCII) or of its binary value.
struct PlyField {
  std::size_t offset = 0;
  std::uint32_t size = 0;
  PlyType type = PlyType::Float64;
};

// A PLY file is written back as its own bytes with these fields replaced: the header and every other element and
// property stay as they were, whatever their types.
struct PlyLayout {
  PlyEncoding encoding = PlyEncoding::Ascii;
  std::size_t bodyStart = 0;               // The header is text[0, bodyStart).
  std::vector<PlyField> positionFields;    // x, y, z of each vertex (3 per vertex).
  std::vector<PlyField> normalFields;      // nx, ny, nz of each vertex, or empty (turned by applyDeformation).
  std::vector<PlyField> faceNormalFields;  // nx, ny, nz of each face, or empty (recomputed).
  std::vector<std::string> textureFiles;   // The names of the header's `comment TextureFile` lines, in order.
};

// An STL file's own parts: binary or ASCII, its header (80 bytes) or solid name, and each facet's attribute bytes.
// The facets are written back in their order with their normals recomputed.
struct StlLayout {
  bool binary = true;
  std::string header;                     // Binary: the 80 header bytes. ASCII: the name after `solid`, or empty.
  std::vector<std::uint16_t> attributes;  // Binary: the attribute word of each facet (often 0), or empty.
};

struct FileLayout {
  std::string text;  // The file's text, which the spans point into (empty for STL, which needs none).
  std::variant<ObjLayout, OffLayout, PlyLayout, StlLayout> details;

  std::string_view view(TextSpan span) const { return std::string_view(text).substr(span.begin, span.size); }
  // The span from the start of `first` to the end of `last`, two views into `text`.
  TextSpan spanOf(std::string_view first, std::string_view last) const {
    return {static_cast<std::size_t>(first.data() - text.data()),
            static_cast<std::size_t>(last.data() + last.size() - first.data())};
  }
};

// A layout of the given kind holding the whole text of the file at `path` (readWholeFile; throws InputError).
std::shared_ptr<FileLayout> readLayout(const std::filesystem::path& path, decltype(FileLayout::details) details);

}  // namespace arap
