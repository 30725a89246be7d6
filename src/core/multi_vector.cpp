#include "multi_vector.h"

#include <algorithm>
#include <vector>

#include "vector_clones.h"

namespace arap {
namespace {

// Rows per chunk: a chunk of every vector of a call stays in the first or second level cache while it is used.
constexpr Eigen::Index kChunk = 1024;

// Below this length one thread does the work: waking the others costs more.
constexpr Eigen::Index kParallelLength = 60000;

// The pairs' partial sums over rows [begin, end).
ARAP_VECTOR_CLONES void dotChunk(const double* const* a, const double* const* b, int count, Eigen::Index begin,
                                 Eigen::Index end, double* sums) {
  for (int k = 0; k < count; ++k) {
    const double* x = a[k];
    const double* y = b[k];
    double sum = 0;
#pragma omp simd reduction(+ : sum)
    for (Eigen::Index r = begin; r < end; ++r) sum += x[r] * y[r];
    sums[k] += sum;
  }
}

ARAP_VECTOR_CLONES void addChunk(const double* v, const double* const* columns, const double* coefficients, int count,
                                 Eigen::Index begin, Eigen::Index end, double* out) {
  if (out != v) std::copy(v + begin, v + end, out + begin);
  for (int k = 0; k < count; ++k) {
    const double* column = columns[k];
    const double c = coefficients[k];
#pragma omp simd
    for (Eigen::Index r = begin; r < end; ++r) out[r] += c * column[r];
  }
}

}  // namespace

void dotPairs(const double* const* a, const double* const* b, int count, Eigen::Index n, double* out) {
  const Eigen::Index chunks = (n + kChunk - 1) / kChunk;
  // Each chunk's sums are kept apart and added in chunk order, so that the result is the same however many threads
  // share the chunks.
  std::vector<double> partial(static_cast<std::size_t>(chunks * count), 0.0);
#pragma omp parallel for schedule(static) if (n >= kParallelLength)
  for (Eigen::Index c = 0; c < chunks; ++c) {
    dotChunk(a, b, count, c * kChunk, std::min(n, (c + 1) * kChunk), partial.data() + c * count);
  }
  std::fill(out, out + count, 0.0);
  for (Eigen::Index c = 0; c < chunks; ++c) {
    for (int k = 0; k < count; ++k) out[k] += partial[static_cast<std::size_t>(c * count + k)];
  }
}

void addColumns(const double* v, const double* const* columns, const double* coefficients, int count, Eigen::Index n,
                double* out) {
  const Eigen::Index chunks = (n + kChunk - 1) / kChunk;
#pragma omp parallel for schedule(static) if (n >= kParallelLength)
  for (Eigen::Index c = 0; c < chunks; ++c) {
    addChunk(v, columns, coefficients, count, c * kChunk, std::min(n, (c + 1) * kChunk), out);
  }
}

}  // namespace arap
