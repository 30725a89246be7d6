#pragma once
/// Our numeric supernodal factorization against CHOLMOD's own (cholmod_factorize), on the same matrix and the same
/// AMD analysis: the question whether the project's factorization is still worth owning.

#include <string>

namespace arap::bench {

/// What `arap_bench factor` compares.
struct FactorCompareSettings {
  std::string spec;      ///< A case, as loadBenchCase takes it.
  int repeats = 3;       ///< Factorizations per method (medians are reported).
  std::string jsonPath;  ///< Where to write every raw number; empty: nowhere.
};

/// Factors the case's free block of the cotangent Laplacian `repeats` times with our backend and with
/// cholmod_factorize, CHOLMOD's BLAS on one thread and on every core (its best counts), and prints the medians.
/// CHOLMOD's OpenMP loops ask for a fixed team (CHOLMOD_OMP_NUM_THREADS, 4 in Debian's build), which only
/// OMP_THREAD_LIMIT caps: the printed line says which limit held.
void runFactorCompare(const FactorCompareSettings& settings);

}  // namespace arap::bench
