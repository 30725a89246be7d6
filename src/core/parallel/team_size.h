#pragma once
// How many threads the solver's iterations use. On an idle machine every core OpenMP allows helps; when other work
// takes a core, threads that meet at a barrier wait for the one that lost its core (and spin while they wait), and
// the same iteration on fewer threads is faster. TeamSize finds out by timing the iterations themselves.

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace arap {

/// How many of the machine's cores sat idle over an interval (the solver's: MachineIdleCores; tests: their own).
class IdleCoresProbe {
 public:
  virtual ~IdleCoresProbe() = default;
  /// Starts an interval.
  virtual void mark() = 0;
  /// The mean number of idle cores since mark(), or nothing while the interval is too short to tell.
  virtual std::optional<double> sinceMark() const = 0;
};

/// Chooses the team size of each iteration among `maximum`, `maximum` / 2, ..., 1 by timing like iterations: it
/// keeps the size whose recent iterations were fastest (fewer threads when as fast), and now and then times two
/// iterations at a neighbouring size, more rarely while they keep confirming the choice, at once when the current
/// size has become clearly slower than the neighbour was. A smaller size is tried only while the current size's
/// threads are losing their cores to other work (their CPU time well short of the wall time): with a core each,
/// fewer threads are not faster, and timing them would cost a short solve on an idle machine a fifth of its time.
/// Likewise a larger size is tried only when the machine had a core idle since the last exploration (when a probe
/// says so): beside a busy process, timing two threads cost a quarter of the one thread's time.
/// The solver's results do not depend on the team size (its sums are fixedOrderSums), so switching changes
/// only the speed.
class TeamSize {
 public:
  /// Up to `maximum` threads (1 when `maximum` is below 1); starts at `maximum`.
  explicit TeamSize(int maximum = 1);

  /// Forgets every timing and starts again at `maximum` threads: the work per iteration changed.
  void reset(int maximum);

  /// Before the first iteration recorded since reset(): starts at the largest size that fits the cores this process
  /// could have used lately (`availableCores`: the idle ones and its own; MachineIdleCores::availableSinceMark), so
  /// that beside a busy process a fresh solve does not first time every thread against a taken core. Later, more
  /// threads are tried as usual once a core is idle. No effect once an iteration was recorded.
  void startWithin(double availableCores);

  /// Asks `probe` (not owned; null: never asked) whether a core is idle before trying more threads.
  void setIdleCoresProbe(IdleCoresProbe* probe) { idle_ = probe; }

  /// The most threads it chooses.
  int maximum() const { return sizes_.front(); }

  /// The team size for the next iteration: the pinned one while a PinnedTeamSize lives on this thread.
  int next() const;

  /// An iteration ran on `team` threads in `milliseconds`, its threads running `cpuShare` of that time each on
  /// average (TeamClock::share; 0 when unknown, which lets fewer threads be tried as if cores were lost). Pass only
  /// iterations of the same work. The first one or two after a change of size are not counted. Ignored while a
  /// PinnedTeamSize lives on this thread: a pinned team says nothing of the choice.
  void record(int team, double milliseconds, double cpuShare);

 private:
  /// The timings of one team size: the last few, newest at `count % kKept`, with their CPU shares.
  struct Samples {
    static constexpr std::size_t kKept = 6;
    std::array<double, kKept> ms{};
    std::array<double, kKept> cpuShare{};
    std::size_t count = 0;
    void add(double milliseconds, double share) {
      cpuShare[count % kKept] = share;
      ms[count++ % kKept] = milliseconds;
    }
    /// The mean of the kept timings (of those there are, when fewer), the slowest left out of four or more.
    double estimate() const;
    /// Whether the kept iterations' threads ran, on average, well short of the wall time (other work had cores).
    bool losingCores() const;
  };

  /// Times the size sizes_[index] next, from fresh timings.
  void explore(int index);
  /// After an exploration: the fastest size becomes the current one.
  void decide();
  /// The next size to explore beside the current one (alternating between the smaller and the larger neighbour;
  /// never the smaller while the current size has its cores, nor the larger while no core is idle), or −1 when
  /// there is none to explore now.
  int neighbour();
  /// Whether more threads may be tried now: the machine had an idle core since the last exploration (or no probe).
  bool coreIdle();
  /// Whether sizes_ has an entry `index`.
  bool exists(int index) const;

  std::vector<int> sizes_;        ///< The candidate team sizes, largest first.
  std::vector<Samples> samples_;  ///< Aligned with sizes_.
  int current_ = 0;               ///< Index into sizes_ of the chosen size.
  int lastIndex_ = 0;             ///< Index of the size of the iteration recorded last.
  int unsettledLeft_ = 0;         ///< Iterations still not counted since the size changed.
  int exploring_ = -1;            ///< Index of the size being timed instead, or −1.
  int exploreLeft_ = 0;           ///< Iterations still to time at exploring_.
  int sinceExplored_ = 0;         ///< Iterations at current_ since the last exploration ended.
  int period_ = 0;                ///< Iterations at current_ between two explorations.
  bool towardsFewer_ = true;      ///< Which neighbour neighbour() gives next.
  IdleCoresProbe* idle_ = nullptr;
};

/// While it lives, every TeamSize asked on the thread that made it chooses `threads` (at most its maximum) for every
/// iteration instead of timing, as omp_set_num_threads sets OpenMP's team of the calling thread: for a caller that
/// must know the team (a test comparing one team with another). Restores the previous pin (or none) at the end.
class PinnedTeamSize {
 public:
  /// Pins `threads` (at least 1).
  explicit PinnedTeamSize(int threads);
  ~PinnedTeamSize();
  PinnedTeamSize(const PinnedTeamSize&) = delete;
  PinnedTeamSize& operator=(const PinnedTeamSize&) = delete;

 private:
  int previous_;
};

}  // namespace arap
