#pragma once
// The part of a mesh a solve works on. A vertex that cannot move changes nothing unless it is a neighbour of one
// that can: the solve needs the cells (rotations, energy) of the movable vertices and of their neighbours, and the
// positions and weights of those cells' elements (triangles or tetrahedra), never the rest of the mesh. A region of
// interest, or a mesh whose constraints leave only a small part free, then costs what that part costs.

#include <vector>

#include "arap/mesh.h"

namespace arap {

// Compressed rows: the items of row r are items[offsets[r] .. offsets[r+1]).
struct CompressedRows {
  std::vector<int> offsets;
  std::vector<int> items;
};

// The simplices the solver works on: #E by 3 for triangles, by 4 for tetrahedra (the columns their corners).
using Elements = Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic>;

// The elements incident to each vertex of a mesh of `vertexCount` vertices. Cost O(#E).
CompressedRows incidentElements(const Elements& elements, int vertexCount);

// The vertices and elements a solve of the movable vertices touches, in the mesh's numbering.
struct SolveDomain {
  // The cell vertices (the movable ones and their neighbours), sorted: their rotations are fitted and their
  // cells' energy counted.
  std::vector<int> cells;
  // The other corners of the cells' elements (never movable): their positions enter the cells, nothing else.
  std::vector<int> ring;
  // Every element with a corner among the cells, sorted: each cell is whole, and each cell's weights are the whole
  // mesh's.
  std::vector<int> elements;
};

// The domain of the `movable` vertices (sorted, each once) of the mesh given by `elements` and its
// `vertexElements` (incidentElements). `mark` is a scratch array of one byte per mesh vertex, all zero, and left
// so. Cost: O(size of the domain), whatever the size of the mesh.
SolveDomain findSolveDomain(const std::vector<int>& movable, const Elements& elements,
                            const CompressedRows& vertexElements, std::vector<char>& mark);

}  // namespace arap
