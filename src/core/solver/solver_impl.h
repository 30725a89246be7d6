#pragma once
// The state an ArapSolver keeps between calls (ArapSolver::Impl): its own vertex numbering, weights, the
// factorization of the current constrained set, targets and work buffers; and the local step and right-hand side
// that work on them. Internal to the core: solver.cpp sets it up, local_step.cpp and right_hand_side.cpp are its
// kernels, solve_loop.cpp iterates on it.

#include <Eigen/Sparse>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "arap/solver.h"
#include "elapsed.h"
#include "linear_backend.h"
#include "parallel_threshold.h"
#include "settling_estimate.h"
#include "solver_domain.h"
#include "team_clock.h"
#include "team_size.h"

namespace arap {

struct ArapSolver::Impl {
  // The whole mesh, in the caller's numbering.
  Elements meshElements;         // Its triangles, or its tetrahedra (then the energies are the volume's).
  CompressedRows meshIncidence;  // The elements incident to each vertex.
  std::vector<char> mark;     // #V bytes of scratch for findSolveDomain, all zero between calls.
  std::vector<int> constrainedIds;  // The constrained vertices, sorted ...
  Positions constrainedTargets;     // ... and their targets, aligned.
  std::optional<std::vector<int>> region;  // The latest constraints' region (sorted, each once), if they have one.
  double meshArea = 0;              // The whole rest mesh's area (the smoothed rotations' pull is relative to it).
  std::vector<int> movable;         // The vertices that may move (caller's numbering, sorted), as last placed ...
  bool pinned = false;              // ... with something constrained or a region set ...
  std::vector<std::string> heldWarnings;  // ... and the components it holds for want of a pin, one sentence each.

  // The domain of the current movable set (solver_domain.h): the only vertices and elements the solver works on.
  // Every array below is the domain's, in the solver's own numbering of its vertices: the cells first, then the
  // ring, each part along a Morton curve (spatialOrder), so that a vertex's neighbours are near it in memory. The
  // public interface keeps the caller's numbering, and so do the warnings.
  bool domainValid = false;
  std::vector<int> cells;       // The domain's cells (caller's numbering, sorted): what identifies the domain.
  std::vector<int> external;    // Our vertex k is the caller's external[k].
  std::vector<int> internal;    // #V: the caller's vertex v is our internal[v], or −1 outside the domain.
  Elements orderedElements;     // The domain's elements, in our numbering.

  // Weights (recomputed when the weighting changes).
  // The domain's elements' edge weights (#E by 3 for triangles, cornerWeights; by 6 for tetrahedra,
  // tetrahedronEdgeWeights), edge e of an element being kSimplexEdges[e].
  Eigen::MatrixXd edgeWeights;
  Eigen::SparseMatrix<double> L;      // The domain's Laplacian of the edge weights.
  CompressedRows neighbours;          // Spokes: the neighbours j of each vertex i ...
  std::vector<double> neighbourWeights;  // ... and w_ij, aligned with neighbours.items.
  CompressedRows vertexElements;         // Spokes-and-rims, elements: the elements incident to each vertex.
  long negativeEdges = 0;             // Edges whose weight w_ij is negative.
  // Smoothed rotations: the weight α·A/deg_i with which each cell's rotation is pulled towards each neighbouring
  // cell's (A the mesh's area, deg_i the vertex's valence, every neighbour counted, as CGAL's SRE_ARAP).
  std::vector<double> rotationPull;
  bool flat = false;                  // The rest vertices lie in one plane (to 1e-9 of their diagonal) ...
  Eigen::Vector3d planePoint = Eigen::Vector3d::Zero();   // ... through this point ...
  Eigen::Vector3d planeNormal = Eigen::Vector3d::UnitZ();  // ... normal to this.
  // Set while the mesh is flat and every target lies in its plane: the local step then fits rotations in the plane
  // only (about this normal), as a two-dimensional ARAP does, so that a triangle turned over in the plane is not
  // "fitted" by a half turn out of it.
  std::optional<Eigen::Vector3d> fitInPlane;

  // Topology.
  std::vector<int> component;  // Component id of each vertex of the domain (its elements' graph).
  std::vector<bool> componentHasFaces;
  double diagonal = 0;  // Rest bounding-box diagonal: the unit of the tolerance.

  // The constrained set of the current factorization.
  bool factorValid = false;
  std::vector<int> eliminated;   // Sorted: constrained vertices and vertices of unconstrained components (ours).
  std::vector<int> freeIndex;    // Per domain vertex: row in the free block, or -1.
  std::vector<int> freeVertices;  // The free vertices in row order.
  Eigen::SparseMatrix<double> Lff;  // The free block of L, as factored.
  Eigen::SparseMatrix<double> Lfc;  // Free rows, eliminated columns of L.
  std::unique_ptr<LinearBackend> backend;

  // Per constraint targets.
  Eigen::MatrixX3d eliminatedTargets;  // Rows aligned with `eliminated`.
  Eigen::MatrixX3d rhsConstant;        // Lfc · eliminatedTargets (#free by 3).

  PointRows restRows;     // The domain's rest positions, in our numbering (as every array here).
  PointRows restLaplacian;  // L · restRows: Σ_j w_ij (p_i − p_j) for each vertex i (recomputed with the weights).
  PointRows currentRows;  // The domain's current positions during a solve.

  // Per-iteration work buffers, allocated once per factorization.
  std::vector<Eigen::Matrix3d> rotations;       // Fitted rotations R_i, one per domain vertex.
  std::vector<Eigen::Matrix3d> elementCovariances;  // Per domain element covariances (spokes-and-rims, elements).
  std::vector<double> energyParts;              // The local step's energy, part by part.
  Eigen::MatrixX3d rhs, solution;               // #free by 3.

