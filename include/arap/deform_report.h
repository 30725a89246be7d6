#pragma once
/// The report of one deformation: what `arap deform --report` writes and what Python's Solver.solve() returns, built
/// by one function (deformReport) from the solver, its solve and what the caller knows, and written as JSON by one
/// function (toJson), so that the two front ends cannot disagree. Distances to the settled shape are fractions of
/// the bounding-box diagonal of the rest pose; other lengths are in the mesh's units; times are in milliseconds.

#include <optional>
#include <string>
#include <vector>

#include "arap/solver.h"
#include "arap/solver_options.h"

namespace arap {

/// What the solver does not know and the caller may: each is written as null when not given.
struct DeformReportInputs {
  std::optional<std::string> input;   ///< The mesh file read.
  std::optional<std::string> output;  ///< The mesh file written.
  std::optional<double> loadMs;       ///< Wall time reading the mesh file.
  std::optional<int> faces;           ///< Polygons in the mesh file (before they were split into triangles).
  std::optional<int> regionVertices;  ///< Vertices of the constraints' region, when they have one.
  std::vector<std::string> warnings;  ///< Every warning the caller gave while reading, solving and writing.
};

/// One deformation's report. Each field is the report key written beside it (JSON keys in parentheses where they
/// differ); the per-iteration series have one entry per iteration.
struct DeformReport {
  std::optional<std::string> input;   ///< "input": the mesh file read, or null.
  std::optional<std::string> output;  ///< "output": the mesh file written, or null.
  int vertices = 0;                   ///< "vertices": of the mesh.
  std::optional<int> faces;           ///< "faces": polygons of the mesh file, or null.
  int triangles = 0;                  ///< "triangles": of the mesh the solver works on (0 for a volume).
  int tetrahedra = 0;                 ///< "tetrahedra": of the volume the solver works on (0 for a surface).
  int iterations = 0;                 ///< "iterations": run by the solve.
  bool converged = false;             ///< "converged": within tolerance of the settled shape.
  double diagonal = 0;                ///< "diagonal": of the rest pose's bounding box, in the mesh's units.
  /// "settled_distance": the last iterate's estimated distance to the settled shape, a fraction of the diagonal;
  /// null while the solver has no estimate.
  std::optional<double> settledDistance;
  std::vector<double> energy;   ///< "energy": the ARAP energy after each iteration.
  std::vector<double> maxStep;  ///< "max_step": the largest vertex move of each iteration, in the mesh's units.
  /// "settled_distances": each iteration's settled_distance (a fraction of the diagonal, or null).
  std::vector<std::optional<double>> settledDistances;
  std::vector<double> contraction;  ///< "contraction": each iteration's estimated contraction rate (null if unknown).
  std::vector<bool> plainStep;      ///< "plain_step": each iteration took the plain local/global step.
  std::vector<int> threads;         ///< "threads": each iteration ran on this many threads.
  std::optional<double> loadMs;     ///< "timings_ms"."load": reading the mesh file, or null.
  double precomputeMs = 0;          ///< "timings_ms"."precompute": the latest weights and factorization.
  double solveMs = 0;               ///< "timings_ms"."solve": all iterations together.
  std::vector<double> localMs;      ///< "iteration_timings_ms"."local": each iteration's rotation fit.
  std::vector<double> rhsMs;        ///< "iteration_timings_ms"."rhs": each iteration's right-hand side.
  std::vector<double> globalMs;     ///< "iteration_timings_ms"."global": each iteration's back-substitution.
  SolverOptions solver;             ///< "solver": the settings solved with, keyed as the settings table names them.
  std::vector<std::string> warnings;  ///< "warnings": the caller's, in the order given.
  int freeVertices = 0;               ///< "free_vertices": those the global step solved for.
  std::optional<int> regionVertices;  ///< "region_vertices": of the region, or null without one.
  int domainVertices = 0;             ///< "domain_vertices": those the solve worked on.
};

/// The report of `solve`, the latest ArapSolver::solve() of `solver`, with what the caller knows from `inputs`.
/// Cost: O(#V) for the diagonal, O(iterations) for the series.
DeformReport deformReport(const ArapSolver& solver, const SolveReport& solve, DeformReportInputs inputs);

/// `report` as the JSON object `arap deform --report` writes: its keys in the order DeformReport lists them (the
/// times nested under "timings_ms" and "iteration_timings_ms", the settings under "solver" as numbers and strings),
/// null for what is unknown or not finite; numbers are written so that they read back exactly. `indent` as
/// nlohmann::json::dump takes it (-1: one line).
std::string toJson(const DeformReport& report, int indent = 2);

}  // namespace arap
