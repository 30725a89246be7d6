#pragma once
/// Filling a closed surface with tetrahedra, so that it can be deformed as a solid: TetGen (Hang Si's mesher, the
/// `tetgen` program of Debian's tetgen package) run as a separate program, since its licence (AGPL) does not allow
/// linking it into this MIT-licensed library. Its boundary-preserving mode keeps the surface's triangles and
/// vertices as they are and adds vertices inside only, so the surface's file can be written back with its
/// attributes after the solve.

#include <string>

#include "arap/mesh.h"

namespace arap {

/// A closed surface filled with tetrahedra: the surface's vertices first, in their order and exactly as given, then
/// the vertices added inside.
struct FilledSurface {
  Positions positions;      ///< #V + #I by 3: the surface's #V vertices, then #I inside.
  Tetrahedra tetrahedra;    ///< #T by 4, positively oriented; their boundary is the surface's triangles.
  int surfaceVertices = 0;  ///< #V.
  double fillMs = 0;        ///< Wall time of the mesher.
};

/// Fills the closed surface `positions` (#V by 3), `triangles` (#F by 3, outward) with tetrahedra by running
/// `tetgen -pYq` (the program named by the environment variable ARAP_TETGEN, else `tetgen` on the PATH) in a
/// temporary folder. `name` (the surface's file, for messages) names what failed. Throws InputError, in a sentence
/// naming the remedy, when the surface has a boundary edge (it must be closed), when tetgen is not installed
/// ("sudo apt-get install tetgen"), or when it fails (a self-intersecting surface: its own message is quoted).
FilledSurface fillWithTetrahedra(const Positions& positions, const Triangles& triangles, const std::string& name);

}  // namespace arap
