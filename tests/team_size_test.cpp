// TeamSize, the choice of each iteration's threads from the iterations' timings, and TeamClock, which tells it
// whether the threads had their cores; and the solver's promise that the choice never changes a result.

#include "team_size.h"

#include <gtest/gtest.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "arap/primitive_meshes.h"
#include "arap/solver.h"
#include "team_clock.h"

namespace arap {
namespace {

// The CPU share of a team of more than one thread that is losing cores to other work, and of one that is not.
constexpr double kLosingCores = 0.4;
constexpr double kOwnCores = 0.97;

// Runs `iterations` iterations through `teams`, each taking `milliseconds(team, k)` with its threads running
// `cpuShare(team, k)` of it; returns the teams chosen. By default a team of more than one thread is losing cores
// (one thread never is), so that the timings alone decide.
std::vector<int> run(
    TeamSize& teams, int iterations, const std::function<double(int team, int k)>& milliseconds,
    const std::function<double(int team, int k)>& cpuShare = [](int team, int) {
      return team > 1 ? kLosingCores : 1.0;
    }) {
  std::vector<int> chosen;
  for (int k = 0; k < iterations; ++k) {
    const int team = teams.next();
    chosen.push_back(team);
    teams.record(team, milliseconds(team, k), cpuShare(team, k));
  }
  return chosen;
}

// How many of chosen[from], ..., chosen[to − 1] (to the end by default) are `team`.
int countOf(const std::vector<int>& chosen, int team, std::size_t from = 0, std::size_t to = SIZE_MAX) {
  const auto end = static_cast<std::ptrdiff_t>(std::min(to, chosen.size()));
  const auto begin = std::min(static_cast<std::ptrdiff_t>(from), end);
  return static_cast<int>(std::count(chosen.begin() + begin, chosen.begin() + end, team));
}

// Where each run of iterations on `team` starts in `chosen` (after iterations on other sizes, or at the start).
std::vector<int> runsOf(const std::vector<int>& chosen, int team) {
  std::vector<int> starts;
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    if (chosen[k] == team && (k == 0 || chosen[k - 1] != team)) starts.push_back(static_cast<int>(k));
  }
  return starts;
}

// The first iteration from which `chosen` runs on `team` at least twice in a row, at or after `from`; −1 if none.
int switchTo(const std::vector<int>& chosen, int team, std::size_t from = 0) {
  for (std::size_t k = from; k + 1 < chosen.size(); ++k) {
    if (chosen[k] == team && chosen[k + 1] == team) return static_cast<int>(k);
  }
  return -1;
}

// Once a size is chosen, the share of the iterations that still run on it: the others time a neighbour now and then,
// rarely, whatever the gaps between two timings are tuned to.
constexpr double kSettledShare = 0.85;
// How soon "at once" is: a few iterations to see the change in the timings, far fewer than the tens between two
// routine timings of a neighbour.
constexpr int kPromptly = 10;

// Whether chosen[from], ..., chosen[to − 1] ran on `team` for at least kSettledShare of the iterations.
::testing::AssertionResult settledOn(const std::vector<int>& chosen, int team, std::size_t from, std::size_t to) {
  const int on = countOf(chosen, team, from, to);
  if (on >= kSettledShare * static_cast<double>(to - from)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << on << " of iterations " << from << " to " << to << " ran on " << team;
}

TEST(TeamSize, StaysOnEveryThreadWhenThatIsFastestAndRarelyTriesFewer) {
  TeamSize teams(2);
  EXPECT_EQ(teams.next(), 2);
  const auto chosen = run(teams, 400, [](int team, int) { return team == 2 ? 14.0 : 22.0; });
  // It tries one thread (the threads are losing cores), keeps checking to the end, and mostly stays on two.
  const std::vector<int> tries = runsOf(chosen, 1);
  ASSERT_GE(tries.size(), 3u);
  EXPECT_GE(tries.back(), 200);
  EXPECT_TRUE(settledOn(chosen, 2, 100, 400));
  // Ever more rarely while one thread keeps being slower: the gaps between two tries never shrink, and grow.
  for (std::size_t t = 2; t < tries.size(); ++t) {
    EXPECT_GE(tries[t] - tries[t - 1], tries[t - 1] - tries[t - 2]) << "try " << t;
  }
  EXPECT_GT(tries.back() - tries[tries.size() - 2], tries[1] - tries[0]);
}

TEST(TeamSize, MovesToOneThreadWhenAnotherProcessTakesACore) {
  TeamSize teams(2);
  // Idle for 200 iterations, then beside a busy process for 300: two threads 33 ms, one 22 ms.
  const auto chosen =
      run(teams, 500, [](int team, int k) { return k < 200 ? (team == 2 ? 14.0 : 22.0) : (team == 2 ? 33.0 : 22.0); });
  EXPECT_TRUE(settledOn(chosen, 2, 100, 200));
  // It moves, and for good: most of the busy time on one thread.
  const int switched = switchTo(chosen, 1, 200);
  ASSERT_GE(switched, 0);
  EXPECT_TRUE(settledOn(chosen, 1, 300, 500));
  // And back once the machine is idle again.
  const auto after = run(teams, 300, [](int team, int) { return team == 2 ? 14.0 : 22.0; });
  EXPECT_GE(switchTo(after, 2), 0);
  EXPECT_TRUE(settledOn(after, 2, 100, 300));
}

TEST(TeamSize, NeverTriesFewerThreadsWhileTheyHaveTheirCores) {
  TeamSize teams(2);
  // An idle machine: two threads each run 0.97 of the iteration. Timing one thread would only cost (22 ms against 14).
  const auto chosen = run(
      teams, 300, [](int team, int) { return team == 2 ? 14.0 : 22.0; }, [](int, int) { return kOwnCores; });
  EXPECT_EQ(countOf(chosen, 1), 0);
  // Nor when an iteration is slow for another reason (the early recheck against one thread's timings is gated too).
  TeamSize four(4);
  const auto slower = run(
      four, 200, [](int team, int k) { return k < 50 ? 40.0 / team : 80.0 / team; },
      [](int, int) { return kOwnCores; });
  EXPECT_EQ(countOf(slower, 2) + countOf(slower, 1), 0);
}

TEST(TeamSize, TriesFewerThreadsAsSoonAsTheyLoseCores) {
  TeamSize teams(2);
  // Idle for 100 iterations, then a busy process takes a core: two threads run 0.4 of their 33 ms, one thread 22 ms.
  const auto milliseconds = [](int team, int k) {
    return k < 100 ? (team == 2 ? 14.0 : 22.0) : (team == 2 ? 33.0 : 22.0);
  };
  const auto share = [](int team, int k) { return team == 1 ? 1.0 : k < 100 ? kOwnCores : kLosingCores; };
  const auto chosen = run(teams, 160, milliseconds, share);
  EXPECT_EQ(countOf(chosen, 1, 0, 100), 0);
  const int switched = switchTo(chosen, 1, 100);
  ASSERT_GE(switched, 0);
  EXPECT_LE(switched - 100, kPromptly);
  EXPECT_TRUE(settledOn(chosen, 1, static_cast<std::size_t>(switched), 160));
}

// A machine whose idle cores the test sets.
class FakeIdleCores final : public IdleCoresProbe {
 public:
  void mark() override { ++marks; }
  std::optional<double> sinceMark() const override { return idle; }
  std::optional<double> idle = 0.0;
  int marks = 0;
};

TEST(TeamSize, TriesMoreThreadsOnlyOnceACoreIsIdle) {
  TeamSize teams(2);
  FakeIdleCores machine;
  teams.setIdleCoresProbe(&machine);
  // Beside a busy process (two threads lose a core: 33 ms, one thread 22 ms), with no core idle: once on one
  // thread, two are never timed again, where without the probe they are now and then.
  const auto busy = [](int team, int) { return team == 2 ? 33.0 : 22.0; };
  const auto share = [](int team, int) { return team == 1 ? 1.0 : kLosingCores; };
  const auto chosen = run(teams, 300, busy, share);
  const int switched = switchTo(chosen, 1);
  ASSERT_GE(switched, 0);
  EXPECT_EQ(countOf(chosen, 2, static_cast<std::size_t>(switched)), 0);
  EXPECT_GT(machine.marks, 0);
  TeamSize unprobed(2);
  const auto timed = run(unprobed, 300, busy, share);
  EXPECT_GT(countOf(timed, 2, static_cast<std::size_t>(switchTo(timed, 1))), 0);
  // Too soon to tell: still not.
  machine.idle.reset();
  EXPECT_EQ(countOf(run(teams, 100, busy, share), 2), 0);
  // The busy process ends: a core is idle, two threads are timed, found faster and kept.
  machine.idle = 1.0;
  const auto idle = run(
      teams, 300, [](int team, int) { return team == 2 ? 14.0 : 22.0; },
      [](int team, int) { return team == 1 ? 1.0 : kOwnCores; });
  EXPECT_TRUE(settledOn(idle, 2, 100, 300));
}

TEST(TeamSize, AFreshSolveStartsWithinTheCoresThisProcessCouldUse) {
  // Beside a busy process (about one core of two for us): one thread from the first iteration; with a core idle too,
  // two; on eight cores with five for us, four.
  TeamSize teams(2);
  teams.startWithin(1.1);
  EXPECT_EQ(teams.next(), 1);
  teams.startWithin(1.7);
  EXPECT_EQ(teams.next(), 2);
  TeamSize many(8);
  many.startWithin(5.0);
  EXPECT_EQ(many.next(), 4);
  many.startWithin(0.2);
  EXPECT_EQ(many.next(), 1);
  // Once an iteration was timed the timings decide, not the probe (two threads that had their cores stay); reset()
  // starts over.
  teams.record(2, 14.0, kOwnCores);
  teams.startWithin(0.2);
  EXPECT_EQ(teams.next(), 2);
  teams.reset(2);
  teams.startWithin(0.2);
  EXPECT_EQ(teams.next(), 1);
}

TEST(TeamSize, IgnoresASingleSlowIteration) {
  // Two threads are faster, but one of their iterations is interrupted: it changes no choice (no check of one thread
  // follows it), against the same run without the interruption.
  for (const int slow : {40, 100, 200}) {
    SCOPED_TRACE(slow);
    TeamSize teams(2), calm(2);
    const auto chosen =
        run(teams, 300, [&](int team, int k) { return team == 1 ? 22.0 : (k == slow ? 90.0 : 14.0); });
    const auto expected = run(calm, 300, [](int team, int) { return team == 1 ? 22.0 : 14.0; });
    ASSERT_EQ(chosen[static_cast<std::size_t>(slow)], 2);  // It hit two threads.
    EXPECT_EQ(chosen, expected);
  }
}

TEST(TeamSize, HalvesTowardsOneOnMoreCores) {
  TeamSize teams(8);
  // Two cores free of eight: four threads and more wait; two are the fastest.
  const auto chosen = run(teams, 300, [](int team, int) { return team == 2 ? 10.0 : team == 1 ? 16.0 : 25.0; });
  EXPECT_TRUE(settledOn(chosen, 2, 100, 300));
}

TEST(TeamSize, ClimbsBackToEveryCoreWhenTheMachineIsIdleAgain) {
  TeamSize teams(8);
  // Six of eight cores busy for 200 iterations (two threads are the fastest), then an idle machine.
  const auto chosen = run(teams, 600, [](int team, int k) {
    if (k < 200) return team == 2 ? 10.0 : team == 1 ? 16.0 : 25.0;
    return 32.0 / team + 1.0;
  });
  EXPECT_TRUE(settledOn(chosen, 2, 100, 200));
  // 2 → 4 → 8, one step after another.
  const int onFour = switchTo(chosen, 4, 200);
  ASSERT_GE(onFour, 0);
  EXPECT_GE(switchTo(chosen, 8, 200), onFour);
  EXPECT_TRUE(settledOn(chosen, 8, 400, 600));
}

TEST(TeamSize, AFirstSlowIterationDoesNotKeepItOnOneThreadForLong) {
  // The process's first iteration on two threads waits for cores still busy with what ran before: a short solve
  // (tens of iterations) spends most of its second half on two threads again.
  TeamSize teams(2);
  const auto chosen = run(teams, 40, [](int team, int k) { return k == 0 ? 33.0 : team == 2 ? 1.9 : 3.6; });
  EXPECT_TRUE(settledOn(chosen, 2, 20, 40));
}

TEST(TeamSize, OneAllowedThreadIsAlwaysOne) {
  TeamSize teams(1);
  const auto chosen = run(teams, 50, [](int, int k) { return 10.0 + k; });
  EXPECT_EQ(countOf(chosen, 1), 50);
  teams.reset(0);
  EXPECT_EQ(teams.maximum(), 1);
}

TEST(TeamSize, APinnedTeamSizeIsChosenUntilItEnds) {
  // The more threads, the slower, and losing their cores: unpinned, it would soon move to one thread.
  const auto slow = [](int team, int) { return 10.0 * team; };
  TeamSize teams(4);
  {
    const PinnedTeamSize pinned(2);
    EXPECT_EQ(countOf(run(teams, 100, slow), 2), 100);
    {
      const PinnedTeamSize larger(8);  // At most the maximum; the inner pin wins while it lives.
      EXPECT_EQ(teams.next(), 4);
    }
    EXPECT_EQ(teams.next(), 2);
  }
  // The pinned iterations were not timed: from there it chooses as one that never saw them.
  TeamSize fresh(4);
  EXPECT_EQ(run(teams, 100, slow), run(fresh, 100, slow));
  EXPECT_TRUE(settledOn(run(teams, 100, slow), 1, 50, 100));
}

#ifdef _OPENMP
// Restores OpenMP's thread count of this thread at the end of a test.
class ThreadCount {
 public:
  explicit ThreadCount(int threads) : previous_(omp_get_max_threads()) { omp_set_num_threads(threads); }
  ~ThreadCount() { omp_set_num_threads(previous_); }
  ThreadCount(const ThreadCount&) = delete;
  ThreadCount& operator=(const ThreadCount&) = delete;

 private:
  int previous_;
};

// Runs on the calling thread until its own CPU clock has advanced `seconds`.
void spinFor(double seconds) {
  const auto now = [] {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  const double end = now() + seconds;
  while (now() < end) {
  }
}

TEST(TeamClock, CountsTheCpuTimeOfTheTeamsThreadsOnly) {
  const ThreadCount two(2);
  TeamClock clock;
  // Both threads work 30 ms of CPU: at most the whole wall time each.
  clock.start(2);
#pragma omp parallel num_threads(2)
  spinFor(0.03);
  const double working = clock.share();
  EXPECT_GT(working, 0.0);
  EXPECT_LE(working, 1.05);
  // One works while the other sleeps: at most about half, whatever else the machine runs.
  clock.start(2);
#pragma omp parallel num_threads(2)
  {
    if (omp_get_thread_num() == 0) {
      spinFor(0.03);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
    }
  }
  EXPECT_LT(clock.share(), 0.55);
}

// A machine whose clock and samples a test makes up: the clock stands where the test put it last, and each read
// gives the next sample, taken at that time (the last one again once they run out).
class MadeUpMachine {
 public:
  // From now on the clock reads `ms` milliseconds after the start.
  void at(int ms) { now_ = std::chrono::steady_clock::time_point() + std::chrono::milliseconds(ms); }
  // The next read: `cores` cores, `ticks` idle of total since boot (nothing: unreadable), this process having run
  // `cpuSeconds`.
  void add(double cores, std::optional<MachineSample::Ticks> ticks, double cpuSeconds) {
    MachineSample sample;
    sample.cores = cores;
    sample.ticks = ticks;
    sample.processCpuSeconds = cpuSeconds;
    samples_.push_back(sample);
  }
  MachineIdleCores::Source source() {
    return [this] {
      MachineSample sample = samples_[std::min(read_++, samples_.size() - 1)];
      sample.wall = now_;
      return sample;
    };
  }
  MachineIdleCores::Clock clock() {
    return [this] { return now_; };
  }
  std::size_t reads() const { return read_; }

 private:
  std::chrono::steady_clock::time_point now_;
  std::vector<MachineSample> samples_;
  std::size_t read_ = 0;
};

TEST(MachineIdleCores, ReportsTheIdleShareOfTheCoresBetweenTwoSamples) {
  MadeUpMachine machine;
  MachineIdleCores cores(machine.source(), machine.clock());
  EXPECT_FALSE(cores.availableSinceMark().has_value());  // Never marked.
  EXPECT_EQ(machine.reads(), 0u);                        // ... and nothing read for it.
  machine.at(0);
  machine.add(4, MachineSample::Ticks{1000, 4000}, 5.0);
  cores.mark();
  machine.at(50);  // Within the kernel's ticks: too soon, and nothing read.
  EXPECT_FALSE(cores.sinceMark().has_value());
  EXPECT_FALSE(cores.availableSinceMark().has_value());
  EXPECT_EQ(machine.reads(), 1u);
  machine.at(250);
  machine.add(4, MachineSample::Ticks{1050, 4100}, 5.25);           // 50 of 100 ticks idle, a quarter second of CPU.
  EXPECT_DOUBLE_EQ(cores.sinceMark().value_or(-1), 2.0);            // 4 cores × 50 / 100.
  machine.add(4, MachineSample::Ticks{1050, 4100}, 5.25);
  EXPECT_DOUBLE_EQ(cores.availableSinceMark().value_or(-1), 3.0);   // And one core of its own: 0.25 s in 0.25 s.
  machine.add(4, MachineSample::Ticks{1050, 4100}, 6.0);            // A whole second of CPU in a quarter: capped.
  EXPECT_DOUBLE_EQ(cores.availableSinceMark().value_or(-1), 4.0);   // At most every core.
  machine.at(300);
  machine.add(4, std::nullopt, 6.0);                                // /proc/stat unreadable: every core idle.
  EXPECT_DOUBLE_EQ(cores.sinceMark().value_or(-1), 4.0);
  machine.at(400);
  machine.add(4, MachineSample::Ticks{1000, 4000}, 6.0);            // No tick counted since: nothing to tell.
  EXPECT_FALSE(cores.sinceMark().has_value());
}

TEST(MachineIdleCores, CountsEveryCoreIdleWhenProcStatWasUnreadableAtTheMark) {
  MadeUpMachine machine;
  MachineIdleCores cores(machine.source(), machine.clock());
  machine.at(0);
  machine.add(2, std::nullopt, 0.0);
  cores.mark();
  machine.at(10);
  machine.add(2, MachineSample::Ticks{0, 100}, 0.0);
  EXPECT_DOUBLE_EQ(cores.sinceMark().value_or(-1), 2.0);
}

TEST(MachineIdleCores, ReadsIdleAndIowaitOfEveryStateFromProcStat) {
  // user nice system idle iowait irq softirq steal guest guest_nice: guest time is in user already.
  std::istringstream stat("cpu  10 20 30 40 50 60 70 80 90 100\ncpu0 5 10 15 20 25 30 35 40 45 50\n");
  const std::optional<MachineSample::Ticks> ticks = parseProcStat(stat);
  ASSERT_TRUE(ticks.has_value());
  EXPECT_EQ(ticks->idle, 40 + 50);
  EXPECT_EQ(ticks->total, 10 + 20 + 30 + 40 + 50 + 60 + 70 + 80);
  std::istringstream other("intr 1 2 3 4 5 6 7 8\n"), cut("cpu  10 20 30\n");
  EXPECT_FALSE(parseProcStat(other).has_value());
  EXPECT_FALSE(parseProcStat(cut).has_value());
}

// The CPU time this thread has used, in seconds.
double threadCpu() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

TEST(MachineIdleCores, TellsNothingTooSoonThenSeesThisThreadsCoreBusy) {
  if (!readMachine().ticks) GTEST_SKIP() << "/proc/stat cannot be read here.";
  MachineIdleCores machine;
  machine.mark();
  EXPECT_FALSE(machine.sinceMark().has_value());  // Within the kernel's ticks.
  // This thread busy for 300 ms: whatever else the machine runs, the core it ran on was not idle while it ran.
  const double cpuStart = threadCpu();
  const auto start = std::chrono::steady_clock::now();
  volatile double sink = 0;
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(300)) sink = sink + 1;
  const double ran = (threadCpu() - cpuStart) /
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::optional<double> idle = machine.sinceMark();
  ASSERT_TRUE(idle.has_value());
  // The kernel counts in 10 ms ticks, charging each to what runs at the tick: over 300 ms of a thread that other
  // work preempts now and then, its share of a core can be off by a few ticks in 30, a quarter of a core at most.
  constexpr double kTickSlack = 0.25;
  EXPECT_GE(*idle, 0.0);
  EXPECT_LE(*idle, readMachine().cores - ran + kTickSlack) << "this thread ran " << ran << " of the time";
}

TEST(MachineIdleCores, CountsThisProcesssOwnCpuTimeAsAvailable) {
  MachineIdleCores machine;
  EXPECT_FALSE(machine.availableSinceMark().has_value());  // Never marked.
  machine.mark();
  EXPECT_FALSE(machine.availableSinceMark().has_value());  // Within the kernel's ticks.
  // This thread busy for 200 ms: besides the idle cores, the process used what this thread ran, about one core
  // on a quiet machine, less on a loaded one.
  const double cpuStart = threadCpu();
  const auto start = std::chrono::steady_clock::now();
  volatile double sink = 0;
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(200)) sink = sink + 1;
  const double ran = (threadCpu() - cpuStart) /
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::optional<double> idle = machine.sinceMark();
  const std::optional<double> available = machine.availableSinceMark();
  ASSERT_TRUE(idle.has_value());
  ASSERT_TRUE(available.has_value());
  if (ran < 0.1) GTEST_SKIP() << "The machine gave this thread " << ran << " of a core: too little to tell.";
  // The idle cores and at least this thread's share (the process's own time is counted from the kernel's ticks,
  // the thread's from its clock: a few hundredths apart).
  EXPECT_GE(*available, std::min(*idle + ran, static_cast<double>(std::thread::hardware_concurrency())) - 0.05)
      << "this thread ran " << ran << " of the time";
  EXPECT_LE(*available, static_cast<double>(std::thread::hardware_concurrency()) + 1e-9);
}

TEST(TeamSize, TheSolversResultDoesNotDependOnTheThreadsItRanOn) {
  // A bar large enough for every parallel loop and the parallel solve. One solver is factored for two threads and
  // iterates on two (pinned: a busy machine would have the chooser pick one); the other is factored and iterates
  // on one, as under OMP_NUM_THREADS=1, so that neither the factorization's nor the solves' split of the work may
  // follow the threads.
  const MeshData bar = makeBox({1, 5, 1}, {24, 120, 24});
  Constraints constraints;
  HandleGroup top;
  for (int v = 0; v < bar.positions.rows(); ++v) {
    if (bar.positions(v, 1) <= 0.1) constraints.stable.push_back(v);
    if (bar.positions(v, 1) >= 4.9) top.vertices.push_back(v);
  }
  top.motion.linear = HandleMotion::rotationAboutAxis({0, 0, 1}, 45);
  top.motion.translation = Eigen::Vector3d(1, 0, 0);
  constraints.handles.push_back(top);
  for (const Acceleration acceleration : {Acceleration::None, Acceleration::Lbfgs, Acceleration::Anderson}) {
    for (const Energy energy : {Energy::Spokes, Energy::SpokesAndRims, Energy::Elements, Energy::SmoothedRotations}) {
      // The smoothed rotations' lbfgs runs Anderson's mixing; here it runs once more, on an energy L-BFGS accelerates.
      if (acceleration == Acceleration::Anderson && energy != Energy::SpokesAndRims) continue;
      SCOPED_TRACE(std::string(toString(acceleration)) + " " + std::string(toString(energy)));
      SolverOptions options;
      options.acceleration = acceleration;
      options.energy = energy;
      options.tolerance = 0;
      options.maxIterations = 12;
      const ThreadCount onTwoThreads(2);
      ArapSolver onTwo(bar.positions, bar.triangles, options);
      onTwo.setConstraints(constraints);
      SolveReport two;
      {
        const PinnedTeamSize pinnedToTwo(2);
        two = onTwo.solve();
      }
      std::optional<ArapSolver> onOne;
      SolveReport one;
      {
        const ThreadCount onOneThread(1);
        onOne.emplace(bar.positions, bar.triangles, options);
        onOne->setConstraints(constraints);
        one = onOne->solve();
      }
      ASSERT_EQ(two.perIteration.size(), one.perIteration.size());
      for (std::size_t k = 0; k < one.perIteration.size(); ++k) {
        EXPECT_EQ(two.perIteration[k].threads, 2) << "iteration " << k + 1;
        EXPECT_EQ(one.perIteration[k].threads, 1);
        EXPECT_EQ(one.perIteration[k].energy, two.perIteration[k].energy) << "iteration " << k + 1;
      }
      EXPECT_TRUE(onOne->positions() == onTwo.positions());
      EXPECT_EQ(omp_get_max_threads(), 2);  // The solve gave the caller's setting back.
    }
  }
}
#endif

}  // namespace
}  // namespace arap
