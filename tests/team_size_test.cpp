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

TEST(TeamSize, StaysOnEveryThreadWhenThatIsFastestAndRarelyTriesFewer) {
  TeamSize teams(2);
  EXPECT_EQ(teams.next(), 2);
  const auto chosen = run(teams, 200, [](int team, int) { return team == 2 ? 14.0 : 22.0; });
  // One thread tried at the start (one iteration to change, two timed) and once more soon after (the first timings
  // of a process decide nothing for long), then only after the longest gap: it was far slower.
  EXPECT_EQ(countOf(chosen, 1, 0, 50), 6);
  EXPECT_EQ(countOf(chosen, 1, 20, 60), 0);
  // After the first comparisons, 3 iterations in 51 at most try one thread (one to change, two timed).
  EXPECT_LE(countOf(chosen, 1, 50), 3 * (150 / 51 + 1));
  EXPECT_GE(countOf(chosen, 1, 50), 1);  // It keeps checking.
  EXPECT_EQ(teams.next(), 2);
}

TEST(TeamSize, MovesToOneThreadWhenAnotherProcessTakesACore) {
  TeamSize teams(2);
  // Idle for 100 iterations, then beside a busy process: two threads 33 ms, one 22 ms.
  const auto chosen =
      run(teams, 300, [](int team, int k) { return k < 100 ? (team == 2 ? 14.0 : 22.0) : (team == 2 ? 33.0 : 22.0); });
  // Within 50 iterations of the change (the longest gap between two checks) and for good after it.
  int switched = -1;
  for (int k = 100; k < 300 && switched < 0; ++k) {
    if (chosen[k] == 1 && chosen[k + 1] == 1) switched = k;
  }
  ASSERT_GE(switched, 0);
  EXPECT_LE(switched - 100, 50);
  EXPECT_LE(countOf(chosen, 2, 200), 4 * (100 / 52 + 1));  // Two iterations to change up, two timed.
  // And back once the machine is idle again (within the longest gap and one check: 51 iterations).
  const auto after = run(teams, 100, [](int team, int) { return team == 2 ? 14.0 : 22.0; });
  EXPECT_EQ(after.back(), 2);
  EXPECT_GE(countOf(after, 2, 55), 36);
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
  int switched = -1;
  for (int k = 100; k + 1 < 160 && switched < 0; ++k) {
    if (chosen[k] == 1 && chosen[k + 1] == 1) switched = k;
  }
  ASSERT_GE(switched, 0);
  EXPECT_LE(switched - 100, 6);  // Three iterations to see the lost core in the mean, then the exploration.
  EXPECT_EQ(teams.next(), 1);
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
  // thread, two are never timed again, where they were every 8 to 48 iterations.
  const auto busy = [](int team, int) { return team == 2 ? 33.0 : 22.0; };
  const auto share = [](int team, int) { return team == 1 ? 1.0 : kLosingCores; };
  const auto chosen = run(teams, 300, busy, share);
  EXPECT_EQ(countOf(chosen, 2, 20), 0);
  EXPECT_GT(machine.marks, 0);
  // Too soon to tell: still not.
  machine.idle.reset();
  EXPECT_EQ(countOf(run(teams, 50, busy, share), 2), 0);
  // The busy process ends: a core is idle, two threads are timed, found faster and kept.
  machine.idle = 1.0;
  const auto idle = run(
      teams, 120, [](int team, int) { return team == 2 ? 14.0 : 22.0; },
      [](int team, int) { return team == 1 ? 1.0 : kOwnCores; });
  EXPECT_GE(countOf(idle, 2, 60), 60);
  EXPECT_EQ(teams.next(), 2);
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
  TeamSize teams(2);
  // Two threads are faster, but one of their iterations is interrupted: no check of one thread follows it.
  const auto chosen = run(teams, 120, [](int team, int k) { return team == 1 ? 22.0 : (k == 40 ? 90.0 : 14.0); });
  EXPECT_EQ(countOf(chosen, 1, 41, 60), 0);
  EXPECT_LE(countOf(chosen, 1, 20), 3);
}

TEST(TeamSize, HalvesTowardsOneOnMoreCores) {
  TeamSize teams(8);
  // Two cores free of eight: four threads and more wait; two are the fastest.
  const auto chosen = run(teams, 300, [](int team, int) { return team == 2 ? 10.0 : team == 1 ? 16.0 : 25.0; });
  EXPECT_EQ(teams.next(), 2);
  EXPECT_GE(countOf(chosen, 2, 100), 180);
}

TEST(TeamSize, ClimbsBackToEveryCoreWhenTheMachineIsIdleAgain) {
  TeamSize teams(8);
  // Six of eight cores busy for 150 iterations (two threads are the fastest), then an idle machine.
  const auto chosen = run(teams, 400, [](int team, int k) {
    if (k < 150) return team == 2 ? 10.0 : team == 1 ? 16.0 : 25.0;
    return 32.0 / team + 1.0;
  });
  EXPECT_GE(countOf(chosen, 2, 60, 150), 80);
  // 2 → 4 → 8: a check after the longest gap, then one step after another.
  EXPECT_GE(countOf(chosen, 8, 300, 400), 90);
}

