#include "team_size.h"

#include <algorithm>
#include <numeric>

namespace arap {
namespace {

// Iterations between two explorations. After a switch the next one comes at once (kFirstPeriod) while there is a
// further size in the same direction, so that a climb from one thread to many takes a few iterations per step; then
// the gap starts at kShortestPeriod and doubles with every exploration that confirms the choice, up to
// kLongestPeriod: on a machine whose load does not change, 3 iterations in 51 run at the other size (one to
// change, two timed).
constexpr int kFirstPeriod = 1;
constexpr int kShortestPeriod = 8;
constexpr int kLongestPeriod = 48;

// Iterations not counted after a change of size (see record()): measured on 2 cores, a switch to fewer threads slowed
// its first iteration; a switch to more, on a virtual machine, its first two (by 8 and 16 ms on the 10K bar).
constexpr int kUnsettledWithFewer = 1;
constexpr int kUnsettledWithMore = 2;

// Iterations each exploration times, with the size's older timings dropped: what it costs now.
constexpr int kExploredIterations = 2;

// More threads must be this much faster to replace fewer: a timing's noise is not a reason to take more cores.
// Fewer threads replace more when they are no slower.
constexpr double kMoreThreadsMargin = 0.95;

// An exploration that finds the size not chosen this much slower puts the next one off for the longest gap ...
constexpr double kFarSlowerRatio = 1.3;
constexpr std::size_t kDecisiveSamples = 3;

// ... because between explorations, when the current size's recent iterations have become this much slower than a
// neighbour's last timings (at least kEarliestRecheck iterations after the last exploration), that neighbour is timed
// again at once: a change of load that slows the current size down is caught without waiting for the gap's end.
constexpr double kRecheckRatio = 1.15;
constexpr int kEarliestRecheck = 4;

// A team whose threads ran less than this share of the wall time, on average, is losing cores to other work. Measured
// on 2 vCPUs (libgomp's threads spin while they wait, so a thread that has its core runs all the time): two threads
// ran 0.93-1.00 of each iteration of the 50K and 200K bars on a calm machine, 0.30-0.59 beside a busy process, and
// 0.5-0.8 while the host took the second vCPU for itself (steal time up to 39%), when one thread can be as fast.
constexpr double kLosingCoresShare = 0.9;

// More threads are tried only after the machine had at least this many cores idle, on average, since the last check.
constexpr double kIdleCoreNeeded = 0.5;

// The team PinnedTeamSize pins on this thread, or 0.
thread_local int pinned = 0;

}  // namespace

PinnedTeamSize::PinnedTeamSize(int threads) : previous_(pinned) { pinned = std::max(1, threads); }

PinnedTeamSize::~PinnedTeamSize() { pinned = previous_; }

double TeamSize::Samples::estimate() const {
  // The mean, not the median: beside a busy process a team's iterations are fast or twice as slow, and what the
  // slow ones cost is the point. Of four or more, the slowest is left out: one interruption is not a trend.
  const std::size_t kept = std::min(count, kKept);
  if (kept == 0) return 0;
  const auto end = ms.begin() + static_cast<std::ptrdiff_t>(kept);
  const double total = std::accumulate(ms.begin(), end, 0.0);
  if (kept < 4) return total / static_cast<double>(kept);
  return (total - *std::max_element(ms.begin(), end)) / static_cast<double>(kept - 1);
}

bool TeamSize::Samples::losingCores() const {
  const std::size_t kept = std::min(count, kKept);
  if (kept == 0) return false;
  const auto end = cpuShare.begin() + static_cast<std::ptrdiff_t>(kept);
  return std::accumulate(cpuShare.begin(), end, 0.0) < kLosingCoresShare * static_cast<double>(kept);
}

TeamSize::TeamSize(int maximum) { reset(maximum); }

void TeamSize::reset(int maximum) {
  sizes_.clear();
  for (int size = std::max(1, maximum); size > 1; size /= 2) sizes_.push_back(size);
  sizes_.push_back(1);
  samples_.assign(sizes_.size(), Samples{});
  // Every allowed thread first: the common machine is idle, and a busy one is found out within a few iterations.
  current_ = lastIndex_ = 0;
  unsettledLeft_ = 0;
  exploring_ = -1;
  exploreLeft_ = 0;
  sinceExplored_ = 0;
  period_ = kFirstPeriod;
  towardsFewer_ = true;
  if (idle_) idle_->mark();
}

void TeamSize::startWithin(double availableCores) {
  for (const Samples& s : samples_) {
    if (s.count > 0) return;
  }
  if (exploring_ >= 0) return;
  // A size fits when at most half a core of it is missing.
  std::size_t index = 0;
  while (index + 1 < sizes_.size() && sizes_[index] > availableCores + 0.5) ++index;
  current_ = lastIndex_ = static_cast<int>(index);
}

int TeamSize::next() const {
  if (pinned > 0) return std::min(pinned, maximum());
  return sizes_[static_cast<std::size_t>(exploring_ >= 0 ? exploring_ : current_)];
}

void TeamSize::record(int team, double milliseconds, double cpuShare) {
  if (sizes_.size() < 2 || pinned > 0) return;
  const auto found = std::find(sizes_.begin(), sizes_.end(), team);
  if (found == sizes_.end()) return;  // Not a size it chose (the caller ran something else).
  const auto index = static_cast<int>(found - sizes_.begin());
  if (index != lastIndex_) {
    // The first iterations after a change pay for it: with fewer threads, the ones let go spin on for a while beside
    // the ones that work; with more, cores that were idle wake up (on a virtual machine an idle core is handed back
    // to the host, and the first parallel regions after it wait a scheduler tick or two for it). They say nothing
    // of the new size.
    unsettledLeft_ = index > lastIndex_ ? kUnsettledWithFewer : kUnsettledWithMore;
    lastIndex_ = index;
  }
  if (unsettledLeft_ > 0) {
    --unsettledLeft_;
    return;
  }
  samples_[static_cast<std::size_t>(index)].add(milliseconds, cpuShare);
  if (exploring_ >= 0) {
    if (index == exploring_ && --exploreLeft_ == 0) decide();
    return;
  }
  if (index != current_) return;
  ++sinceExplored_;
  if (sinceExplored_ >= period_) {
    // Without a neighbour to try now (fewer while the threads have their cores, more while no core is idle, or too
    // soon to tell), a later iteration asks again.
    if (const int other = neighbour(); other >= 0) explore(other);
    return;
  }
  if (sinceExplored_ < kEarliestRecheck) return;
  const Samples& mine = samples_[static_cast<std::size_t>(current_)];
  const double now = mine.estimate();
  for (const int other : {current_ - 1, current_ + 1}) {
    if (!exists(other) || (other > current_ && !mine.losingCores())) continue;
    const Samples& timed = samples_[static_cast<std::size_t>(other)];
    if (timed.count > 0 && now > kRecheckRatio * timed.estimate() && (other > current_ || coreIdle())) {
      explore(other);
      return;
    }
  }
}

void TeamSize::explore(int index) {
  exploring_ = index;
  exploreLeft_ = kExploredIterations;
  samples_[static_cast<std::size_t>(index)] = Samples{};
}

void TeamSize::decide() {
  const int previous = current_;
  const double explored = samples_[static_cast<std::size_t>(exploring_)].estimate();
  const double current = samples_[static_cast<std::size_t>(current_)].estimate();
  const bool fewer = exploring_ > current_;  // sizes_ is largest first.
  if (explored <= (fewer ? 1.0 : kMoreThreadsMargin) * current) current_ = exploring_;
  exploring_ = -1;
  sinceExplored_ = 0;
  if (idle_) idle_->mark();
  // Decisive: the size not chosen was far slower, so the next exploration can wait for the longest gap (the early
  // recheck notices a change of load meanwhile); but not on the first timings of the size it ran, which what ran
  // just before can slow (OpenBLAS's threads after the factorization), and that must not stick for long.
  const bool decisive = samples_[static_cast<std::size_t>(previous)].count >= kDecisiveSamples &&
                        std::max(explored, current) > kFarSlowerRatio * std::min(explored, current);
  if (current_ != previous && exists(fewer ? current_ + 1 : current_ - 1)) {
    towardsFewer_ = fewer;  // Keep going the same way while there is a further size that way.
    period_ = kFirstPeriod;
  } else if (decisive) {
    period_ = kLongestPeriod;
  } else if (current_ != previous) {
    period_ = kShortestPeriod;
  } else {
    period_ = std::clamp(2 * period_, kShortestPeriod, kLongestPeriod);
  }
}

int TeamSize::neighbour() {
  const int fewer = current_ + 1, more = current_ - 1;
  const auto fewerAllowed = [&] { return exists(fewer) && samples_[static_cast<std::size_t>(current_)].losingCores(); };
  const auto moreAllowed = [&] { return exists(more) && coreIdle(); };
  int pick = -1;
  if (towardsFewer_) {
    pick = fewerAllowed() ? fewer : moreAllowed() ? more : -1;
  } else {
    pick = moreAllowed() ? more : fewerAllowed() ? fewer : -1;
  }
  if (pick >= 0) towardsFewer_ = pick == more;  // The other way next time.
  return pick;
}

bool TeamSize::coreIdle() {
  if (!idle_) return true;
  const std::optional<double> idle = idle_->sinceMark();
  if (!idle) return false;  // Too soon to tell: asked again at the next iteration.
  if (*idle >= kIdleCoreNeeded) return true;
  idle_->mark();  // Every core busy: the next check looks at what comes after this one.
  sinceExplored_ = 0;
  return false;
}

bool TeamSize::exists(int index) const { return index >= 0 && index < static_cast<int>(sizes_.size()); }

}  // namespace arap
