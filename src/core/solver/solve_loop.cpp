// ArapSolver::solve(): the local/global iteration from the current positions, plain or accelerated (by L-BFGS, or by
// Anderson on the rotations), and the estimate of how far each iterate is from the settled shape, on which
// "converged" rests.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "anderson.h"
#include "arap/errors.h"
#include "arap/solver.h"
#include "fixed_order_sum.h"
#include "lbfgs.h"
#include "solver_impl.h"
#include "team_clock.h"

namespace arap {
namespace {

// Step pairs the L-BFGS direction remembers: on the hard cases of src/bench/scenes, 8 needed 10-30% fewer iterations
// to settle than 5, and 12 no fewer than 8.
constexpr int kLbfgsHistory = 8;

// How much an Anderson step of the smoothed rotations may raise the energy, relative to it, when it shrinks the
// rotations' residual (see andersonStep): far more than the 1e-9 by which the map's fixed point misses the energy's
// minimum, far less than the rises of the steps that overshoot early on (1e-4 to 1e-1 on the survey's cases).
constexpr double kSmoothedRiseAllowed = 1e-6;

// Differences the Anderson mixing remembers: on the survey's bar, cylinder and cactus with the smoothed rotations, 3
// needed up to 65% more iterations to settle than 6, and 10 or 16 no fewer.
constexpr int kAndersonHistory = 6;

// Sufficient decrease of the line search (Armijo's constant), and how many times it may halve the step.
constexpr double kArmijo = 1e-4;
constexpr int kLineSearchHalvings = 4;

// Energies that differ by less than this fraction are equal to round-off: summed over every edge, the energy carries
// a relative error far below it, and a step that "raises" it by less is no rise.
constexpr double kEnergyRoundOff = 1e-12;

// Steps shorter than these fractions of the diagonal say nothing about the contraction rate. The rotation fit is
// exact to about 1e-13, which puts that much noise on every gradient and step: the ratio of two plain steps is
// still good to 1e-4 at 1e-9, but the Rayleigh-Ritz rate must resolve 1 − ρ, as small as 1e-4, from gradient
// changes of single-precision pairs, and needs steps a hundred times longer (shorter ones gave rates above 1).
constexpr double kShortestPlainStep = 1e-9;
constexpr double kShortestAcceleratedStep = 1e-7;

// out = A·x − b for the symmetric A (n by n) and x, b (n by 3): column i of A is row i, so each row is one gather.
void multiplySymmetricMinus(const Eigen::SparseMatrix<double>& A, const Eigen::MatrixX3d& x, const Eigen::MatrixX3d& b,
                            Eigen::MatrixX3d& out) {
  const auto n = static_cast<int>(A.cols());
  out.resize(n, 3);
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
#pragma omp parallel for schedule(static) if (n >= kParallelThreshold)
  for (int i = 0; i < n; ++i) {
    double sum0 = 0, sum1 = 0, sum2 = 0;
    for (int p = outer[i]; p < outer[i + 1]; ++p) {
      const int j = inner[p];
      sum0 += value[p] * x(j, 0);
      sum1 += value[p] * x(j, 1);
      sum2 += value[p] * x(j, 2);
    }
    out(i, 0) = sum0 - b(i, 0);
    out(i, 1) = sum1 - b(i, 1);
    out(i, 2) = sum2 - b(i, 2);
  }
}

// Rows of a step whose squared lengths one thread sums in order: a part of sizeOf's fixedOrderSum.
constexpr int kStepChunk = 1024;

// The size of a step s (#free by 3) that the L-BFGS history did not measure: the largest vertex move, Σ|s_i|²
// (fixedOrderSum: the same bits for any number of threads). `parts` and `largest` are scratch: each part's sum and
// its largest squared move.
LbfgsHistory::StepSize sizeOf(const Eigen::MatrixX3d& x, const Eigen::MatrixX3d& previous, std::vector<double>& parts,
                              std::vector<double>& largest) {
  const auto n = static_cast<int>(x.rows());
  largest.resize(static_cast<std::size_t>((n + kStepChunk - 1) / kStepChunk));
  const double squared = fixedOrderSum(n, kStepChunk, parts, [&](int chunk, int first, int end) {
    double sum = 0, most = 0;
    for (int r = first; r < end; ++r) {
      const double length = (x.row(r) - previous.row(r)).squaredNorm();
      most = std::max(most, length);
      sum += length;
    }
    largest[chunk] = most;
    return sum;
  });
  double farthest = 0;
  for (const double most : largest) farthest = std::max(farthest, most);
  return {std::sqrt(farthest), squared};
}

// The step sizes of the accelerated iteration shrink roughly geometrically: the largest of the last few ratios of
// successive steps predicts what the steps still to come add up to.
class AcceleratedSteps {
 public:
  void clear() { count_ = 0; }

