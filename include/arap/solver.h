#pragma once
/// The As-Rigid-As-Possible surface deformation solver (Sorkine & Alexa 2007, "As-Rigid-As-Possible Surface
/// Modeling"), as a stateful object that keeps its factorization: weights are computed once per mesh, the global
/// matrix is factored once per constrained vertex set, and each iteration only fits rotations, forms the
/// right-hand side and back-substitutes. It is not thread-safe: one thread at a time may call it (the viewer owns
/// one on its solver thread).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "arap/constraints.h"
#include "arap/mesh.h"
#include "arap/mesh_document.h"
#include "arap/solver_options.h"

namespace arap {

/// What one local/global iteration did.
struct IterationStats {
  /// ARAP energy of the new positions with this iteration's rotations, summed over the cells that have a free
  /// vertex (a cell whose vertices are all constrained or outside the region cannot change and is left out).
  double energy = 0;
  double maxStep = 0;   ///< Largest distance a vertex moved in this iteration.
  /// Estimated distance from this iterate to the settled shape (infinite while it cannot be estimated).
  double settledDistance = 0;
  double contraction = 0;  ///< Estimated contraction rate of the plain local/global map near the settled shape.
  bool plainStep = true;  ///< This iteration took the plain local/global step (not an accelerated one).
  /// Times the accelerated step was halved because the energy did not fall enough (L-BFGS), or refused (Anderson).
  int backtracks = 0;
  double localMs = 0;   ///< Time gathering the covariances (with the energy) and fitting rotations.
  double rhsMs = 0;     ///< Time forming the right-hand side.
  double globalMs = 0;  ///< Time back-substituting.
  /// Threads the iteration ran on: the solver times its iterations and uses fewer threads than OpenMP allows when
  /// that is faster (other work on the machine); the result does not depend on it.
  int threads = 1;
};

/// The outcome of solve(): running out of iterations is a result, not an error.
struct SolveReport {
  int iterations = 0;                        ///< Iterations run.
  bool converged = false;                    ///< Within tolerance of the settled shape (or nothing was free).
  double settledDistance = 0;                ///< The last iteration's estimated distance to the settled shape.
  std::vector<IterationStats> perIteration;  ///< One entry per iteration.
  double solveMs = 0;                        ///< Wall time of all iterations together.
};

/// A report's IterationStats as columns, one entry per iteration: what reports, tables and bindings write out.
struct IterationSeries {
  std::vector<double> energy, maxStep, settledDistance, contraction;  ///< As IterationStats has them.
  std::vector<bool> plainStep;                                        ///< As IterationStats::plainStep.
  std::vector<int> threads, backtracks;                               ///< As IterationStats has them.
  std::vector<double> localMs, rhsMs, globalMs;                       ///< The phases' times.
};

/// The columns of `report.perIteration`.
IterationSeries seriesOf(const SolveReport& report);

/// Wall-clock cost of the precomputation.
struct PrecomputeTimings {
  double weightsMs = 0;    ///< The latest domain: its numbering, cotangent weights and Laplacian assembly.
  double factorMs = 0;     ///< The latest factorization (ordering included).
  int factorizations = 0;  ///< How many times the free block has been factored.
  // The latest factorization by phase (zeros for a backend that does not tell them apart):
  double analyzeMs = 0;       ///< The fill-reducing ordering and symbolic analysis.
  double numericMs = 0;       ///< The numerical factorization.
  double factorSetupMs = 0;   ///< Preparing the factor for the solves.
  std::string ordering;       ///< The ordering the backend chose ("AMD", "METIS"); empty when not known.
  double factorEntries = 0;   ///< Entries of the factor (its memory: 8 bytes each).
};

/// Called after each iteration with its number (from 1), its statistics and the current positions (#V by 3);
/// return false to stop the solve early (the viewer does when the user moves a handle again).
using IterationCallback = std::function<bool(int iteration, const IterationStats& stats, const Positions& positions)>;

/// Called with a short description of each stage of long work ("computing weights", "factoring 12345 unknowns").
using ProgressCallback = std::function<void(const std::string& stage)>;

/// ARAP deformation of one triangle mesh, or of one tetrahedral mesh (a volume).
class ArapSolver {
 public:
  /// Takes the mesh given by `rest` (#V by 3) and `triangles` (#F by 3 indices into `rest`). Throws InputError for
  /// an index out of range or a position that is not finite. Cost: O(#F) for the triangles around each vertex; the
  /// weights come with the constraints, for the part of the mesh they leave movable.
  ArapSolver(Positions rest, Triangles triangles, SolverOptions options = {}, ProgressCallback progress = {});

