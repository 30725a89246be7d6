#pragma once
/// The project's own Wavefront OBJ parser: geometry only (v and f), everything else ignored.

#include <filesystem>

#include "mesh_builder.h"

namespace arap {

/// Parses the OBJ file at `path` into a polygon soup: `v x y z [w]` points and `f` faces in the forms `a`, `a/b`,
/// `a/b/c` and `a//c`, with negative indices counted back from the last vertex so far; polygons are fan-split. Lines
/// `vt vn vp o g s mtllib usemtl l`, the free-form statements and comments are ignored. Throws InputError naming the
/// file, the 1-based line and the problem (a bad number, a bad or out-of-range index, a face with fewer than 3
/// vertices or a repeated one, or a line that is not an OBJ statement).
PolygonSoup parseObj(const std::filesystem::path& path);

}  // namespace arap
