#include "team_clock.h"

#include <pthread.h>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace arap {

void TeamClock::start(int team) {
  if (team < 1) team = 1;
  if (static_cast<int>(clocks_.size()) != team) {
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
      if (error) clocks_.clear();  // Or OpenMP gave fewer threads than asked for: not the team's clocks.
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

}  // namespace arap