  /// Takes the volume given by `rest` (#V by 3) and `tetrahedra` (#T by 4 indices into `rest`), as the surface
  /// constructor does a surface: a cell is then a vertex's tetrahedra (spokes, spokes-and-rims) or one tetrahedron
  /// (elements), with the volume's cotangent weights (tetrahedronEdgeWeights), as libigl's ARAP on tetrahedra.
  /// Throws InputError, as above, and for the smoothed-rotations energy, which is a surface's.
  ArapSolver(Positions rest, Tetrahedra tetrahedra, SolverOptions options = {}, ProgressCallback progress = {});
  ~ArapSolver();
  ArapSolver(ArapSolver&&) noexcept;
  ArapSolver& operator=(ArapSolver&&) noexcept;

  /// Changes the settings; recomputes weights and refactors (at the next setConstraints or solve) only when the
  /// weights, energy or backend changed.
  void setOptions(const SolverOptions& options);
  const SolverOptions& options() const { return options_; }

  /// Sets the constraints (validated; throws InputError naming `source`). The solver works on the domain of the
  /// vertices that may move (those of the region, or every vertex, not constrained): their cells and the cells of
  /// their neighbours, with those cells' triangles; its weights are computed when that domain changes, and nothing
  /// outside it is read again. When the vertex set the global step eliminates differs from the previous one the
  /// free block is refactored (throws NumericalError if that fails); otherwise only the targets change. The
  /// constrained vertices of the current positions are moved to their targets; vertices outside the region stay
  /// exactly where they are. A connected component with no constrained vertex is held rigidly where it is, and a
  /// warning says so. Cost: O(#V) to list the movable vertices, then O(size of the domain).
  void setConstraints(const Constraints& constraints, const std::string& source = "the constraints");

  /// Runs local/global iterations from the current positions until converged or at the iteration cap.
  /// Cost per iteration: O(#V) for rotations and right-hand side plus one back-substitution of 3 columns.
  SolveReport solve(const IterationCallback& onIteration = {});

  /// Current positions (#V by 3): the rest pose, then the result of the latest solve.
  const Positions& positions() const { return positions_; }

  /// Replaces the current positions (#V by 3), e.g. to warm-start from a previous result; constrained vertices are
  /// placed at their targets, and the vertices held in place (outside the region, or in a component without a
  /// constraint) are held where these positions put them. Throws std::invalid_argument on a shape mismatch.
  void setPositions(const Positions& positions);

  /// Returns to the rest pose (constrained vertices at their targets).
  void resetToRest();

  /// Makes `rest` (#V by 3) the rest pose, the current positions staying as they are: the weights are those of the
  /// new rest pose from the next setConstraints on, and until then solve() holds the shape. Throws
  /// std::invalid_argument on a shape mismatch and InputError for a position that is not finite.
  void setRestPositions(Positions rest);

  /// Bakes the current shape: makes it the rest pose (setRestPositions(positions())), so that edits can be chained
  /// (CGAL calls it overwriting the original positions). Give the next edit's constraints, relative to this pose,
  /// with setConstraints. Cost: O(#V); the weights follow with the next setConstraints.
  void bake();

  /// The rest positions (#V by 3) and triangles (#F by 3; none for a volume) or tetrahedra (#T by 4; none for a
  /// surface) the solver was built from.
  const Positions& restPositions() const { return rest_; }
  const Triangles& triangles() const { return triangles_; }
  const Tetrahedra& tetrahedra() const { return tetrahedra_; }
  /// Whether the solver deforms a volume (was built from tetrahedra).
  bool isVolume() const { return tetrahedra_.rows() > 0; }

