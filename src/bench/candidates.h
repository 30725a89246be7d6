#pragma once
/// `arap_bench candidates`: the ways to settle a hard shape, measured on one case.

#include <string>

namespace arap::bench {

/// What `arap_bench candidates` measures.
struct CandidateSettings {
  std::string spec;         ///< The case (bench_case.h).
  double within = 1e-4;     ///< "Settled": within this fraction of the diagonal of the settled shape.
  double tolerance = 5e-5;  ///< Our solver's tolerance.
};

/// Runs each candidate on the case and prints one line per candidate.
void runCandidates(const CandidateSettings& settings);

}  // namespace arap::bench