  // The estimated distance to the settled shape after a step of this size (infinite until three steps were seen).
  double afterStep(const LbfgsHistory::StepSize& step) {
    const double norm = std::sqrt(step.squaredNorm);
    if (count_ > 0) ratios_[(count_ - 1) % ratios_.size()] = norm / previous_;
    previous_ = norm;
    ++count_;
    if (count_ < 3) return std::numeric_limits<double>::infinity();
    const auto used = static_cast<std::ptrdiff_t>(std::min<std::size_t>(count_ - 1, ratios_.size()));
    const double q = *std::max_element(ratios_.begin(), ratios_.begin() + used);
    return q < 1 ? step.largestMove * q / (1 - q) : std::numeric_limits<double>::infinity();
  }

 private:
  std::array<double, 4> ratios_{};
  std::size_t count_ = 0;
  double previous_ = 0;
};

// The threads OpenMP gives this thread's parallel regions for as long as it lives, restored to what they were (the
// caller's setting, the most TeamSize may choose) at the end.
class ThreadLimit {
 public:
  ThreadLimit() {
#ifdef _OPENMP
    allowed_ = omp_get_max_threads();
#endif
  }
  ~ThreadLimit() { set(allowed_); }
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

  int allowed() const { return allowed_; }
  void set(int threads) const {
#ifdef _OPENMP
    omp_set_num_threads(threads);
#else
    (void)threads;
#endif
  }

 private:
  int allowed_ = 1;
};

// The threads of one solve's iterations: TeamSize (the solver's `teams`) chooses each iteration's team from the
// timings of like iterations, within what OpenMP allowed when the solve started, which is restored at the end.
class IterationTeams {
 public:
  // Readies `impl`'s TeamSize for a solve, and sets the team of the work before the first iteration.
  explicit IterationTeams(ArapSolver::Impl& impl) : teams_(impl.teams) {
    teams_.setIdleCoresProbe(&impl.idleCores);
    if (teams_.maximum() != limit_.allowed()) teams_.reset(limit_.allowed());
    if (const auto available = impl.beforeSolve.availableSinceMark()) teams_.startWithin(*available);
    limit_.set(teams_.next());
  }

  // Sets the team of the next iteration and starts its clocks; returns its size.
  int startIteration() {
    const int team = teams_.next();
    limit_.set(team);
    clock_.start(team);
    return team;
  }

  // The iteration started last took `milliseconds` on `team` threads. Pass only like iterations.
  void record(int team, double milliseconds) { teams_.record(team, milliseconds, clock_.share()); }

 private:
  TeamSize& teams_;
  const ThreadLimit limit_;
  TeamClock clock_;
};

// dE/dx over Lff·x − b for `energy` (see SolveLoop's constructor).
double gradientScaleOf(Energy energy) {
  switch (energy) {
    case Energy::Spokes:
    case Energy::SmoothedRotations:
      return 4.0;
    case Energy::Elements:
      return 2.0;
    case Energy::SpokesAndRims:
      break;
  }
  return 6.0;
}

// One solve: the iterate x (the free vertices, #free by 3, in the solver's numbering), its energy, and what the
// acceleration and the settling estimate keep from step to step.
class SolveLoop {
 public:
  SolveLoop(ArapSolver::Impl& impl, const SolverOptions& options, Positions& positions)
      : impl_(impl),
        options_(options),
        positions_(positions),
        freeCount_(static_cast<int>(impl.freeVertices.size())),
        tolerance_(options.tolerance * impl.diagonal),
        // The smoothed rotations are the iteration's state, not a function of x, so L-BFGS, which sees only x and
        // the energy's gradient there, has nothing to work on: Anderson mixes them instead.
        lbfgs_(options.acceleration == Acceleration::Lbfgs && options.energy != Energy::SmoothedRotations),
        anderson_(options.acceleration == Acceleration::Anderson ||
                  (options.acceleration == Acceleration::Lbfgs && options.energy == Energy::SmoothedRotations)),
        accelerated_(lbfgs_ || anderson_),
        // L-BFGS works on the energy's gradient up to its constant factor, ∇ = Lff·x − b: each edge is fitted by two
        // (spokes, and the smoothed rotations, whose pull does not depend on x) or three (spokes-and-rims) rotations,
        // or once per triangle it lies in (elements), so dE/dx = 4∇, 6∇ or 2∇.
        gradientScale_(gradientScaleOf(options.energy)) {}

