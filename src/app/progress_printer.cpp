#include "progress_printer.h"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace arap::app {

void ShownDistance::observe(double estimate, bool plainStep) {
  if (!std::isfinite(estimate)) {
    run_ = 0;  // The rate is not contracting there: what the estimator knew of it starts over.
    return;
  }
  if (++run_ < kReliableRun || !plainStep) return;
  if (!shown_ || estimate < *shown_) shown_ = estimate;
}

ProgressPrinter::ProgressPrinter(std::ostream& out, Mode mode, int maxIterations, Clock clock, std::size_t columns)
    : out_(out), mode_(mode), maxIterations_(maxIterations), clock_(std::move(clock)), columns_(columns) {
  start_ = clock_();
  lastPrinted_ = start_;
}

ProgressPrinter::~ProgressPrinter() { erase(); }

void ProgressPrinter::erase() {
  if (drawnColumns_ > 0) out_ << "\r" << std::string(drawnColumns_, ' ') << "\r" << std::flush;
  drawnColumns_ = 0;
}

ProgressPrinter::Clock ProgressPrinter::steadyClock() {
  return [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  };
}

std::string ProgressPrinter::lineFor(const ProgressSample& sample, double elapsedSeconds) const {
  char energy[32], elapsed[32];
  std::snprintf(energy, sizeof energy, "%.7g", sample.energy);
  std::snprintf(elapsed, sizeof elapsed, "%.1f s", elapsedSeconds);
  std::string distance = "distance from settled not yet known";
  if (const auto shown = distance_.shown()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2g", *shown);
    distance = std::string(text) + " from settled (lowest estimate)";
  }
  return "arap: iteration " + std::to_string(sample.iteration) + "/" + std::to_string(maxIterations_) + ", energy " +
         energy + ", " + distance + ", " + elapsed;
}

void ProgressPrinter::print(const ProgressSample& sample, double now) {
  std::string line = lineFor(sample, now - start_);
  if (mode_ == Mode::Log) {
    out_ << line << "\n" << std::flush;
  } else {
    if (columns_ > 1 && line.size() >= columns_) line.resize(columns_ - 1);  // ASCII only: bytes are columns.
    const std::size_t drawn = line.size();
    if (drawn < drawnColumns_) line += std::string(drawnColumns_ - drawn, ' ');  // Over the longer last line.
    out_ << "\r" << line << std::flush;
    drawnColumns_ = drawn;
  }
  lastPrinted_ = now;
}

void ProgressPrinter::update(const ProgressSample& sample) {
  distance_.observe(sample.settled, sample.plainStep);
  last_ = sample;
  const double now = clock_();
  const double interval = mode_ == Mode::Log ? kLogSeconds : kRedrawSeconds;
  lastWasPrinted_ = now - lastPrinted_ >= interval;
  if (lastWasPrinted_) print(sample, now);
}

void ProgressPrinter::finish(bool converged) {
  if (converged && last_) distance_.settled(last_->settled);
  if (mode_ == Mode::Terminal) {
    erase();
  } else if (last_ && !lastWasPrinted_) {
    print(*last_, clock_());
  }
}

}  // namespace arap::app
