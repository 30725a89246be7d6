#pragma once
/// The matrix our solver factors for a benchmark case, rebuilt from the case alone.

#include <Eigen/Sparse>

#include "bench_case.h"

namespace arap::bench {

/// The cotangent Laplacian's block of the vertices that are neither stable nor in a handle: the matrix the solver
/// factors, up to the order of its rows, which the fill-reducing ordering makes its own.
Eigen::SparseMatrix<double> freeLaplacianBlock(const BenchCase& benchCase);

}  // namespace arap::bench
