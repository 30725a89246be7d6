#pragma once
// Wall-clock timing for the core's reports (PrecomputeTimings, IterationStats, the factorization's phases).

#include <chrono>

namespace arap {

using Clock = std::chrono::steady_clock;

inline double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace arap
