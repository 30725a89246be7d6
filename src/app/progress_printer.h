#pragma once
/// The progress of `arap deform`'s iterations on standard error: on a terminal one line rewritten in place; in a
/// pipe or a log a line about once a second and the last one. The clock is injected, so that a test can check the
/// cadence without sleeping.

#include <functional>
#include <optional>
#include <ostream>
#include <string>

namespace arap::app {

/// What the progress line says of the distance from the settled shape. The solver's estimate (|step|·ρ/(1 − ρ),
/// with ρ the slowest contraction rate it saw lately) is optimistic until ρ has been observed over its whole
/// window, rises whenever a slower rate turns up, and is rougher after an accelerated step than after a plain one
/// (the check that "converged" rests on). So it shows nothing until a plain step's estimate comes after
/// kReliableRun finite estimates in a row, and from then on the smallest such estimate: it never rises, it is below
/// the tolerance only once the solve has settled, and an estimate made while the rate was unknown is never shown.
class ShownDistance {
 public:
  /// Iterations in a row with a finite estimate before one is shown: the solver's window of observed rates.
  static constexpr int kReliableRun = 32;

  /// Records the estimate of one iteration (a fraction of the diagonal; infinite or NaN when the solver has none)
  /// and whether it followed a plain local/global step.
  void observe(double estimate, bool plainStep);

  /// The solve settled on `estimate`, the plain step's estimate that "converged" rests on: it is shown from now on,
  /// however short the run before it (it is below every plain step's estimate before it, or the solve would have
  /// stopped there).
  void settled(double estimate) { shown_ = estimate; }

  /// The distance shown, or nullopt while none is reliable yet.
  std::optional<double> shown() const { return shown_; }

 private:
  int run_ = 0;
  std::optional<double> shown_;
};

/// One iteration as the progress line shows it.
struct ProgressSample {
  int iteration = 0;      ///< 1-based.
  double energy = 0;      ///< ARAP energy after it.
  double settled = 0;     ///< The solver's estimated distance from the settled shape, a fraction of the diagonal
                          ///< (infinite when it has none).
  bool plainStep = true;  ///< It took the plain local/global step (not an accelerated one).
};

/// Prints ProgressSample lines, "arap: " first, at the cadence of its mode. Not thread-safe.
class ProgressPrinter {
 public:
  /// Seconds since a fixed moment, never decreasing.
  using Clock = std::function<double()>;

  /// Terminal: one line rewritten with '\r' (at most kRedrawSeconds apart) and erased by finish(). Log: a line
  /// when kLogSeconds have passed since the start or the last line, and the last iteration's at finish().
  enum class Mode { Terminal, Log };

  static constexpr double kRedrawSeconds = 0.1;  ///< Faster redraws only cost time.
  static constexpr double kLogSeconds = 1.0;     ///< A log line about every second.

  /// Prints to `out`; `maxIterations` is the cap shown ("iteration 40/1000"); `columns` cuts a terminal line (which
  /// would wrap and then not be rewritten), 0 for no cut.
  ProgressPrinter(std::ostream& out, Mode mode, int maxIterations, Clock clock = steadyClock(),
                  std::size_t columns = 0);

  /// Erases a terminal line still drawn (the solve threw), so that the error that follows starts a line.
  ~ProgressPrinter();
  ProgressPrinter(const ProgressPrinter&) = delete;
  ProgressPrinter& operator=(const ProgressPrinter&) = delete;

  /// Records one iteration, printing it when it is due.
  void update(const ProgressSample& sample);

  /// Ends the progress: erases the terminal line, or prints the last iteration's line to a log unless it was the
  /// last printed. Call once, after the last update(); `converged` says the solve settled at the last iteration
  /// given, whose estimate the last line then shows (the number the final message gives).
  void finish(bool converged = false);

  /// The text of the line for `sample` (without "\r" or "\n"), as shown at `elapsedSeconds`.
  std::string lineFor(const ProgressSample& sample, double elapsedSeconds) const;

  /// The process's monotonic clock.
  static Clock steadyClock();

 private:
  void print(const ProgressSample& sample, double now);
  void erase();

  std::ostream& out_;
  Mode mode_;
  int maxIterations_;
  Clock clock_;
  std::size_t columns_;
  double start_;
  double lastPrinted_;
  std::size_t drawnColumns_ = 0;  // Terminal: the width of the line on screen, to erase.
  ShownDistance distance_;
  std::optional<ProgressSample> last_;
  bool lastWasPrinted_ = false;
};

}  // namespace arap::app
