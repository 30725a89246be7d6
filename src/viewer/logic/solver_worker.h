#pragma once
/// The solver thread: owns the ArapSolver and solves the newest constraints in the background, publishing the shape
/// as it goes (after an iteration, at most once per 60 Hz frame and within an eighth of its time) and when it
/// ends. Nothing here blocks the caller: requests are queued, results are taken with a try-lock.
/// GL-free.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "arap/constraints.h"
#include "arap/deformable_mesh.h"
#include "arap/mesh.h"
#include "arap/solver_options.h"

namespace arap::viewer {

/// What the solver thread is doing and what it last did, for the statistics panel.
struct SolverStatus {
  bool busy = false;                  ///< Working (weights, factorization or iterations) rather than idle.
  std::string stage = "starting";     ///< The latest progress message ("factoring 1234 unknowns", "iterating").
  int iterations = 0;                 ///< Iterations of the latest solve so far.
  double energy = 0;                  ///< ARAP energy after the latest iteration.
  double msPerIteration = 0;          ///< Mean wall time per iteration of the latest solve.
  bool converged = false;             ///< The latest solve settled (within the tolerance of the settled shape).
  bool finished = false;              ///< The latest solve ended (settled, or at the cap) rather than was replaced.
  /// The latest iteration's estimated distance to the settled shape, as a fraction of the bounding-box diagonal
  /// (infinite while it cannot be estimated).
  double settledDistance = 0;
  int factorizations = 0;             ///< Factorizations so far.
  double factorMs = 0;                ///< Wall time of the latest factorization.
  std::string error;                  ///< The latest failure as a sentence (empty after a success).
  std::vector<std::string> warnings;  ///< Warnings of the latest setConstraints.
};

/// Runs an ArapSolver on its own thread.
class SolverWorker {
 public:
  /// Starts the thread, which builds the solver over `rest` (#V by 3) and `elements`: a surface's triangles (#F by
  /// 3) or a volume's tetrahedra (#T by 4).
  SolverWorker(Positions rest, MeshElements elements, SolverOptions options);
  /// Stops the thread (see stop) and joins it, however long a factorization in progress takes.
  ~SolverWorker();
  SolverWorker(const SolverWorker&) = delete;
  SolverWorker& operator=(const SolverWorker&) = delete;

  /// Queues new constraints; a solve in progress stops after its current iteration and the thread solves these,
  /// warm-started from the current shape, or from the rest pose when `fromRest` (as the viewer's reset does, so a
  /// shape brought back to rest does not have to unwind a large deformation). Refactors only when the constrained
  /// set changed. Cost: a copy.
  void submit(const Constraints& constraints, bool fromRest = false);
  /// As submit(), on the rest pose `rest` (#V by 3; the viewer bakes a shape, or undoes a bake), starting from
  /// `shape` (#V by 3). The weights are recomputed. Cost: two copies.
  void submitRebased(const Constraints& constraints, Positions rest, Positions shape);
  /// Queues new solver settings (applied before the next solve, which then runs). Settings the solver refuses (the
  /// smoothed-rotations energy on a volume) leave its previous ones in effect, and takeOptionsRefusal() says so.
  void setOptions(const SolverOptions& options);
  /// The solver's sentence refusing the latest settings it was given, and the settings it kept, once: empty when
  /// none was refused since the last call. Never blocks for longer than a short copy.
  std::optional<std::pair<std::string, SolverOptions>> takeOptionsRefusal();
  /// Queues a return to the rest pose (constraints kept; the shape is re-solved from rest).
  void resetToRest();

  /// Hands the newest published positions (#V by 3) over to `positions` when they are newer than `version`, which
  /// is updated. Returns false (and leaves both alone) when nothing is newer or the thread holds the lock right now.
  /// Never blocks. Cost: O(1), a buffer swap (the buffer `positions` held goes back to the thread for reuse).
  bool takePositions(Positions& positions, std::uint64_t& version);
  /// The version of the newest published positions (compare with takePositions' `version`). Lock-free.
  std::uint64_t publishedVersion() const { return publishedVersion_.load(); }
  /// A copy of the status (blocks only for the length of a short copy).
  SolverStatus status() const;
  /// True when no request is waiting and the thread is idle.
  bool idle() const;
  /// Iterations done by the thread since it started, over every solve (for rates). Lock-free.
  std::uint64_t iterationsDone() const { return iterationsDone_.load(); }

  /// Asks the thread to stop (an iteration in progress finishes first) and waits up to `patience` for it. Returns
  /// false when it is still inside a step that cannot be interrupted (the weights or a factorization): it then stops
  /// when that step ends, and the destructor waits for it, so a caller that must not wait ends the process instead.
  bool stop(std::chrono::milliseconds patience);

 private:
  struct Request {
    std::optional<Constraints> constraints;
    std::optional<SolverOptions> options;
    std::optional<Positions> rest, shape;  // A new rest pose, and where to start from on it.
    bool reset = false;
  };
  void run(Positions rest, MeshElements elements, SolverOptions options);
  void serve(Positions rest, MeshElements elements, SolverOptions options);
  void publish(const Positions& positions);
  void setStage(const std::string& stage, bool busy);

  mutable std::mutex requestMutex_;
  std::condition_variable wake_;
  Request pending_;
  bool hasPending_ = false;
  bool quit_ = false;
  std::atomic<std::uint64_t> requestSerial_{0};
  bool finished_ = false;  // run() has returned (under requestMutex_, signalled through wake_).

  // The frame loop takes resultMutex_ every frame (status(), idle()), so nothing of size #V is copied under it:
  // the solver thread fills spare_ without the lock and swaps it with published_ under it.
  mutable std::mutex resultMutex_;
  Positions published_;
  std::atomic<std::uint64_t> publishedVersion_{0};
  std::atomic<std::uint64_t> iterationsDone_{0};
  Positions spare_;  // The solver thread's only.
  SolverStatus status_;
  std::optional<std::pair<std::string, SolverOptions>> refusal_;  // takeOptionsRefusal()'s.

  double diagonal_ = 1;  // Of the rest pose: the unit of settledDistance.
  std::thread thread_;
};

/// What the panel says of the solver's progress: "settling, about 3.1e-03 of the diagonal from settled",
/// "settled to 2.0e-05 of the diagonal in 143 iterations", "stopped at the cap of 1000 iterations, ...".
std::string settlingSummary(const SolverStatus& status);

}  // namespace arap::viewer
