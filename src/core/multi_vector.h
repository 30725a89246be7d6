#pragma once
// Level-1 operations on several long vectors at once (the free coordinates of a solve, 3·#free values each), in one
// pass over memory: the iteration's vectors do not fit in cache, so one pass that reads five vectors costs about what
// five separate dot products cost in compute, and a fifth of it in memory traffic. In parallel for long vectors;
// the results do not depend on the number of threads.

#include <Eigen/Core>

namespace arap {

// out[k] = a[k] · b[k] for k < count; every vector has length n.
void dotPairs(const double* const* a, const double* const* b, int count, Eigen::Index n, double* out);

// out = v + Σ_k coefficients[k] · columns[k] for k < count; every vector has length n; `out` may be `v`.
void addColumns(const double* v, const double* const* columns, const double* coefficients, int count, Eigen::Index n,
                double* out);

}  // namespace arap
