#pragma once
// Sums with the same bits for any number of threads. Floating-point addition is not associative, so a sum split
// among however many threads the team has would change in its last bits with the team's size (TeamSize changes it
// between iterations). Here the split is fixed by the count alone: each part is summed in order by one thread, then
// the parts' sums are added in order.
//
// A part's work is compiled where the functor is: a functor that must run as a vector clone (ARAP_VECTOR_CLONES)
// calls a cloned function, since the team's loop below belongs to this template, not to its caller.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "parallel_threshold.h"

namespace arap {

/// The `width` sums of the items [0, count) (any integer type), split in parts of `partSize` items: part p covers
/// [p·partSize, min(count, (p+1)·partSize)), and `part(p, first, end, sums)` writes its `width` sums into `sums`.
/// The parts run on the OpenMP team when count >= kParallelThreshold; then out[k] (`out` holds `width` values) is
/// ((0 + part 0's k-th sum) + part 1's) + ..., in part order. `parts` is scratch (part count · width values).
template <class Index, class Part>
void fixedOrderSums(Index count, Index partSize, int width, std::vector<double>& parts, double* out, const Part& part) {
  const Index partCount = (count + partSize - 1) / partSize;
  parts.resize(static_cast<std::size_t>(partCount * width));
  double* sums = parts.data();
#pragma omp parallel for schedule(static) if (count >= kParallelThreshold)
  for (Index p = 0; p < partCount; ++p) part(p, p * partSize, std::min(count, (p + 1) * partSize), sums + p * width);
  std::fill(out, out + width, 0.0);
  for (Index p = 0; p < partCount; ++p) {
    for (int k = 0; k < width; ++k) out[k] += sums[p * width + k];
  }
}

/// fixedOrderSums for one sum: `part(p, first, end)` returns part p's sum, and the parts' sums added in order from
/// 0 are returned. `parts` is scratch; it holds the parts' sums on return.
template <class Index, class Part>
double fixedOrderSum(Index count, Index partSize, std::vector<double>& parts, const Part& part) {
  double sum;
  fixedOrderSums(count, partSize, 1, parts, &sum,
                 [&part](Index p, Index first, Index end, double* partSum) { *partSum = part(p, first, end); });
  return sum;
}

}  // namespace arap
