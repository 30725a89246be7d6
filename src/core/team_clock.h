#pragma once
// What the machine gives the solver's team: whether an iteration's threads had their cores (the CPU time they ran,
// read from each thread's own clock, against the wall time the iteration took), and whether the machine has a core
// to spare (its idle time, from /proc/stat). TeamSize tries fewer threads only when they did not, and more only when
// it has.

#include <time.h>

#include <chrono>
#include <optional>
#include <vector>

#include "team_size.h"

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

  int team_ = 0;                   ///< The team size the clocks were asked for.
  std::vector<clockid_t> clocks_;  ///< One per thread of the team, by OpenMP thread number; empty if unreadable.
  double cpuStart_ = -1;
  std::chrono::steady_clock::time_point wallStart_;
};

/// The machine's idle cores over an interval, from the idle and iowait time of /proc/stat (steal time, the host
/// taking a virtual CPU, is not idle). Where /proc/stat cannot be read every core counts as idle.
class MachineIdleCores final : public IdleCoresProbe {
 public:
  void mark() override;
  /// Nothing before 100 ms have passed (the kernel counts in 10 ms ticks).
  std::optional<double> sinceMark() const override;
  /// The cores this process could have used since mark(): the idle ones and those it used itself (its CPU time over
  /// the wall time), at most every core; what other processes took is the rest. Nothing before 100 ms, nor before a
  /// first mark().
  std::optional<double> availableSinceMark() const;

 private:
  struct Ticks {
    long long idle = 0, total = 0;
  };
  static std::optional<Ticks> read();

  double cores_ = 1;  ///< Online cores, as of mark().
  std::optional<Ticks> start_;
  double processCpuStart_ = 0;  ///< This process's CPU seconds at mark().
  bool marked_ = false;
  std::chrono::steady_clock::time_point wallStart_;
};

}  // namespace arap
