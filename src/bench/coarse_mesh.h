#pragma once
/// A simplified copy of a case's mesh and constraints, and the way back: the coarse level of a coarse-to-fine solve.

#include <Eigen/Core>
#include <vector>

#include "arap/constraints.h"
#include "arap/mesh.h"
#include "arap/solver.h"

namespace arap::bench {

/// A decimated mesh that keeps a subset of the fine mesh's vertices where they were.
struct CoarseMesh {
  Positions rest;            ///< The kept vertices' rest positions.
  Triangles triangles;       ///< In the coarse numbering.
  std::vector<int> kept;     ///< Coarse vertex → fine vertex.
  std::vector<int> nearest;  ///< Fine vertex → the coarse vertex nearest along the fine mesh's edges.
  /// The fine constraints on the kept vertices; each handle turns about its fine centroid.
  Constraints constraints;
};

/// Collapses edges of (rest, triangles) by quadric error until about `target` vertices remain, never merging a
/// constrained vertex into one outside its stable set or handle group.
CoarseMesh decimate(const Positions& rest, const Triangles& triangles, const Constraints& constraints, int target);

/// The coarse solver's shape carried to the fine mesh: each fine vertex moves rigidly with its nearest kept vertex,
/// turned by that vertex's fitted rotation.
Positions prolong(const Positions& fineRest, const CoarseMesh& coarse, const ArapSolver& coarseSolver);

}  // namespace arap::bench