  /// The ARAP energy of `positions` (#V by 3) with the rotations fitted to them (the minimum over rotations), over
  /// every cell of the mesh. Cost: the whole mesh's weights and one local step, O(#F) (for the smoothed rotations,
  /// which depend on one another, local steps until the energy stops falling, at most 200).
  double energy(const Positions& positions) const;

  /// The rotation R_i fitted to each vertex's cell for `positions` (#V by 3): the local step's, which turns the
  /// vertex's rest edges onto the deformed ones, so that a normal n stored with the rest pose follows as R_i·n
  /// (for the elements energy, whose rotations are the triangles', the one fitted to the edges of its triangles;
  /// for the smoothed rotations, those energy() settles on).
  /// #V rotations in the caller's numbering. Cost: the whole mesh's weights and one local step, O(#F).
  std::vector<Eigen::Matrix3d> fittedRotations(const Positions& positions) const;

  /// Warnings from the latest setConstraints: unconstrained components held in place, and negative weights under
  /// the spokes energy (which can make the shape drift).
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// Cost of weights and factorization so far.
  const PrecomputeTimings& precomputeTimings() const { return timings_; }

  /// Number of vertices the global step solves for (not constrained, not held in place).
  int freeVertexCount() const;

  /// Number of vertices the solve works on (its domain: the cells of the movable vertices and of their neighbours,
  /// with their triangles' corners); the other vertices of the mesh cost nothing per iteration.
  int domainVertexCount() const;

 /// The solver's state (internal to the core; opaque here).
  struct Impl;

 private:
  /// The constructors' common part: checks the options and positions, and indexes the elements.
  void initialize();
  /// Splits the Laplacian for the current eliminated set and factors its free block.
  void refactor();
  /// Makes `movable` (sorted) the vertices that may move: the domain (its weights when it changed), the components
  /// held for want of a pin (warned about when `pinned`: something is constrained or a region is set), the
  /// eliminated set, and the factorization when that set changed.
  void placeMovable(const std::vector<int>& movable, bool pinned);
  /// Puts the constrained vertices of the current positions at their targets, and holds the domain's other
  /// eliminated vertices where the current positions have them.
  void holdEliminated();

  SolverOptions options_;
  ProgressCallback progress_;
  Positions rest_;
  Triangles triangles_;
  Tetrahedra tetrahedra_;
  Positions positions_;
  std::vector<std::string> warnings_;
  PrecomputeTimings timings_;
  std::unique_ptr<Impl> impl_;
};

/// The rotations ArapSolver::fittedRotations gives for `deformed` (#V by 3), without a solver at hand: computes the
/// weights of `rest` and `triangles` under `options` first. Cost: O(#F).
std::vector<Eigen::Matrix3d> fitVertexRotations(const Positions& rest, const Triangles& triangles,
                                                const Positions& deformed, const SolverOptions& options);

/// `document` (read with rest positions document.positions) with its vertices at `deformed` (#V by 3) and its
/// stored normals, if it has any, turned by the rotations fitted under `options` (fitVertexRotations; not computed
/// when it stores none): the file `arap deform`, the viewer and the Python module write. Throws
/// std::invalid_argument when `deformed` does not have #V rows.
MeshDocument deformedDocument(const MeshDocument& document, const Positions& deformed, const SolverOptions& options);

/// Replays earlier edits on `solver`: for each of `stages` in order, setConstraints (naming `source` and the stage,
/// "scene.json: baked[0]"), solve() and bake(). The solver is left at the last baked rest pose, unconstrained.
/// Returns the rest pose each stage left, in order. Throws InputError for invalid constraints and NumericalError on
/// failure.
std::vector<Positions> bakeStages(ArapSolver& solver, const std::vector<Constraints>& stages,
                                  const std::string& source);

/// One call: deforms `rest` (#V by 3, triangles #F by 3) under `constraints` and returns the report; `result`
/// receives the deformed positions. Throws InputError for invalid constraints and NumericalError on failure.
SolveReport deform(const Positions& rest, const Triangles& triangles, const Constraints& constraints,
                   const SolverOptions& options, Positions& result);

}  // namespace arap