  // The plain map's contraction, observed over the solves of the current factorization and settings.
  SettlingEstimate settling;
  // The threads of each iteration, chosen from the timings of the iterations of the current factorization and
  // settings, and what it asks before it tries more (solve_loop.cpp's IterationTeams hands it over).
  TeamSize teams;
  MachineIdleCores idleCores;
  // Marked when the domain is (re)placed and after each solve: the cores this process could use until the next
  // solve starts, where TeamSize starts a fresh team (TeamSize::startWithin).
  MachineIdleCores beforeSolve;

  // Our vertices 0 .. cellCount()−1 are the cells; the ring follows.
  int cellCount() const { return static_cast<int>(cells.size()); }
  // The domain's edges: `neighbours` lists each by both its vertices.
  long edgeCount() const { return static_cast<long>(neighbourWeights.size() / 2); }

  // `positions` (#V by 3, the caller's numbering): the domain's rows, in ours.
  PointRows inOurNumbering(const Positions& positions) const;

  // Makes `domain` of the mesh (`rest`, `elements`) the current one: numbering, weights of `weighting`, incident
  // elements, components. Drops the factorization. Cost O(size of the domain) (`internal` aside).
  void buildDomain(const SolveDomain& domain, const Positions& rest, const Elements& elements, Weighting weighting);

  // The weights of `weighting` for the rest positions and elements (our numbering), their Laplacian L, the spokes
  // lists, L·rest and the count of negative weights.
  void computeWeights(const PointRows& rest, const Elements& elements, Weighting weighting);

  // S_i = Σ_j w_ij e_ij e'_ijᵀ of vertex i for the positions `current`.
  Eigen::Matrix3d spokesCovariance(int i, const PointRows& rest, const PointRows& current) const;

  // Vertex i's share Σ_j w_ij |e'_ij − R e_ij|² of the spokes energy of `current` under its rotation R.
  double spokesEnergy(int i, const PointRows& rest, const PointRows& current, const Eigen::Matrix3d& R) const;

  // Σ_k c_k e_k e'_kᵀ over the edges of element f of T, a simplex of `Corners` corners (edge k is
  // kSimplexEdges[k]).
  template <int Corners>
  Eigen::Matrix3d elementCovariance(Eigen::Index f, const Elements& T, const PointRows& rest,
                                    const PointRows& current) const;

  // Element f's share Σ_k c_k Σ_m |e'_k − R_m e_k|² (m its corners among the cells) of the spokes-and-rims energy.
  template <int Corners>
  double elementEnergy(Eigen::Index f, const Elements& T, const PointRows& rest, const PointRows& current,
                       const std::vector<Eigen::Matrix3d>& R) const;

  // The local step for the positions `current`: the rotation R_i that best fits each cell into `R` (one per vertex
  // of the domain, the ring's left as they are; for the elements energy one per element of T), and the ARAP energy of
  // the cells of `current` under those rotations, which is the energy of the shape (the minimum over rotations) but for
  // the constant cells outside the domain, returned. Spokes: in blocks, each gathering its covariances, fitting them at
  // once (fitRotations is faster per rotation on many) and summing its energy while the block's neighbours are still in
  // cache. Spokes-and-rims: per-element covariances, summed per vertex and fitted, then the energy per element.
  // Elements: per-element covariances, each fitted, then the energy per element. Smoothed rotations:
  // smoothRotations, then the energy per cell.
  // The energy is a fixedOrderSum (`energyParts` its scratch): the same bits for any number of threads. Compiled
  // for two instruction sets (ARAP_VECTOR_CLONES, on the definition).
  double localStep(Energy energy, const Elements& T, const PointRows& rest, const PointRows& current,
                   std::vector<Eigen::Matrix3d>& R, std::vector<Eigen::Matrix3d>& elementS,
                   std::vector<double>& energyParts) const;

  // localStep for simplices of `Corners` corners (3 or 4).
  template <int Corners>
  double localStepOf(Energy energy, const Elements& T, const PointRows& rest, const PointRows& current,
                     std::vector<Eigen::Matrix3d>& R, std::vector<Eigen::Matrix3d>& elementS,
                     std::vector<double>& energyParts) const;

  // The smoothed-rotations local step: one Gauss–Seidel sweep over the cells in the caller's vertex order (CGAL's
  // order when its region of interest is the whole mesh), each rotation fitted to its spokes' covariance plus
  // rotationPull_i · Σ_j R_jᵀ over the neighbouring cells j, with their latest rotations in R. Sequential, so the
  // same for any number of threads.
  void smoothRotations(const PointRows& rest, const PointRows& current, std::vector<Eigen::Matrix3d>& R) const;

  // Sets rotationPull for α = `smoothness` (empty when `energy` has no such pull).
  void setRotationPull(Energy energy, double smoothness);

  // With fitInPlane set, makes each of the `count` covariances fit a rotation about that normal: adds ‖S‖·n nᵀ, which
  // leaves tr(R S) unchanged for every such rotation and makes n the largest singular direction, so that the
  // reflection is fixed in the plane.
  void keepInPlane(Eigen::Matrix3d* S, int count) const;

  // b_i for the free vertices, minus the eliminated columns (rhsConstant), into `rhs`. Compiled for two
  // instruction sets (ARAP_VECTOR_CLONES, on the definition).
  void formRightHandSide(Energy energy, const Elements& T, const PointRows& rest);

  // formRightHandSide for simplices of `Corners` corners (3 or 4).
  template <int Corners>
  void formRightHandSideOf(Energy energy, const Elements& T, const PointRows& rest);
};

}  // namespace arap
