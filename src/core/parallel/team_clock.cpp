#include "team_clock.h"

#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace arap {

void TeamClock::start(int team) {
  if (team < 1) team = 1;
  if (team != team_) {
    team_ = team;
    // Each thread's clock, asked by the thread itself. OpenMP keeps a team's threads from region to region while the
    // team size stays the same, so this is done again only when it changes.
    clocks_.assign(static_cast<std::size_t>(team), clockid_t{});
    std::vector<int> failed(static_cast<std::size_t>(team), 1);
#pragma omp parallel num_threads(team)
    {
      int k = 0;
#ifdef _OPENMP
      k = omp_get_thread_num();
#endif
      failed[k] = pthread_getcpuclockid(pthread_self(), &clocks_[k]);
    }
    for (const int error : failed) {
      // Or OpenMP gave fewer threads than asked for: not the team's clocks. Not asked again for this team size.
      if (error) clocks_.clear();
    }
  }
  cpuStart_ = cpuSeconds();
  wallStart_ = std::chrono::steady_clock::now();
}

double TeamClock::share() const {
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart_).count();
  const double cpu = cpuSeconds();
  if (cpuStart_ < 0 || cpu < 0 || wall <= 0) return 0;
  return (cpu - cpuStart_) / (static_cast<double>(clocks_.size()) * wall);
}

double TeamClock::cpuSeconds() const {
  if (clocks_.empty()) return -1;
  double total = 0;
  for (const clockid_t clock : clocks_) {
    timespec now{};
    if (clock_gettime(clock, &now) != 0) return -1;
    total += static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
  }
  return total;
}

namespace {

// This process's CPU seconds so far, every thread's.
double processCpuSeconds() {
  timespec now{};
  if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now) != 0) return 0;
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace

std::optional<MachineSample::Ticks> parseProcStat(std::istream& stat) {
  // "cpu  user nice system idle iowait irq softirq steal guest guest_nice": guest time is counted in user already.
  std::string label;
  long long value[8] = {};
  if (!(stat >> label) || label != "cpu") return std::nullopt;
  for (long long& v : value) {
    if (!(stat >> v)) return std::nullopt;
  }
  MachineSample::Ticks ticks;
  ticks.idle = value[3] + value[4];
  for (const long long v : value) ticks.total += v;
  return ticks;
}

MachineSample readMachine() {
  MachineSample sample;
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  sample.cores = cores > 0 ? static_cast<double>(cores) : 1.0;
  std::ifstream stat("/proc/stat");
  sample.ticks = parseProcStat(stat);
  sample.processCpuSeconds = processCpuSeconds();
  sample.wall = std::chrono::steady_clock::now();
  return sample;
}

void MachineIdleCores::mark() {
  start_ = source_();
  marked_ = true;
}

bool MachineIdleCores::tooSoon() const {
  return start_.ticks && clock_() - start_.wall < std::chrono::milliseconds(100);
}

std::optional<double> MachineIdleCores::availableSinceMark() const {
  if (!marked_ || tooSoon()) return std::nullopt;
  const MachineSample now = source_();
  const std::optional<double> idle = idleUntil(now);
  if (!idle) return std::nullopt;
  const double wall = std::chrono::duration<double>(now.wall - start_.wall).count();
  const double own = wall > 0 ? (now.processCpuSeconds - start_.processCpuSeconds) / wall : 0.0;
  return std::min(start_.cores, *idle + own);
}

std::optional<double> MachineIdleCores::sinceMark() const {
  if (!marked_) return start_.cores;
  if (tooSoon()) return std::nullopt;
  return idleUntil(source_());
}

std::optional<double> MachineIdleCores::idleUntil(const MachineSample& now) const {
  if (!start_.ticks) return start_.cores;
  if (now.wall - start_.wall < std::chrono::milliseconds(100)) return std::nullopt;
  if (!now.ticks) return start_.cores;
  const long long total = now.ticks->total - start_.ticks->total;
  if (total <= 0) return std::nullopt;
  return start_.cores * static_cast<double>(now.ticks->idle - start_.ticks->idle) / static_cast<double>(total);
}

}  // namespace arap
