#pragma once
// How far an iterate is from the settled shape, the fixed point of the local/global map, which the iteration only
// approaches. Near it the plain map contracts the error by its Jacobian J, whose largest eigenvalue ρ < 1 sets the
// pace; a plain step r then leaves the error at about |r|·ρ/(1 − ρ) (the sum of the steps still to come).

#include <array>

namespace arap {

class SettlingEstimate {
 public:
  // Forgets every observed rate (the map changed: another constrained set or other settings).
  void clear();

  // Records one observation of the plain map's contraction rate (a ratio of successive plain steps, or the
  // Rayleigh-Ritz rate of the accelerated steps). A rate that is not below 1 (the iteration is not contracting
  // there, as far from the settled shape, where the energy need not be convex) makes the estimate unusable for the
  // next kWindow iterations.
  void observe(double rate);

  // Marks the end of an iteration (observed or not: short steps are not).
  void endIteration();

  // The rate assumed now: the largest of the last kWindow contracting observations, or kPriorRate before any;
  // the non-contracting rate itself while one blocks the estimate.
  double rate() const;

  // The estimated distance to the settled shape of the result of a plain step of length `step` (the largest
  // distance a vertex moved); infinite while the rate is not below 1.
  double afterPlainStep(double step) const;

  // Assumed before anything was observed: slow, so that no first step looks settled unless it is tiny.
  static constexpr double kPriorRate = 0.999;

 private:
  // Observations kept, and iterations a non-contracting one blocks the estimate: enough to hold the slowest rate
  // the accelerated steps show, which changes from one to the next, and few enough to follow the iteration.
  static constexpr int kWindow = 32;
  std::array<double, kWindow> rates_{};
  int count_ = 0;
  int next_ = 0;
  double blocking_ = 0;               // The latest non-contracting rate.
  int sinceBlocking_ = kWindow;       // Iterations since it was observed.
};

}  // namespace arap
