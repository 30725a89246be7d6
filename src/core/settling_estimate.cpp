#include "settling_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arap {

void SettlingEstimate::clear() {
  count_ = 0;
  next_ = 0;
}

void SettlingEstimate::observe(double rate) {
  if (std::isnan(rate)) rate = std::numeric_limits<double>::infinity();
  rates_[next_] = rate;
  next_ = (next_ + 1) % kWindow;
  count_ = std::min(count_ + 1, kWindow);
}

double SettlingEstimate::rate() const {
  if (count_ == 0) return kPriorRate;
  return std::max(0.0, *std::max_element(rates_.begin(), rates_.begin() + count_));
}

double SettlingEstimate::afterPlainStep(double step) const {
  const double rho = rate();
  if (!(rho < 1)) return std::numeric_limits<double>::infinity();
  return step * rho / (1 - rho);
}

}  // namespace arap
