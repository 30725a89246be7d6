#include "settling_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arap {

void SettlingEstimate::clear() {
  count_ = 0;
  next_ = 0;
  sinceBlocking_ = kWindow;
}

void SettlingEstimate::observe(double rate) {
  if (!(rate < 1)) {
    blocking_ = std::isnan(rate) ? std::numeric_limits<double>::infinity() : rate;
    sinceBlocking_ = 0;
    return;
  }
  rates_[next_] = std::max(0.0, rate);
  next_ = (next_ + 1) % kWindow;
  count_ = std::min(count_ + 1, kWindow);
}

void SettlingEstimate::endIteration() { sinceBlocking_ = std::min(sinceBlocking_ + 1, kWindow); }

double SettlingEstimate::rate() const {
  if (sinceBlocking_ < kWindow) return blocking_;
  if (count_ == 0) return kPriorRate;
  return *std::max_element(rates_.begin(), rates_.begin() + count_);
}

double SettlingEstimate::afterPlainStep(double step) const {
  const double rho = rate();
  if (!(rho < 1)) return std::numeric_limits<double>::infinity();
  return step * rho / (1 - rho);
}

}  // namespace arap
