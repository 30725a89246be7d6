#include "team_size.h"

#include <algorithm>

namespace arap {
namespace {

// Iterations at the first size before the first exploration, and the shortest and longest gaps between two
// explorations: after a switch they come soon, and every exploration that confirms the choice doubles the gap, so
// that on a machine whose load does not change 3 iterations in 51 run at the other size (one to change, two timed).
constexpr int kFirstPeriod = 2;
constexpr int kShortestPeriod = 8;
constexpr int kLongestPeriod = 48;

// Iterations each exploration times: two fresh timings outvote the one older timing in the median of three, so a
// size that became faster while unused is seen at once, and one interrupted iteration decides nothing.
constexpr int kExploredIterations = 2;

// More threads must be this much faster to replace fewer: a timing's noise is not a reason to take more cores.
// Fewer threads replace more when they are no slower.
constexpr double kMoreThreadsMargin = 0.95;

}  // namespace

double TeamSize::Samples::estimate() const {
  const std::size_t kept = std::min(count, kKept);
  std::array<double, kKept> sorted = ms;
  std::sort(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(kept));
  return sorted[(kept - 1) / 2];  // Of two, the faster: a slow timing is more often an interruption.
}

TeamSize::TeamSize(int maximum) { reset(maximum); }

void TeamSize::reset(int maximum) {
  sizes_.clear();
  for (int size = std::max(1, maximum); size > 1; size /= 2) sizes_.push_back(size);
  sizes_.push_back(1);
  samples_.assign(sizes_.size(), Samples{});
  current_ = 0;
  lastIndex_ = 0;
  exploring_ = -1;
  exploreLeft_ = 0;
  sinceExplored_ = 0;
  period_ = kFirstPeriod;
  towardsFewer_ = true;
}

int TeamSize::next() const { return sizes_[static_cast<std::size_t>(exploring_ >= 0 ? exploring_ : current_)]; }

void TeamSize::record(int team, double milliseconds) {
  if (sizes_.size() < 2) return;
  const auto found = std::find(sizes_.begin(), sizes_.end(), team);
  if (found == sizes_.end()) return;  // Not a size it chose (the caller ran something else).
  const auto index = static_cast<int>(found - sizes_.begin());
  if (index != lastIndex_) {
    // The first iteration after a change pays for it (the threads let go spin on for a while beside the ones that
    // work): it says nothing of the new size.
    lastIndex_ = index;
    return;
  }
  samples_[static_cast<std::size_t>(index)].add(milliseconds);
  if (exploring_ >= 0) {
    if (index == exploring_ && --exploreLeft_ == 0) decide();
    return;
  }
  if (index != current_ || ++sinceExplored_ < period_) return;
  exploring_ = neighbour();
  exploreLeft_ = kExploredIterations;
}

void TeamSize::decide() {
  const int previous = current_;
  const double explored = samples_[static_cast<std::size_t>(exploring_)].estimate();
  const double margin = exploring_ > current_ ? 1.0 : kMoreThreadsMargin;  // sizes_ is largest first.
  if (explored <= margin * samples_[static_cast<std::size_t>(current_)].estimate()) current_ = exploring_;
  exploring_ = -1;
  sinceExplored_ = 0;
  period_ =
      current_ == previous ? std::min(2 * std::max(period_, kShortestPeriod / 2), kLongestPeriod) : kShortestPeriod;
}

int TeamSize::neighbour() {
  const int fewer = current_ + 1, more = current_ - 1;  // sizes_ is largest first.
  const bool hasFewer = fewer < static_cast<int>(sizes_.size()), hasMore = more >= 0;
  const bool pickFewer = hasFewer && (towardsFewer_ || !hasMore);
  towardsFewer_ = !towardsFewer_;
  return pickFewer ? fewer : more;
}

}  // namespace arap
