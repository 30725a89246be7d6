#pragma once
/// The project's own OFF parser (OpenMesh's accepts broken files silently; see mesh_io.cpp).

#include <filesystem>

#include "mesh_builder.h"

namespace arap {

/// Parses the OFF file at `path` into a polygon soup (polygons fan-split, indices checked against the vertex count).
/// Accepts `#` comments, blank lines, CRLF, counts on the OFF line or the next one, and the ST/C/N prefixes (extra
/// per-vertex values ignored). Throws InputError naming the file, the 1-based line and the problem for anything else:
/// OFF BINARY, 4OFF, nOFF, counts that do not match the content, bad numbers, bad faces or indices out of range.
PolygonSoup parseOff(const std::filesystem::path& path);

}  // namespace arap
