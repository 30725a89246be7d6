#pragma once
/// `arap_bench bandwidth`: how fast this machine streams memory that does not fit in its caches, with every core
/// OpenMP allows, so that the benchmark can print the floor a memory-bound phase cannot beat next to its time.

#include <string>

namespace arap::bench {

/// What `arap_bench bandwidth` measures.
struct BandwidthSettings {
  int megabytes = 512;   ///< The array read (far beyond any cache).
  int repeats = 7;       ///< Reads of it; the fastest counts (the machine's best, as a floor must be).
  std::string jsonPath;  ///< Where to write the result (empty: nowhere).
};

/// Reads an array of `settings.megabytes` end to end `settings.repeats` times in parallel (static split, vector
/// sums), and prints and writes the fastest read's gigabytes per second, and the median's.
void runBandwidth(const BandwidthSettings& settings);

}  // namespace arap::bench
