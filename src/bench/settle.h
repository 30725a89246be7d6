#pragma once
/// `arap_bench settle`: how long our solver takes to reach the settled shape of a case, and how many iterations the
/// plain local/global iteration (libigl's and CGAL's, which have no convergence test) needs to come as close.

#include <string>

namespace arap::bench {

/// What `arap_bench settle` measures and how.
struct SettleSettings {
  std::string spec;                 ///< The case (bench_case.h).
  double within = 1e-4;             ///< "Settled": within this fraction of the diagonal of the settled shape.
  double tolerance = 1e-4;          ///< Our solver's tolerance (its own stopping rule).
  double referenceTolerance = 1e-9;  ///< The reference run's tolerance: the settled shape.
  int plainCap = 30000;             ///< Plain iterations run at most; beyond, the count is extrapolated.
  std::string jsonPath;             ///< Where to write every number (empty: nowhere).
  std::string energy = "spokes";    ///< The energy (the settings table's name); the peers' by default.
};

/// Runs the case with the spokes energy (or `energy`) and cotangent weights (the peers' energy, so that their
/// settled shape is ours): a reference run at `referenceTolerance` gives the settled shape; then our solver with its
/// defaults otherwise (L-BFGS) and its own stopping rule at `tolerance`, timed from nothing; then the plain iteration
/// from the same start until within `within` of the settled shape, or `plainCap` iterations, after which the remaining
/// count is extrapolated from its contraction rate. Then the viewer's case, with its default settings: the settled
/// shape's first handle moved by one W step (1% of the diagonal), and the iterations the warm-started solve takes
/// to settle again, L-BFGS and plain (with `energy` when it is not the spokes). Prints one line; throws InputError for
/// a bad case or energy.
void runSettle(const SettleSettings& settings);

}  // namespace arap::bench