TEST(TeamSize, AFirstSlowIterationDoesNotKeepItOnOneThreadForLong) {
  TeamSize teams(2);
  // The process's first iteration on two threads waits for cores still busy with what ran before.
  const auto chosen = run(teams, 40, [](int team, int k) { return k == 0 ? 33.0 : team == 2 ? 1.9 : 3.6; });
  EXPECT_GE(countOf(chosen, 2, 20, 40), 17);
}

TEST(TeamSize, OneAllowedThreadIsAlwaysOne) {
  TeamSize teams(1);
  const auto chosen = run(teams, 50, [](int, int k) { return 10.0 + k; });
  EXPECT_EQ(countOf(chosen, 1), 50);
  teams.reset(0);
  EXPECT_EQ(teams.maximum(), 1);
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

TEST(MachineIdleCores, TellsNothingTooSoonThenAShareOfTheCores) {
  MachineIdleCores machine;
  machine.mark();
  EXPECT_FALSE(machine.sinceMark().has_value());  // Within the kernel's ticks.
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  const std::optional<double> idle = machine.sinceMark();
  ASSERT_TRUE(idle.has_value());
  EXPECT_GE(*idle, 0.0);
  EXPECT_LE(*idle, static_cast<double>(std::thread::hardware_concurrency()) + 1e-9);
}

TEST(MachineIdleCores, CountsThisProcesssOwnCpuTimeAsAvailable) {
  MachineIdleCores machine;
  EXPECT_FALSE(machine.availableSinceMark().has_value());  // Never marked.
  machine.mark();
  EXPECT_FALSE(machine.availableSinceMark().has_value());  // Within the kernel's ticks.
  // This thread busy for 200 ms: besides the idle cores, the process used about one core itself.
  const auto start = std::chrono::steady_clock::now();
  volatile double sink = 0;
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(200)) sink = sink + 1;
  const std::optional<double> idle = machine.sinceMark();
  const std::optional<double> available = machine.availableSinceMark();
  ASSERT_TRUE(idle.has_value());
  ASSERT_TRUE(available.has_value());
  // Its own share of a core: a loaded test machine may take some of it, never most.
  EXPECT_GE(*available, std::min(*idle + 0.25, static_cast<double>(std::thread::hardware_concurrency())) - 0.05);
  EXPECT_LE(*available, static_cast<double>(std::thread::hardware_concurrency()) + 1e-9);
}

TEST(TeamSize, TheSolversResultDoesNotDependOnTheThreadsItRanOn) {
  // A bar large enough for every parallel loop and the parallel solve, factored for two threads; one solver then
  // iterates on up to two threads (on two from its first iteration when this process had two cores lately; a test
  // machine busy with other tests may give it one throughout), the other on one.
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
  int ranOnTwo = 0;  // Of the four solves that may use two threads.
  for (const Acceleration acceleration : {Acceleration::None, Acceleration::Lbfgs}) {
    for (const Energy energy : {Energy::Spokes, Energy::SpokesAndRims}) {
      SCOPED_TRACE(static_cast<int>(acceleration) * 2 + static_cast<int>(energy));
      SolverOptions options;
      options.acceleration = acceleration;
      options.energy = energy;
      options.tolerance = 0;
      options.maxIterations = 12;
      const ThreadCount factoredOnTwo(2);
      ArapSolver onTwo(bar.positions, bar.triangles, options), onOne(bar.positions, bar.triangles, options);
      onTwo.setConstraints(constraints);
      onOne.setConstraints(constraints);
      const SolveReport two = onTwo.solve();
      SolveReport one;
      {
        const ThreadCount solvedOnOne(1);
        one = onOne.solve();
      }
      ASSERT_EQ(two.perIteration.size(), one.perIteration.size());
      if (std::any_of(two.perIteration.begin(), two.perIteration.end(),
                      [](const IterationStats& stats) { return stats.threads == 2; })) {
        ++ranOnTwo;
      }
      for (std::size_t k = 0; k < one.perIteration.size(); ++k) {
        EXPECT_EQ(one.perIteration[k].threads, 1);
        EXPECT_EQ(one.perIteration[k].energy, two.perIteration[k].energy) << "iteration " << k + 1;
      }
      EXPECT_TRUE(onOne.positions() == onTwo.positions());
      EXPECT_EQ(omp_get_max_threads(), 2);  // The solve gave the caller's setting back.
    }
  }
  if (ranOnTwo == 0) GTEST_SKIP() << "The machine gave no solve a second core: nothing ran on two threads to compare.";
}
#endif

}  // namespace
}  // namespace arap
