#pragma once
/// What a Newton step on the ARAP energy must pay before it takes its first step: one numeric factorization of the
/// energy's exact Hessian over the free vertices.

#include "bench_case.h"

namespace arap::bench {

/// One numeric factorization of a matrix with the exact Hessian's pattern, by the solver's Cholesky backend.
struct HessianFactorCost {
  long rows = 0;              ///< 3 per free vertex.
  double factorEntries = 0;   ///< Entries of the factor.
  double numericMs = 0;       ///< The median numeric factorization (the analysis, done once per pattern, excluded).
  double solveMs = 0;         ///< The median solve with the factor, for three right-hand sides at once.
};

/// Factors and solves with, `repeats` times, an SPD matrix M ⊗ C, M with the pattern of A² for the case's free
/// Laplacian block A (freeLaplacianBlock) and C a dense 3 by 3. Its pattern is the Hessian's: a vertex's rotation
/// depends on its whole one-ring, so the Hessian couples every two vertices that share a neighbour (A²), in dense
/// 3 by 3 blocks (a rotation mixes the coordinates). A supernodal factorization's cost depends on the pattern, not
/// on the values.
HessianFactorCost measureHessianFactor(const BenchCase& benchCase, int repeats);

}  // namespace arap::bench
