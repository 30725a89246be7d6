#include "settle.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "arap/atomic_file.h"
#include "arap/errors.h"
#include "arap/solver.h"
#include "bench_case.h"
#include "peak_memory.h"

namespace arap::bench {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double largestDistance(const Positions& a, const Positions& b) {
  return std::sqrt((a - b).rowwise().squaredNorm().maxCoeff());
}

// The peers' energy: spokes cells, cotangent weights with negatives kept.
SolverOptions peerEnergy() {
  SolverOptions options;
  options.energy = Energy::Spokes;
  options.weights = Weighting::Cotangent;
  return options;
}

}  // namespace

void runSettle(const SettleSettings& settings) {
  const BenchCase benchCase = loadBenchCase(settings.spec);
  const double diagonal = boundingBoxDiagonal(benchCase.rest);

  // The settled shape.
  SolverOptions referenceOptions = peerEnergy();
  referenceOptions.tolerance = settings.referenceTolerance;
  referenceOptions.maxIterations = 20000;
  ArapSolver reference(benchCase.rest, benchCase.triangles, referenceOptions);
  reference.setConstraints(benchCase.constraints, benchCase.name);
  const SolveReport referenceReport = reference.solve();
  if (!referenceReport.converged) {
    throw NumericalError(benchCase.name + ": the reference run did not settle to " +
                         std::to_string(settings.referenceTolerance) + " of the diagonal in " +
                         std::to_string(referenceOptions.maxIterations) + " iterations.");
  }
  const Positions settled = reference.positions();

  // Ours, from nothing, with its own stopping rule.
  SolverOptions ours = peerEnergy();
  ours.tolerance = settings.tolerance;
  auto start = Clock::now();
  ArapSolver solver(benchCase.rest, benchCase.triangles, ours);
  solver.setConstraints(benchCase.constraints, benchCase.name);
  const double precomputeMs = millisecondsSince(start);
  const SolveReport report = solver.solve();
  const double distance = largestDistance(solver.positions(), settled) / diagonal;
  int acceleratedIterations = 0;
  for (const IterationStats& stats : report.perIteration) acceleratedIterations += stats.plainStep ? 0 : 1;

  // The plain iteration, until within `within` of the settled shape.
  SolverOptions plainOptions = peerEnergy();
  plainOptions.acceleration = Acceleration::None;
  plainOptions.tolerance = 0;
  plainOptions.maxIterations = settings.plainCap;
  ArapSolver plain(benchCase.rest, benchCase.triangles, plainOptions);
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

  const nlohmann::json result = {{"tool", "ours"},
                                 {"case", benchCase.name},
                                 {"source", benchCase.source},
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
                                 {"peak_mb", peakResidentMegabytes()}};
  std::printf(
      "settle %-20s %8ld vertices  ours %4d iterations (%d accelerated) %9.1f ms, %.2g of the diagonal from "
      "settled (estimated %.2g)  plain %s%.0f iterations (%.2f ms each)\n",
      benchCase.name.c_str(), static_cast<long>(benchCase.rest.rows()), report.iterations, acceleratedIterations,
      report.solveMs, distance, report.settledDistance / diagonal, extrapolated ? "~" : "", plainCount,
      plainMs / std::max(plainIterations, 1));
  if (!settings.jsonPath.empty()) {
    writeFileAtomically(settings.jsonPath, [&](std::ostream& out) { out << result.dump(1) << '\n'; });
  }
}

}  // namespace arap::bench
