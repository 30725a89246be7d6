#include "bandwidth.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "arap/atomic_file.h"
#include "median.h"

namespace arap::bench {
namespace {

// Independent partial sums per thread: enough for the adds never to wait on each other, so that memory, not the
// adder's latency, bounds the read.
constexpr int kLanes = 16;

double sumOf(const std::vector<double>& values) {
  const auto n = static_cast<long>(values.size());
  const double* data = values.data();
  double total = 0;
#pragma omp parallel for schedule(static) reduction(+ : total)
  for (long block = 0; block < n / kLanes; ++block) {
    double lanes[kLanes];
#pragma omp simd
    for (int k = 0; k < kLanes; ++k) lanes[k] = data[block * kLanes + k];
    double sum = 0;
#pragma omp simd reduction(+ : sum)
    for (int k = 0; k < kLanes; ++k) sum += lanes[k];
    total += sum;
  }
  return total;
}

}  // namespace

void runBandwidth(const BandwidthSettings& settings) {
  if (settings.megabytes < 64) throw std::invalid_argument("--megabytes must be at least 64 (beyond the caches).");
  const std::size_t count = static_cast<std::size_t>(settings.megabytes) * 1024 * 1024 / sizeof(double);
  std::vector<double> values(count);
#pragma omp parallel for schedule(static)  // Each thread first touches the pages it reads.
  for (long i = 0; i < static_cast<long>(count); ++i) values[static_cast<std::size_t>(i)] = 1.0 + (i & 7);
  std::vector<double> gigabytesPerSecond;
  double check = 0;
  for (int r = 0; r < settings.repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    check += sumOf(values);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    gigabytesPerSecond.push_back(static_cast<double>(count * sizeof(double)) / 1e9 / seconds);
  }
  const double best = *std::max_element(gigabytesPerSecond.begin(), gigabytesPerSecond.end());
  const double typical = median(gigabytesPerSecond);
  std::printf("memory read: %.1f GB/s at best, %.1f GB/s median, %d reads of %d MB (checksum %.0f)\n", best, typical,
              settings.repeats, settings.megabytes, check);
  if (!settings.jsonPath.empty()) {
    const nlohmann::json result = {{"best_gb_per_s", best},
                                   {"median_gb_per_s", typical},
                                   {"megabytes", settings.megabytes},
                                   {"rounds_gb_per_s", gigabytesPerSecond}};
    arap::writeFileAtomically(settings.jsonPath, [&](std::ostream& out) { out << result.dump(1) << '\n'; });
  }
}

}  // namespace arap::bench
