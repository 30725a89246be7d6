#pragma once
// What the machine gives the solver's team: whether an iteration's threads had their cores (the CPU time they ran,
// read from each thread's own clock, against the wall time the iteration took), and whether the machine has a core
// to spare (its idle time, from /proc/stat). TeamSize tries fewer threads only when they did not, and more only when
// it has.

#include <time.h>

#include <chrono>
#include <functional>
#include <iosfwd>
#include <optional>
#include <utility>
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

/// What MachineIdleCores reads of the machine at one moment.
struct MachineSample {
  /// The "cpu" line of /proc/stat, in ticks since boot.
  struct Ticks {
    long long idle = 0;   ///< Idle and iowait.
    long long total = 0;  ///< Every state's (user to steal).
  };
  std::chrono::steady_clock::time_point wall;  ///< When it was read.
  double cores = 1;                            ///< Online cores (at least 1).
  std::optional<Ticks> ticks;                  ///< Nothing where /proc/stat cannot be read.
  double processCpuSeconds = 0;                ///< This process's CPU time so far, every thread's.
};

/// The Ticks of /proc/stat's text `stat` (its first line "cpu  user nice system idle iowait irq softirq steal ..."),
/// or nothing when it does not start so.
std::optional<MachineSample::Ticks> parseProcStat(std::istream& stat);

/// The machine now: /proc/stat, the online cores, this process's CPU clock and the steady clock.
MachineSample readMachine();

/// The machine's idle cores over an interval, from the idle and iowait time of /proc/stat (steal time, the host
/// taking a virtual CPU, is not idle). Where /proc/stat cannot be read every core counts as idle.
class MachineIdleCores final : public IdleCoresProbe {
 public:
  /// Where it reads the machine: readMachine, or a test's made-up samples.
  using Source = std::function<MachineSample()>;
  /// What time it is: the steady clock, or a test's. Asked before a read, so that an interval too short to tell
  /// costs no read of /proc/stat.
  using Clock = std::function<std::chrono::steady_clock::time_point()>;
  /// Reads the machine from `source`, the time from `clock`.
  explicit MachineIdleCores(Source source = readMachine, Clock clock = std::chrono::steady_clock::now)
      : source_(std::move(source)), clock_(std::move(clock)) {}

  void mark() override;
  /// Nothing before 100 ms have passed (the kernel counts in 10 ms ticks).
  std::optional<double> sinceMark() const override;
  /// The cores this process could have used since mark(): the idle ones and those it used itself (its CPU time over
  /// the wall time), at most every core; what other processes took is the rest. Nothing before 100 ms, nor before a
  /// first mark().
  std::optional<double> availableSinceMark() const;

 private:
  /// sinceMark() as of `now`.
  std::optional<double> idleUntil(const MachineSample& now) const;
  /// Whether less than the kernel's few ticks have passed since mark(): too soon to tell anything.
  bool tooSoon() const;

  Source source_;
  Clock clock_;
  MachineSample start_;  ///< As of mark(); its cores are the machine's until the next.
  bool marked_ = false;
};

}  // namespace arap
