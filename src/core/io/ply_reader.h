#pragma once
/// The project's own PLY parser, ASCII and binary of both byte orders: every element and property is read with its
/// type and kept, so that the file can be written back as it was with only the positions (and normals) changed.
/// OpenMesh 9.0's reader keeps neither the property types nor custom properties nor the polygons in order, and loops
/// for ever on some broken headers.

#include <filesystem>

#include "mesh_builder.h"

namespace arap {

/// Parses the PLY file at `path` into a polygon soup and a document: `x y z` of the vertex element (any numeric
/// type), its `nx ny nz`, `red green blue [alpha]` (integers as 0–255, floats as [0, 1]) and `u v` (or `s t`,
/// `texture_u texture_v`), the face element's `vertex_indices` (or `vertex_index`) list, its colour and MeshLab's
/// `texcoord` list; every other element and property is carried through unread. Throws InputError naming the file,
/// the line (ASCII) or the element, and the problem: a header that is not PLY's (an unknown keyword, a bad format,
/// element or property line, no end_header, no vertex or face element, no x, y or z), a body shorter or longer than
/// the header declares, a value that is not a finite number (or a whole one, for integer properties), or a face
/// index outside the vertices.
PolygonSoup parsePly(const std::filesystem::path& path);

}  // namespace arap
