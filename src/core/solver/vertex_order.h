#pragma once
// A cache-friendly numbering of a mesh's vertices, for the solver's per-vertex arrays.

#include <vector>

#include "arap/mesh.h"

namespace arap {

// The vertices sorted along a Morton (Z-order) curve through their bounding box: order[k] is the vertex numbered k.
// Vertices near each other in space, and so a vertex and its neighbours, get nearby numbers whatever order the file
// had (a randomly numbered 134K mesh iterated 40% slower than the same mesh in scan order).
std::vector<int> spatialOrder(const Positions& positions);

}  // namespace arap
