// The solver thread. Requests are merged (the newest constraints win), and the iteration callback stops a solve as
// soon as a newer request arrives, so the shape follows a dragged handle without a backlog.

#include "solver_worker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <variant>

#include "arap/errors.h"
#include "arap/solver.h"

namespace arap::viewer {
namespace {
// Shapes are published at most once a frame of a 60 Hz display, and at most every kPublishShare times the time the
// last publication took.
constexpr double kMinPublishMs = 1000.0 / 60;
constexpr double kPublishShare = 8;
}  // namespace

SolverWorker::SolverWorker(Positions rest, MeshElements elements, SolverOptions options) {
  diagonal_ = boundingBoxDiagonal(rest);
  if (!(diagonal_ > 0)) diagonal_ = 1;
  published_ = rest;
  publishedVersion_ = 1;
  status_.busy = true;
  thread_ = std::thread(&SolverWorker::run, this, std::move(rest), std::move(elements), options);
}

SolverWorker::~SolverWorker() {
  stop(std::chrono::milliseconds(0));
  if (thread_.joinable()) thread_.join();
}

bool SolverWorker::stop(std::chrono::milliseconds patience) {
  std::unique_lock<std::mutex> lock(requestMutex_);
  quit_ = true;
  ++requestSerial_;  // Ends a solve in progress after its current iteration.
  wake_.notify_all();
  return wake_.wait_for(lock, patience, [this] { return finished_; });
}

void SolverWorker::submit(const Constraints& constraints, bool fromRest) {
  {
    std::lock_guard<std::mutex> lock(requestMutex_);
    pending_.constraints = constraints;
    pending_.reset = pending_.reset || fromRest;
    hasPending_ = true;
    ++requestSerial_;
  }
  wake_.notify_one();
}

void SolverWorker::submitRebased(const Constraints& constraints, Positions rest, Positions shape) {
  {
    std::lock_guard<std::mutex> lock(requestMutex_);
    pending_.constraints = constraints;
    pending_.rest = std::move(rest);
    pending_.shape = std::move(shape);
    hasPending_ = true;
    ++requestSerial_;
  }
  wake_.notify_one();
}

void SolverWorker::setOptions(const SolverOptions& options) {
  {
    std::lock_guard<std::mutex> lock(requestMutex_);
    pending_.options = options;
    hasPending_ = true;
    ++requestSerial_;
  }
  wake_.notify_one();
}

void SolverWorker::resetToRest() {
  {
    std::lock_guard<std::mutex> lock(requestMutex_);
    pending_.reset = true;
    hasPending_ = true;
    ++requestSerial_;
  }
  wake_.notify_one();
}

bool SolverWorker::takePositions(Positions& positions, std::uint64_t& version) {
  std::unique_lock<std::mutex> lock(resultMutex_, std::try_to_lock);
  if (!lock.owns_lock() || publishedVersion_.load() <= version) return false;
  positions.swap(published_);
  version = publishedVersion_.load();
  return true;
}

std::optional<std::pair<std::string, SolverOptions>> SolverWorker::takeOptionsRefusal() {
  std::lock_guard<std::mutex> lock(resultMutex_);
  return std::exchange(refusal_, std::nullopt);
}

SolverStatus SolverWorker::status() const {
  std::lock_guard<std::mutex> lock(resultMutex_);
  return status_;
}

bool SolverWorker::idle() const {
  std::lock_guard<std::mutex> requestLock(requestMutex_);
  std::lock_guard<std::mutex> resultLock(resultMutex_);
  return !hasPending_ && !status_.busy;
}

void SolverWorker::publish(const Positions& positions) {
  spare_ = positions;  // Reuses the buffer the frame loop handed back, when it has the same size.
  std::lock_guard<std::mutex> lock(resultMutex_);
  published_.swap(spare_);
  ++publishedVersion_;
}

void SolverWorker::setStage(const std::string& stage, bool busy) {
  std::lock_guard<std::mutex> lock(resultMutex_);
  status_.stage = stage;
  status_.busy = busy;
}

void SolverWorker::run(Positions rest, MeshElements elements, SolverOptions options) {
  serve(std::move(rest), std::move(elements), options);
  std::lock_guard<std::mutex> lock(requestMutex_);
  finished_ = true;
  wake_.notify_all();
}

void SolverWorker::serve(Positions rest, MeshElements elements, SolverOptions options) {
  std::unique_ptr<ArapSolver> solver;
  try {
    const ProgressCallback progress = [this](const std::string& stage) { setStage(stage, true); };
    solver = std::visit(
        [&](auto& cells) { return std::make_unique<ArapSolver>(std::move(rest), std::move(cells), options, progress); },
        elements);
  } catch (const std::exception& error) {
    std::lock_guard<std::mutex> lock(resultMutex_);
    status_.error = std::string("The solver could not be set up: ") + error.what();
    status_.busy = false;
    status_.stage = "failed";
    return;
  }
  setStage("idle", false);
  bool haveConstraints = false;

  for (;;) {
    Request request;
    {
      std::unique_lock<std::mutex> lock(requestMutex_);
      wake_.wait(lock, [this] { return quit_ || hasPending_; });
      if (quit_) return;
      request = std::move(pending_);
      pending_ = Request{};
      // hasPending_ stays true until the status says busy, so idle() never sees a gap between the two.
      {
        std::lock_guard<std::mutex> resultLock(resultMutex_);
        status_.busy = true;
      }
      hasPending_ = false;
    }
    const std::uint64_t serial = requestSerial_.load();

    try {
      if (request.options) {
        try {
          solver->setOptions(*request.options);
        } catch (const InputError& error) {  // Refused settings change nothing; the rest of the request goes on.
          std::lock_guard<std::mutex> lock(resultMutex_);
          refusal_.emplace(error.what(), solver->options());
        }
      }
      if (request.rest) {
        solver->setRestPositions(std::move(*request.rest));
        solver->setPositions(*request.shape);
      }
      if (request.constraints) {
        setStage("updating constraints", true);
        solver->setConstraints(*request.constraints, "the viewer's selection");
        haveConstraints = true;
        std::lock_guard<std::mutex> lock(resultMutex_);
        status_.warnings = solver->warnings();
        status_.factorizations = solver->precomputeTimings().factorizations;
        status_.factorMs = solver->precomputeTimings().factorMs;
      }
      if (request.reset) {
        solver->resetToRest();
        publish(solver->positions());
      }
      if (haveConstraints) {
        setStage("iterating", true);
        const auto start = std::chrono::steady_clock::now();
        auto lastPublished = start;
        double publishMs = 0;
        const SolveReport report = solver->solve([&, this](int iteration, const IterationStats& stats,
                                                           const Positions& shape) {
              // Publishing copies the whole shape: at most an eighth of the thread's time goes to it (a 1M-vertex
              // shape costs a few ms to copy, an iteration in a 50K region about 20).
              const auto now = std::chrono::steady_clock::now();
              if (std::chrono::duration<double, std::milli>(now - lastPublished).count() >=
                  std::max(kMinPublishMs, kPublishShare * publishMs)) {
                publish(shape);
                lastPublished = std::chrono::steady_clock::now();
                publishMs = std::chrono::duration<double, std::milli>(lastPublished - now).count();
              }
              ++iterationsDone_;
              {
                std::lock_guard<std::mutex> lock(resultMutex_);
                status_.iterations = iteration;
                status_.energy = stats.energy;
                status_.settledDistance = stats.settledDistance / diagonal_;
                status_.finished = false;
                const double ms =
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
                status_.msPerIteration = ms / iteration;
              }
              // Stop as soon as newer targets (or a quit) arrive; the next solve starts from this shape.
              return requestSerial_.load() == serial;
            });
        publish(solver->positions());
        std::lock_guard<std::mutex> lock(resultMutex_);
        status_.converged = report.converged;
        status_.finished = requestSerial_.load() == serial;
        status_.iterations = report.iterations;
        if (report.iterations > 0) status_.msPerIteration = report.solveMs / report.iterations;
      }
      std::lock_guard<std::mutex> lock(resultMutex_);
      status_.error.clear();
    } catch (const std::exception& error) {
      // The previous shape stays on screen; the next request tries again.
      std::lock_guard<std::mutex> lock(resultMutex_);
      status_.error = error.what();
    }
    setStage("idle", false);
  }
}

std::string settlingSummary(const SolverStatus& status) {
  char fraction[32] = "";  // "3.1e-03 of the diagonal", once the solver estimates it.
  const bool estimated = std::isfinite(status.settledDistance);
  if (estimated) std::snprintf(fraction, sizeof fraction, "%.1e of the diagonal", status.settledDistance);
  const std::string distance = estimated ? std::string(", about ") + fraction + " from settled" : std::string();
  if (status.iterations == 0) return status.busy ? "settling" : "at rest";
  if (!status.finished) return "settling" + distance;
  if (status.converged) {
    return std::string("settled to ") + fraction + " in " + std::to_string(status.iterations) + " iterations";
  }
  return "stopped at the cap of " + std::to_string(status.iterations) + " iterations" + distance;
}

}  // namespace arap::viewer
