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

  // Records one observation of the plain map's contraction rate (a ratio of successive plain steps, or the Rayleigh
  // quotient of J along an accelerated step); values outside [0, 1] are kept, and make the estimate unusable until
  // they leave the window.
  void observe(double rate);

  // The rate assumed now: the largest of the last observations, or kPriorRate before any.
  double rate() const;

  // The estimated distance to the settled shape of the result of a plain step of length `step` (the largest
  // distance a vertex moved); infinite when the rate is not below 1.
  double afterPlainStep(double step) const;

  // Assumed before anything was observed: slow, so that no first step looks settled unless it is tiny.
  static constexpr double kPriorRate = 0.999;

 private:
  // Observations kept: enough to smooth the ratio of two steps, few enough to follow the iteration.
  static constexpr int kWindow = 32;
  std::array<double, kWindow> rates_{};
  int count_ = 0;
  int next_ = 0;
};

}  // namespace arap
