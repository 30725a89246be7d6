#include "settle.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "arap/atomic_file.h"
#include "arap/errors.h"
#include "arap/solver.h"
#include "bench_case.h"
#include "measure.h"
#include "peak_memory.h"

namespace arap::bench {
namespace {

// The viewer's case: the shape settled, then the first handle group moved by one W key step (1% of the diagonal,
// up along y), and the solve warm-started from the settled shape. Returns its iteration count (its own stopping
// rule), or -1 when it did not settle within `cap`.
int iterationsAfterOneStep(const BenchCase& benchCase, SolverOptions options, int cap) {
  options.maxIterations = cap;
  ArapSolver solver = solverOf(benchCase, options);
  solver.setConstraints(benchCase.constraints, benchCase.name);
  if (!solver.solve().converged) return -1;
  Constraints moved = benchCase.constraints;
  moved.handles.at(0).motion.translation.y() += 0.01 * boundingBoxDiagonal(benchCase.rest);
  solver.setConstraints(moved, benchCase.name);
  const SolveReport report = solver.solve();
  return report.converged ? report.iterations : -1;
}

}  // namespace

void runSettle(const SettleSettings& settings) {
  const BenchCase benchCase = loadBenchCase(settings.spec);
  const double diagonal = boundingBoxDiagonal(benchCase.rest);
  SolverOptions base = peerEnergy();  // The peers' settings, but for the energy asked for.
  applySolverSetting(base, "energy", settings.energy);

  // The settled shape.
  SolverOptions referenceOptions = base;
  referenceOptions.tolerance = settings.referenceTolerance;
  referenceOptions.maxIterations = 20000;
  ArapSolver reference = solverOf(benchCase, referenceOptions);
  reference.setConstraints(benchCase.constraints, benchCase.name);
  const SolveReport referenceReport = reference.solve();
  if (!referenceReport.converged) {
    throw NumericalError(benchCase.name + ": the reference run did not settle to " +
                         std::to_string(settings.referenceTolerance) + " of the diagonal in " +
                         std::to_string(referenceOptions.maxIterations) + " iterations.");
  }
  const Positions settled = reference.positions();

  // Ours, from nothing, with its own stopping rule.
  SolverOptions ours = base;
  ours.tolerance = settings.tolerance;
  auto start = Clock::now();
  ArapSolver solver = solverOf(benchCase, ours);
  solver.setConstraints(benchCase.constraints, benchCase.name);
  const double precomputeMs = millisecondsSince(start);
  const SolveReport report = solver.solve();
  const double distance = largestDistance(solver.positions(), settled) / diagonal;
  int acceleratedIterations = 0;
  for (const IterationStats& stats : report.perIteration) acceleratedIterations += stats.plainStep ? 0 : 1;

  // The plain iteration, until within `within` of the settled shape.
  SolverOptions plainOptions = base;
  plainOptions.acceleration = Acceleration::None;
  plainOptions.tolerance = 0;
  plainOptions.maxIterations = settings.plainCap;
  ArapSolver plain = solverOf(benchCase, plainOptions);
  plain.setConstraints(benchCase.constraints, benchCase.name);
  const double limit = settings.within * diagonal;
  int plainIterations = 0;
  double plainDistance = 0, contraction = 0;
  start = Clock::now();
  plain.solve([&](int iteration, const IterationStats& stats, const Positions& positions) {
    plainIterations = iteration;
    plainDistance = largestDistance(positions, settled);
    contraction = stats.contraction;
    return plainDistance > limit;
  });
  const double plainMs = millisecondsSince(start);
  // Past the cap the error shrinks by the contraction rate per iteration: the count still to come follows.
  double plainCount = plainIterations;
  const bool extrapolated = plainDistance > limit;
  if (extrapolated) {
    if (!(contraction > 0 && contraction < 1)) {
      throw NumericalError(benchCase.name + ": the plain iteration's contraction rate (" + std::to_string(contraction) +
                           ") gives no extrapolation.");
    }
    plainCount += std::log(limit / plainDistance) / std::log(contraction);
  }

  // One W step in the viewer, with its default settings.
  SolverOptions viewer;
  if (base.energy != peerEnergy().energy) viewer.energy = base.energy;
  viewer.tolerance = settings.tolerance;
  const int stepIterations = iterationsAfterOneStep(benchCase, viewer, 1000);
  viewer.acceleration = Acceleration::None;
  const int plainStepIterations = iterationsAfterOneStep(benchCase, viewer, settings.plainCap);

  const nlohmann::json result = {{"tool", "ours"},
                                 {"case", benchCase.name},
                                 {"source", benchCase.source},
                                 {"energy", settings.energy},
                                 {"vertices", benchCase.rest.rows()},
                                 {"within", settings.within},
                                 {"tolerance", settings.tolerance},
                                 {"precompute_ms", precomputeMs},
                                 {"solve_ms", report.solveMs},
                                 {"iterations", report.iterations},
                                 {"accelerated_iterations", acceleratedIterations},
                                 {"converged", report.converged},
                                 {"estimated_distance", report.settledDistance / diagonal},
                                 {"distance", distance},
                                 {"reference_iterations", referenceReport.iterations},
                                 {"plain_iterations", plainCount},
                                 {"plain_extrapolated", extrapolated},
                                 {"plain_iterations_run", plainIterations},
                                 {"plain_ms_per_iteration", plainMs / std::max(plainIterations, 1)},
                                 {"plain_contraction", contraction},
                                 {"step_iterations", stepIterations},
                                 {"plain_step_iterations", plainStepIterations},
                                 {"peak_mb", peakResidentMegabytes()}};
  std::printf(
      "settle %-20s %8ld vertices  ours %4d iterations (%d accelerated) %9.1f ms, %.2g of the diagonal from "
      "settled (estimated %.2g)  plain %s%.0f iterations (%.2f ms each); after one W step %d iterations (plain %d)\n",
      benchCase.name.c_str(), static_cast<long>(benchCase.rest.rows()), report.iterations, acceleratedIterations,
      report.solveMs, distance, report.settledDistance / diagonal, extrapolated ? "~" : "", plainCount,
      plainMs / std::max(plainIterations, 1), stepIterations, plainStepIterations);
  if (!settings.jsonPath.empty()) {
    writeFileAtomically(settings.jsonPath, [&](std::ostream& out) { out << result.dump(1) << '\n'; });
  }
}

}  // namespace arap::bench
