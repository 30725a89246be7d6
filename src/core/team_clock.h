#pragma once
// Whether an iteration's threads had their cores: the CPU time they ran, read from each thread's own clock, against
// the wall time the iteration took. TeamSize tries fewer threads only when they did not (see TeamSize::record).

#include <time.h>

#include <chrono>
#include <vector>

namespace arap {

/// The CPU clocks of the threads of the calling thread's OpenMP team.
class TeamClock {
 public:
  /// Starts timing work on `team` threads (the next parallel regions' team).
  void start(int team);

  /// The share of the team's threads × the wall time since start() that they ran: near 1 when each had a core to
  /// itself, lower when other work took cores from them. 0 when their clocks cannot be read.
  double share() const;

 private:
  /// The CPU seconds the team's threads have run so far; negative when a clock cannot be read.
  double cpuSeconds() const;

  std::vector<clockid_t> clocks_;  ///< One per thread of the team, by OpenMP thread number.
  double cpuStart_ = -1;
  std::chrono::steady_clock::time_point wallStart_;
};

}  // namespace arap
