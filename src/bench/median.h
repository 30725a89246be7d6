#pragma once
/// The statistic every timing of the benchmark reports.

#include <algorithm>
#include <vector>

namespace arap::bench {

/// The median of `values` (the mean of the middle two for an even count; 0 for none). Takes a copy to sort.
inline double median(std::vector<double> values) {
  if (values.empty()) return 0;
  const std::size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle), values.end());
  const double upper = values[middle];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle));
  return 0.5 * (lower + upper);
}

}  // namespace arap::bench