  SolveReport run(const IterationCallback& onIteration);

 private:
  // Takes x from the solver's current positions, with its energy (and for L-BFGS its gradient); returns the work
  // done, which counts towards the first iteration.
  IterationStats start();
  // One iteration's step from x: accelerated when it may be, plain otherwise (or when the accelerated one fails).
  // Then x is the new iterate, trial_ the previous one, energy_ the new energy.
  void step(IterationStats& stats, int iteration);
  // The size of the step just taken (for L-BFGS, recorded in its history), with the contraction rate it shows.
  LbfgsHistory::StepSize measureStep(IterationStats& stats);
  // From the step just taken: the estimated distance to the settled shape, and whether the next step is a plain one
  // that checks it.
  void estimateSettledDistance(IterationStats& stats, const LbfgsHistory::StepSize& size);
  // Writes x into the caller's positions.
  void scatterIterate();
  // Whether an iteration's timing is like the others' (what TeamSize compares): not the first (it does the work
  // before the first step too), not a plain step of the accelerated iteration (a check, or after a failed
  // direction), not one that backtracked.
  bool timedLikeTheOthers(int iteration, const IterationStats& stats) const {
    return iteration > 1 && stats.plainStep == !accelerated_ && stats.backtracks == 0;
  }
  // The plain step from x into trial_ (the global step for the rotations of x), and its energy.
  double plainStep(IterationStats& stats, int iteration);
  // The L-BFGS step from x into trial_, with a backtracking line search, and its energy; nullopt when it fails.
  std::optional<double> acceleratedStep(IterationStats& stats, int iteration);
  // The Anderson step: the plain step from the mixed rotations, or when that raises both the energy and the
  // rotations' residual, from the latest rotations with the history forgotten; its energy. Records the rotations it
  // started from and those it fitted.
  double andersonStep(IterationStats& stats, int iteration);
  // The solver's rotations as one array of values (9 per rotation, column-major).
  double* rotationValues() { return impl_.rotations.data()->data(); }
  // After trial_ became x: the right-hand side and gradient there, and the pair for the history.
  LbfgsHistory::StepSize recordAcceleratedStep(IterationStats& stats);
  // Sets the free rows of the solver's current positions, where the local step reads them.
  void placeFree(const Eigen::MatrixX3d& free);
  double localStep(IterationStats& stats);
  void rightHandSide(IterationStats& stats);
  void checkFinite(const Eigen::MatrixX3d& m, int iteration) const;

  ArapSolver::Impl& impl_;
  const SolverOptions& options_;
  Positions& positions_;
  const int freeCount_;
  const double tolerance_;  // Model units.
  const bool lbfgs_;
  const bool anderson_;
  const bool accelerated_;
  const double gradientScale_;

