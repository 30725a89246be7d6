#pragma once
/// The project's own Wavefront OBJ parser: geometry, texture coordinates, normals, groups and materials, with the
/// statements kept in their order so that the file can be written back as it was.

#include <filesystem>

#include "mesh_builder.h"

namespace arap {

/// Parses the OBJ file at `path` into a polygon soup and a document: `v x y z [w]` points (with the `v x y z r g b`
/// colour extension), `vt`, `vn`, `f` faces in the forms `a`, `a/b`, `a/b/c` and `a//c` with negative indices
/// counted back from the last element so far, `g`, `o`, `s`, `usemtl` and `mtllib` (whose libraries are read:
/// materialLibrary). Other statements (`vp`, `l`, free-form geometry …) are kept verbatim. Throws InputError naming
/// the file, the 1-based line and the problem (a bad number, a bad or out-of-range index, a face with fewer than 3
/// vertices or a repeated one, or a line that is not an OBJ statement).
PolygonSoup parseObj(const std::filesystem::path& path);

}  // namespace arap
