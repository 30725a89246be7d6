#include "candidates.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arap/errors.h"
#include "arap/solver.h"
#include "bench_case.h"
#include "coarse_mesh.h"
#include "hessian_factor.h"
#include "measure.h"
#include "median.h"
#include "smooth_shape.h"

namespace arap::bench {
namespace {

struct Outcome {
  int iterations = 0;
  double ms = 0;
  double distance = 0;       // From the settled shape at the own stop, in diagonals.
  double energy = 0;         // At the own stop.
  double oracleMs = -1;      // When first within `within` of the settled shape (the checks' time excluded) ...
  int oracleIteration = -1;  // ... and at which iteration; −1: never.
  std::string note;
};

// Runs `solver` from its current positions, timing and checking against `settled` after each iteration.
// `offsetMs`: what was spent before, counted in the outcome's time.
Outcome runTracked(ArapSolver& solver, const Positions& settled, double limit, double diagonal, double offsetMs) {
  Outcome out;
  double inCallback = 0;
  const auto start = Clock::now();
  const SolveReport report = solver.solve([&](int iteration, const IterationStats&, const Positions& positions) {
    const auto t = Clock::now();
    if (out.oracleIteration < 0 && largestDistance(positions, settled) <= limit) {
      out.oracleIteration = iteration;
      out.oracleMs = offsetMs + millisecondsSince(start) - inCallback;
    }
    inCallback += millisecondsSince(t);
    return true;
  });
  out.ms = offsetMs + millisecondsSince(start) - inCallback;
  out.iterations = report.iterations;
  out.distance = largestDistance(solver.positions(), settled) / diagonal;
  out.energy = solver.energy(solver.positions());
  return out;
}

Outcome multilevel(const BenchCase& c, const Positions& settled, double limit, double diagonal, double ratio,
                   int levels, const SolverOptions& options) {
  // Builds the hierarchy; solves coarsest first.
  auto start = Clock::now();
  std::vector<CoarseMesh> hierarchy;
  for (int l = 0; l < levels; ++l) {
    // Each level decimates the one above it; the first, the case's own mesh.
    const Positions& rest = l == 0 ? c.rest : hierarchy.back().rest;
    const Triangles& triangles = l == 0 ? c.triangles : hierarchy.back().triangles;
    const Constraints& constraints = l == 0 ? c.constraints : hierarchy.back().constraints;
    const int target = static_cast<int>(static_cast<double>(rest.rows()) * ratio);
    CoarseMesh coarse = decimate(rest, triangles, constraints, target);
    hierarchy.push_back(std::move(coarse));
  }
  const double decimateMs = millisecondsSince(start);
  start = Clock::now();
  std::optional<Positions> initial;
  int coarseIterations = 0;
  std::string sizes;
  for (int l = levels - 1; l >= 0; --l) {
    const CoarseMesh& m = hierarchy[static_cast<std::size_t>(l)];
    sizes += (sizes.empty() ? "" : ", ") + std::to_string(m.rest.rows());
    ArapSolver solver(m.rest, m.triangles, options);
    solver.setConstraints(m.constraints, "coarse");
    if (initial) solver.setPositions(*initial);
    const SolveReport r = solver.solve();
    coarseIterations += r.iterations;
    const Positions& fineRest = l == 0 ? c.rest : hierarchy[static_cast<std::size_t>(l - 1)].rest;
    initial = prolong(fineRest, m, solver);
  }
  const double coarseMs = millisecondsSince(start);
  ArapSolver solver(c.rest, c.triangles, options);
  solver.setConstraints(c.constraints, c.name);
  solver.setPositions(*initial);
  Outcome out = runTracked(solver, settled, limit, diagonal, decimateMs + coarseMs);
  char note[200];
  std::snprintf(note, sizeof note, "coarse vertices %s; decimation %.0f ms, coarse solves %.0f ms (%d iterations)",
                sizes.c_str(), decimateMs, coarseMs, coarseIterations);
  out.note = note;
  return out;
}

// Our solver from the first shape `firstShape` makes of the case, its making timed with the solve.
Outcome fromFirstShape(const BenchCase& c, const Positions& settled, double limit, double diagonal,
                       const std::function<Positions(const BenchCase&)>& firstShape, const SolverOptions& options) {
  const auto start = Clock::now();
  const Positions first = firstShape(c);
  const double firstMs = millisecondsSince(start);
  ArapSolver solver(c.rest, c.triangles, options);
  solver.setConstraints(c.constraints, c.name);
  solver.setPositions(first);
  Outcome out = runTracked(solver, settled, limit, diagonal, firstMs);
  char note[80];
  std::snprintf(note, sizeof note, "first shape %.0f ms", firstMs);
  out.note = note;
  return out;
}

}  // namespace

void runCandidates(const CandidateSettings& settings) {
  const BenchCase benchCase = loadBenchCase(settings.spec);
  requireSurface(benchCase, "candidates", "decimates and smooths a surface");
  const double diagonal = boundingBoxDiagonal(benchCase.rest);
  SolverOptions referenceOptions;  // The defaults: spokes-and-rims, cotangent weights.
  referenceOptions.tolerance = 1e-8;
  referenceOptions.maxIterations = 20000;
  ArapSolver reference(benchCase.rest, benchCase.triangles, referenceOptions);
  reference.setConstraints(benchCase.constraints, benchCase.name);
  if (!reference.solve().converged) throw NumericalError(benchCase.name + ": the reference did not settle.");
  const Positions settled = reference.positions();
  const double limit = settings.within * diagonal;

  // One plain iteration's time: the median of five rounds of 20, each round's mean.
  SolverOptions plainOptions;
  plainOptions.acceleration = Acceleration::None;
  plainOptions.tolerance = 0;
  plainOptions.maxIterations = 20;
  ArapSolver plain(benchCase.rest, benchCase.triangles, plainOptions);
  plain.setConstraints(benchCase.constraints, benchCase.name);
  std::vector<double> rounds;
  for (int round = 0; round < 5; ++round) rounds.push_back(plain.solve().solveMs / plainOptions.maxIterations);
  const double plainMs = median(rounds);

  const double settledEnergy = reference.energy(settled);
  // One row of the candidates table (run.sh prints its header).
  auto print = [&](const char* name, const Outcome& o) {
    const bool settledThere = o.distance <= settings.within;
    char first[64] = "never";
    if (o.oracleIteration >= 0) {
      std::snprintf(first, sizeof first, "%d (%.0f)", o.oracleIteration, o.oracleMs / plainMs);
    }
    std::printf("| %s | %s | %d | %.0f | %.0f | %s | %.1e | %+.1e | %s | %s |\n", benchCase.name.c_str(), name,
                o.iterations, o.ms / plainMs, o.ms, settledThere ? "yes" : "**no**", o.distance,
                o.energy / settledEnergy - 1, first, o.note.c_str());
    std::fflush(stdout);
  };
  std::fprintf(stderr, "   %s: %ld vertices, one plain iteration %.2f ms\n", benchCase.name.c_str(),
               static_cast<long>(benchCase.rest.rows()), plainMs);

  SolverOptions ours;
  ours.tolerance = settings.tolerance;
  {
    ArapSolver solver(benchCase.rest, benchCase.triangles, ours);
    solver.setConstraints(benchCase.constraints, benchCase.name);
    print("lbfgs", runTracked(solver, settled, limit, diagonal, 0));
  }
#ifdef ARAP_WITH_CHOLMOD
  {
    // Newton, projected or taken when L-BFGS stalls, factors the Hessian at least once: what that alone costs.
    const HessianFactorCost newton = measureHessianFactor(benchCase, 3);
    std::printf("| %s | Newton: its factorization alone | — | %.0f | %.0f | — | — | — | — | one numeric factorization "
                "of the exact Hessian's pattern, %ld rows, %.1e factor entries, the least any Newton step costs; "
                "each solve with it %.1f plain eq. |\n",
                benchCase.name.c_str(), newton.numericMs / plainMs, newton.numericMs, newton.rows,
                newton.factorEntries, newton.solveMs / plainMs);
    std::fflush(stdout);
  }
#endif
  const auto smooth = [](int order) {
    return [order](const BenchCase& c) { return smoothFirstShape(c.rest, c.triangles, c.constraints, order); };
  };
  print("harmonic first", fromFirstShape(benchCase, settled, limit, diagonal, smooth(1), ours));
  print("biharmonic first", fromFirstShape(benchCase, settled, limit, diagonal, smooth(2), ours));
  const auto blended = [](const BenchCase& c) { return blendedMotionFirstShape(c.rest, c.triangles, c.constraints); };
  print("blended motion first", fromFirstShape(benchCase, settled, limit, diagonal, blended, ours));
  // Coarse to fine: one level of a quarter of the vertices, and two of a tenth each.
  for (const auto& [ratio, levels] : {std::pair{0.25, 1}, std::pair{0.1, 2}}) {
    char name[48];
    std::snprintf(name, sizeof name, "coarse %g, %d level%s", ratio, levels, levels > 1 ? "s" : "");
    print(name, multilevel(benchCase, settled, limit, diagonal, ratio, levels, ours));
  }
}

}  // namespace arap::bench