  Eigen::MatrixX3d x_, trial_;
  std::vector<double> stepParts_, stepLargest_;  // sizeOf's scratch.
  double energy_ = 0;
  std::optional<LbfgsHistory> history_;
  Eigen::MatrixX3d gradient_, previousGradient_, previousRhs_;
  Eigen::VectorXd direction_;
  std::optional<AndersonMixing> mixing_;
  Eigen::VectorXd mixedRotations_;  // The rotations an Anderson step starts from.
  AcceleratedSteps acceleratedSteps_;
  bool checkSettled_ = false;  // Take a plain step next, to measure how far the iterate is from settled.
  // After a check found the iterate not yet settled: check again once the accelerated steps, which shrink with the
  // error, have shrunk by the factor it missed by.
  double checkBelowStep_ = 0;
  double lastAcceleratedStep_ = 0;
  double previousStepSquared_ = 0;
  // Plain steps measured. The first moves the free vertices from where the handles' jump left them, which is no
  // step of the map near its fixed point: its ratio to the second says nothing of the contraction (the smoothed
  // rotations' second step is a thousandth of the first, and the next ones barely shrink).
  int plainSteps_ = 0;
};

void SolveLoop::placeFree(const Eigen::MatrixX3d& free) {
  for (int r = 0; r < freeCount_; ++r) impl_.currentRows.row(impl_.freeVertices[r]) = free.row(r);
}

double SolveLoop::localStep(IterationStats& stats) {
  const auto start = Clock::now();
  const double energy = impl_.localStep(options_.energy, impl_.orderedElements, impl_.restRows, impl_.currentRows,
                                        impl_.rotations, impl_.elementCovariances, impl_.energyParts);
  stats.localMs += millisecondsSince(start);
  return energy;
}

void SolveLoop::rightHandSide(IterationStats& stats) {
  const auto start = Clock::now();
  impl_.formRightHandSide(options_.energy, impl_.orderedElements, impl_.restRows);
  stats.rhsMs += millisecondsSince(start);
}

void SolveLoop::checkFinite(const Eigen::MatrixX3d& m, int iteration) const {
  if (!m.allFinite()) {
    throw NumericalError("The global step produced a position that is not a finite number in iteration " +
                         std::to_string(iteration) + "; the factorization is unusable for these weights.");
  }
}

double SolveLoop::plainStep(IterationStats& stats, int iteration) {
  if (!lbfgs_) rightHandSide(stats);  // L-BFGS formed it with the gradient of x.
  const auto start = Clock::now();
  impl_.backend->solve(impl_.rhs, trial_);
  stats.globalMs += millisecondsSince(start);
  checkFinite(trial_, iteration);
  placeFree(trial_);
  return localStep(stats);
}

std::optional<double> SolveLoop::acceleratedStep(IterationStats& stats, int iteration) {
  auto start = Clock::now();
  const auto applyH0 = [this](const Eigen::VectorXd& in, Eigen::VectorXd& out) {
    impl_.backend->solve(Eigen::Map<const Eigen::MatrixX3d>(in.data(), freeCount_, 3), impl_.solution);
    out = Eigen::Map<const Eigen::VectorXd>(impl_.solution.data(), impl_.solution.size());
  };
  const double gradientDotZ = history_->direction(gradient_.data(), applyH0, direction_);
  const Eigen::Map<const Eigen::MatrixX3d> z(direction_.data(), freeCount_, 3);
  const double slope = -gradientScale_ * gradientDotZ;  // dE/dt along x − t·z
  stats.globalMs += millisecondsSince(start);
  if (!(slope < 0)) {
    if (!std::isfinite(slope)) checkFinite(z, iteration);
    return std::nullopt;
  }
  // Backtracking until the energy falls enough (Armijo); the first trial, t = 1, nearly always does.
  double t = 1;
  for (int tries = 0; tries <= kLineSearchHalvings; ++tries, t *= 0.5) {
    trial_ = x_ - t * z;
    placeFree(trial_);
    const double energy = localStep(stats);
    if (energy <= energy_ + kArmijo * t * slope + kEnergyRoundOff * std::abs(energy_)) return energy;
    ++stats.backtracks;
  }
  return std::nullopt;
}

double SolveLoop::andersonStep(IterationStats& stats, int iteration) {
  const auto values = static_cast<Eigen::Index>(9 * impl_.rotations.size());
  const Eigen::Map<Eigen::VectorXd> rotations(rotationValues(), values);
  stats.plainStep = checkSettled_ || mixing_->size() == 0;
  if (!stats.plainStep) {
    const auto start = Clock::now();
    mixing_->propose(rotationValues());
    stats.globalMs += millisecondsSince(start);
  }
  mixedRotations_ = rotations;
  double energy = plainStep(stats, iteration);
  // A step that raises the energy is refused, but for the smoothed rotations' slight rises that shrink the residual
  // G(z) − z: their sweep pulls each rotation with its own weight, so the map's fixed point is not quite the
  // energy's minimum, and near it the steps towards it raise the energy (by 1e-9 of it on the survey's cactus). The
  // other energies' sweeps minimize the energy exactly: there a step that raises it may be heading for another
  // valley (on data/grid.json, one settled at five times the plain iteration's energy).
  const auto refused = [&] {
    if (energy <= energy_ + kEnergyRoundOff * std::abs(energy_)) return false;
    if (options_.energy != Energy::SmoothedRotations || energy > energy_ + kSmoothedRiseAllowed * std::abs(energy_)) {
      return true;
    }
    return !(mixing_->residualSquared(mixedRotations_.data(), rotationValues()) <= mixing_->latestResidualSquared());
  };
  if (!stats.plainStep && refused()) {
    // The plain step from the rotations the last step fitted, which the history holds as its latest output.
    ++stats.backtracks;
    stats.plainStep = true;
    mixing_->latestOutput(rotationValues());
    mixing_->clear();
    mixedRotations_ = rotations;
    energy = plainStep(stats, iteration);
  }
  const auto start = Clock::now();
  mixing_->record(mixedRotations_.data(), rotationValues());
  stats.globalMs += millisecondsSince(start);
  return energy;
}

LbfgsHistory::StepSize SolveLoop::recordAcceleratedStep(IterationStats& stats) {
  previousRhs_.swap(impl_.rhs);
  rightHandSide(stats);
  const auto start = Clock::now();
  previousGradient_.swap(gradient_);
  multiplySymmetricMinus(impl_.Lff, x_, impl_.rhs, gradient_);
  const LbfgsHistory::StepSize size = history_->record({x_.data(), trial_.data(), gradient_.data(),
                                                        previousGradient_.data(), impl_.rhs.data(),
                                                        previousRhs_.data()});
  stats.globalMs += millisecondsSince(start);
  return size;
}

IterationStats SolveLoop::start() {
  impl_.currentRows = impl_.inOurNumbering(positions_);
  x_.resize(freeCount_, 3);
  trial_.resize(freeCount_, 3);
  for (int r = 0; r < freeCount_; ++r) x_.row(r) = impl_.currentRows.row(impl_.freeVertices[r]);
  IterationStats work;
  energy_ = localStep(work);
  if (lbfgs_) {
    history_.emplace(kLbfgsHistory, 3 * static_cast<Eigen::Index>(freeCount_));
    direction_.resize(3 * static_cast<Eigen::Index>(freeCount_));
    rightHandSide(work);
    const auto start = Clock::now();
    multiplySymmetricMinus(impl_.Lff, x_, impl_.rhs, gradient_);
    work.globalMs += millisecondsSince(start);
  }
  if (anderson_) mixing_.emplace(kAndersonHistory, static_cast<Eigen::Index>(9 * impl_.rotations.size()));
  return work;
}

void SolveLoop::step(IterationStats& stats, int iteration) {
  std::optional<double> newEnergy;
  if (anderson_) {
    newEnergy = andersonStep(stats, iteration);
  } else {
    stats.plainStep = !lbfgs_ || checkSettled_ || history_->size() == 0;
    if (!stats.plainStep) newEnergy = acceleratedStep(stats, iteration);
  }
  if (!newEnergy) {
    // The plain step always descends; when the quasi-Newton direction failed, its history goes.
    if (!stats.plainStep) history_->clear();
    stats.plainStep = true;
    newEnergy = plainStep(stats, iteration);
  }
  x_.swap(trial_);  // trial_ now holds the previous iterate.
  energy_ = *newEnergy;
  stats.energy = energy_;
}

LbfgsHistory::StepSize SolveLoop::measureStep(IterationStats& stats) {
  const LbfgsHistory::StepSize size =
      lbfgs_ ? recordAcceleratedStep(stats) : sizeOf(x_, trial_, stepParts_, stepLargest_);
  stats.maxStep = size.largestMove;
  if (accelerated_ && size.largestMove > kShortestAcceleratedStep * impl_.diagonal) {
    impl_.settling.observe(lbfgs_ ? history_->rayleighRitzRate() : mixing_->contractionRate());
  } else if (!accelerated_ && ++plainSteps_ > 2 && previousStepSquared_ > 0 &&
             size.largestMove > kShortestPlainStep * impl_.diagonal) {
    impl_.settling.observe(std::sqrt(size.squaredNorm / previousStepSquared_));
  }
  previousStepSquared_ = size.squaredNorm;
  impl_.settling.endIteration();
  return size;
}

void SolveLoop::estimateSettledDistance(IterationStats& stats, const LbfgsHistory::StepSize& size) {
  stats.contraction = impl_.settling.rate();
  if (stats.plainStep) {
    stats.settledDistance = impl_.settling.afterPlainStep(stats.maxStep);
    acceleratedSteps_.clear();
    if (checkSettled_ && stats.settledDistance > tolerance_) {
      checkBelowStep_ = lastAcceleratedStep_ * tolerance_ / stats.settledDistance;
    }
    checkSettled_ = false;
  } else {
    stats.settledDistance = acceleratedSteps_.afterStep(size);
    lastAcceleratedStep_ = std::sqrt(size.squaredNorm);
    checkSettled_ =
        checkBelowStep_ > 0 ? lastAcceleratedStep_ <= checkBelowStep_ : stats.settledDistance <= tolerance_;
  }
}

void SolveLoop::scatterIterate() {
#pragma omp parallel for schedule(static) if (freeCount_ >= kParallelThreshold)
  for (int r = 0; r < freeCount_; ++r) positions_.row(impl_.external[impl_.freeVertices[r]]) = x_.row(r);
}

SolveReport SolveLoop::run(const IterationCallback& onIteration) {
  SolveReport report;
  report.settledDistance = std::numeric_limits<double>::infinity();  // Until an iteration estimates it.
  const auto solveStart = Clock::now();
  IterationTeams teams(impl_);
  const IterationStats first = start();
  for (int iteration = 1; iteration <= options_.maxIterations; ++iteration) {
    const auto iterationStart = Clock::now();
    IterationStats stats = iteration == 1 ? first : IterationStats{};
    stats.threads = teams.startIteration();
    step(stats, iteration);
    estimateSettledDistance(stats, measureStep(stats));
    // Only a plain step's estimate is trusted: the accelerated steps' is what schedules the next check.
    report.converged = stats.plainStep && options_.tolerance > 0 && stats.settledDistance <= tolerance_;
    report.settledDistance = stats.settledDistance;
    scatterIterate();
    if (timedLikeTheOthers(iteration, stats)) teams.record(stats.threads, millisecondsSince(iterationStart));
    report.perIteration.push_back(stats);
    report.iterations = iteration;
    const bool keepGoing = !onIteration || onIteration(iteration, stats, positions_);
    if (report.converged || !keepGoing) break;
  }
  report.solveMs = millisecondsSince(solveStart);
  impl_.beforeSolve.mark();
  return report;
}

}  // namespace

IterationSeries seriesOf(const SolveReport& report) {
  IterationSeries series;
  for (const IterationStats& stats : report.perIteration) {
    series.energy.push_back(stats.energy);
    series.maxStep.push_back(stats.maxStep);
    series.settledDistance.push_back(stats.settledDistance);
    series.contraction.push_back(stats.contraction);
    series.plainStep.push_back(stats.plainStep);
    series.threads.push_back(stats.threads);
    series.backtracks.push_back(stats.backtracks);
    series.localMs.push_back(stats.localMs);
    series.rhsMs.push_back(stats.rhsMs);
    series.globalMs.push_back(stats.globalMs);
  }
  return series;
}

SolveReport ArapSolver::solve(const IterationCallback& onIteration) {
  const auto start = Clock::now();
  if (!impl_->domainValid) {
    // Never constrained: every component is held, which gives back the input.
    setConstraints(Constraints{});
  } else if (!impl_->factorValid) {
    refactor();
  }
  if (impl_->freeVertices.empty()) {
    SolveReport report;
    report.converged = true;
    report.solveMs = millisecondsSince(start);
    return report;
  }
  return SolveLoop(*impl_, options_, positions_).run(onIteration);
}

}  // namespace arap
