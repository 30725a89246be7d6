#pragma once
/// What the benchmark's commands share: their clock, the peers' energy, and how far apart two shapes are.

#include <chrono>
#include <cmath>

#include "arap/mesh.h"
#include "arap/solver_options.h"

namespace arap::bench {

using Clock = std::chrono::steady_clock;

/// Wall-clock milliseconds from `start` to now.
inline double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// The largest distance between a vertex of `a` and the same vertex of `b` (both #V by 3).
inline double largestDistance(const Positions& a, const Positions& b) {
  return std::sqrt((a - b).rowwise().squaredNorm().maxCoeff());
}

/// The peers' energy: spokes cells, cotangent weights with negatives kept; our other defaults.
inline SolverOptions peerEnergy() {
  SolverOptions options;
  options.energy = Energy::Spokes;
  options.weights = Weighting::Cotangent;
  return options;
}

}  // namespace arap::bench
