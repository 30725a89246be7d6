#pragma once
/// A benchmark case: a mesh and the deformation timed on it, built the same way for our solver and for the peers.

#include <string>

#include "arap/constraints.h"
#include "arap/mesh.h"
#include "arap/solver.h"
#include "arap/solver_options.h"

namespace arap::bench {

/// One mesh, a surface or a volume, with its constraints.
struct BenchCase {
  std::string name;         ///< Short label for tables: "bar-10k", "armadillo_43k", "solid-101k".
  std::string source;       ///< Where the mesh came from: the makeBox call or the file path.
  Positions rest;           ///< #V by 3 rest positions.
  Triangles triangles;      ///< #F by 3 vertex indices of a surface; empty for a volume.
  Tetrahedra tetrahedra;    ///< #T by 4 vertex indices of a volume; empty for a surface.
  Constraints constraints;  ///< One stable set and one rigidly moved handle group.
  double loadMs = 0;        ///< Reading (or generating) the mesh and converting it to matrices.

  /// Whether the case is a volume of tetrahedra (then `triangles` is empty).
  bool isVolume() const { return tetrahedra.rows() > 0; }
};

/// Builds a case from `spec`:
/// - `bar:CELLS`: the closed box [0,1] × [0,5] × [0,1] of makeBox with CELLS × 5·CELLS × CELLS cells
///   (22·CELLS² + 2 vertices: 22 → 10,650, 48 → 50,690, 96 → 202,754, 213 → 998,120); the bottom cap (y = 0) is
///   fixed and the top cap (y = 5) is turned 45° about the bar's axis and shifted by 1.5 along x.
/// - `solid:CELLS`: the solid box [0,1] × [0,5] × [0,1] of makeTetrahedralBox with CELLS × 5·CELLS × CELLS cubes
///   (six tetrahedra each: 30·CELLS³ tetrahedra, (CELLS + 1)(5·CELLS + 1)(CELLS + 1) vertices; 15 → 101,250
///   tetrahedra, 19,456 vertices), a volume, constrained as `bar:CELLS` is;
/// - `bar:CELLS:region` and `bar:CELLS:fixed-outside`: that bar with only its top 5 % (y >= 4.75) free to move, as
///   a region of interest or with every vertex below it fixed (the same problem), the top cap moved as above;
/// - a scene file (`*.json`, readScene): its mesh and constraints (src/bench/scenes holds the hard cases);
/// - a deformation-survey selection (`*.sel`): the mesh of the same name with `.off`, and the `.def` beside it;
/// - a mesh path (read with readMesh): the lowest 10 % of the vertices along the longest bounding-box axis are fixed
///   and the highest 10 % are turned 30° about the next axis (about their centroid) and shifted by 15 % of the
///   longest extent along the third axis.
/// Throws InputError for a malformed spec or an unreadable mesh.
BenchCase loadBenchCase(const std::string& spec);

/// A solver over the case's rest positions and its triangles, or its tetrahedra for a volume, with `options`
/// (constraints not yet set). Throws InputError when `options` do not suit the mesh (ArapSolver's constructors).
ArapSolver solverOf(const BenchCase& benchCase, SolverOptions options);

/// As solverOf, but moves the case's mesh into the solver instead of copying it (so that a timed construction
/// holds no copy): `rest`, `triangles` and `tetrahedra` are left empty, the rest of the case as it was.
ArapSolver moveIntoSolver(BenchCase& benchCase, SolverOptions options);

/// Throws InputError, naming the case and `command`, when the case is a volume: for the subcommands that work on
/// surfaces only (`what` says what they do with one, e.g. "times surface files (OFF, OBJ, PLY)").
void requireSurface(const BenchCase& benchCase, const std::string& command, const std::string& what);

}  // namespace arap::bench
