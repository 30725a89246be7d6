// CHOLMOD's supernodal analysis (its AMD ordering and the supernodes of L), whose dense supernodes let an optimized
// BLAS factor several times faster than a simplicial method. The numeric factorization is ours
// (supernodal_cholesky.cpp: CHOLMOD's left-looking method, with the subtrees of the elimination tree on several
// threads), and so is the solve: CHOLMOD hands three right-hand sides to BLAS routines made for many, and a sparse
// substitution pays an index per nonzero. Here each supernode (nr rows by nc columns; its first nc rows are its own
// columns) is swept once: its rows are gathered into three contiguous columns, every column of L is one vectorized
// axpy (down, four columns in one pass) or dot product (up) over all the rows below its diagonal, and rows outside
// the supernode are scattered once each. The factor is repacked after factorization so that these columns are
// contiguous and hold nothing the sweeps do not read (see packFactor).
//
// Both sweeps run on several threads: disjoint subtrees of the supernodal elimination tree are independent, so each
// thread takes a set of subtrees of about equal work, and the supernodes above them (the "top") are done alone.
// Going down (L y = b) a subtree's updates of top rows go to a buffer of its thread's, added once all are done;
// going up (Lᵀ x = y) the top is done first and the subtrees then only read it.

#include <cholmod.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "cholmod_setup.h"
#include "elapsed.h"
#include "linear_backend.h"
#include "parallel_threshold.h"
#include "supernodal_cholesky.h"
#include "supernodal_layout.h"
#include "vector_clones.h"

namespace arap {
namespace {

// The name of a CHOLMOD ordering (cholmod.h's CHOLMOD_NATURAL ... CHOLMOD_POSTORDERED).
std::string orderingName(int ordering) {
  static const char* const names[] = {"natural", "given", "AMD", "METIS", "NESDIS", "COLAMD", "postordered"};
  return ordering >= 0 && ordering < 7 ? names[ordering] : "ordering " + std::to_string(ordering);
}

// Subtrees are split until the busiest thread has at most this much more work than the mean.
constexpr double kBalanceSlack = 0.05;
// Splitting stops after this many supernodes have moved to the top, whatever the balance.
constexpr std::size_t kMaxTopSupernodes = 64;
// The parts of the tree that the factorization and the sweeps share among threads, whatever the team: a team of
// fewer threads takes several parts each, one of more leaves the rest idle in these phases. Fixed, so that the
// solution has the same bits on any number of threads and on any machine. More parts cost more than they gain on
// the benchmark's two cores (a deeper top, done by one thread, and more top buffers to add): both phases are bound
// by memory more than by cores.
constexpr int kSweepParts = 2;

// How far ahead of the column being swept the factor is prefetched, in values. The sweeps stream the factor
// (≈90 MB at 200K vertices) in runs of a column's length, about 50 values. Down reads it forwards, which the
// hardware prefetcher follows: 256 (2 KB) measured best of 256, 512, 1024 and 2048 on the 200K bar. Up reads the
// runs backwards, which it does not: a plain read of the factor in up's order took 9.5 ms with 256 values behind,
// 6.0 ms with 1024 and 5.7 with 2048, against 4.2 ms forwards; up's columns 12.7 ms with 256, 10.5 with 1024 and
// 11.1 with 2048 (one thread, the 200K bar).
constexpr std::ptrdiff_t kPrefetchAhead = 256;
constexpr std::ptrdiff_t kPrefetchBehind = 1024;

// Asks for the cache lines `ahead` values past each of the `count` values from `begin` (before them if negative).
void prefetch(const double* begin, int count, std::ptrdiff_t ahead) {
#if defined(__GNUC__)
  for (int k = 0; k < count; k += 8) __builtin_prefetch(begin + k + ahead);
#endif
}

// The BLAS runs on one thread: the factorization's threads call it at once, each on supernodes too small to share.
// OpenBLAS's worker threads spin for about 0.1 s after each call (2^28 cycles), and on two cores that took a core
// from the solver's OpenMP threads: at random, the first one or two iterations after a factorization ran four times
// slower (16 ms instead of 4 for the global step at 50K vertices); and CHOLMOD's own factorization, which keeps to one
// subtree at a time, gained little from a second BLAS thread (0.74-0.81 s against 0.88-0.95 s at 200K vertices).
// Found at run time, so that any BLAS links; OPENBLAS_NUM_THREADS, when set, decides instead.
void useOneBlasThread() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!std::getenv("OPENBLAS_NUM_THREADS")) setOpenBlasThreads(1);
  });
}

struct Supernode {
  int first, columns, rows;  // First column, nc, nr.
  const int* rowIndex;       // nr row indices; the first nc are first .. first + nc − 1.
  const double* trapezoid;   // The lower trapezoid by columns: column c holds rows c .. nr − 1, nr − c values.

  // Where column c starts in `trapezoid`.
  std::ptrdiff_t columnOffset(int c) const {
    return static_cast<std::ptrdiff_t>(c) * rows - static_cast<std::ptrdiff_t>(c) * (c - 1) / 2;
  }
};

// Three columns of one supernode's rows, each contiguous, so that the inner loops vectorize (the solution itself is
// kept n by 3 row-major, so that a gathered or scattered row is one cache line).
struct Columns3 {
  double* c[3];
};

// Which supernodes each thread sweeps, and which are left to one thread at the top of the tree.
struct SolveSchedule {
  std::vector<std::vector<int>> threadSupernodes;  // Ascending, per thread.
  std::vector<int> top;                            // Ascending.
  std::vector<int> topSlot;                        // Column → row of the top buffers, or −1 when not in the top.
  int topColumns = 0;
  // Per thread: the runs of columns whose rows it permutes in and out, {first, count}: those of its own supernodes
  // and a share of the top's, so that no thread waits on a serial permutation.
  std::vector<std::vector<std::pair<int, int>>> threadColumns;
};

class CholmodBackend final : public LinearBackend {
 public:
  CholmodBackend() {
    useOneBlasThread();
    startCholmodForBackend(common_);
  }
  ~CholmodBackend() override {
    if (factor_) cholmod_free_factor(&factor_, &common_);
    cholmod_finish(&common_);
  }
  CholmodBackend(const CholmodBackend&) = delete;
  CholmodBackend& operator=(const CholmodBackend&) = delete;

  bool factor(const Eigen::SparseMatrix<double>& A) override {
    if (factor_) cholmod_free_factor(&factor_, &common_);
    cholmod_sparse view = lowerTriangleView(A);
    phases_ = FactorPhases{};
    auto start = Clock::now();
    factor_ = cholmod_analyze(&view, &common_);
    phases_.analyzeMs = millisecondsSince(start);
    if (!factor_ || common_.status != CHOLMOD_OK) return false;
    if (!factor_->is_super) return false;
    phases_.ordering = orderingName(common_.method[common_.selected].ordering);
    phases_.factorEntries = common_.lnz;
    layout_ = {static_cast<int>(factor_->n),
               static_cast<int>(factor_->nsuper),
               static_cast<const int*>(factor_->super),
               static_cast<const int*>(factor_->pi),
               static_cast<const int*>(factor_->px),
               static_cast<const int*>(factor_->s)};
    const std::vector<int> parents = supernodeParents(layout_);
    start = Clock::now();
    const SubtreeSplit split =
        splitSubtrees(parents, factorWork(layout_), partsFor(layout_.columns), kBalanceSlack, kMaxTopSupernodes);
    // Not value-initialized: each supernode's thread writes its block first (zeroing 124 MB took 85 ms at 200K).
    values_.reset(new double[static_cast<std::size_t>(layout_.px[layout_.supernodes])]);
    if (!factorSupernodes(layout_, A, static_cast<const int*>(factor_->Perm), split, values_.get())) return false;
    phases_.numericMs = millisecondsSince(start);
    start = Clock::now();
    work_.resize(A.rows(), 3);
    packFactor();
    schedule_ = makeSchedule(parents);
    // Stored once per factorization: the same quotient as computing 1 / L_jj in every solve.
    inverseDiagonal_.resize(factor_->n);
    int maxRows = 0;
    for (int s = 0; s < static_cast<int>(factor_->nsuper); ++s) {
      const Supernode node = supernode(s);
      for (int c = 0; c < node.columns; ++c) {
        inverseDiagonal_[node.first + c] = 1.0 / node.trapezoid[node.columnOffset(c)];
      }
      maxRows = std::max(maxRows, node.rows);
    }
    const auto threads = schedule_.threadSupernodes.size();
    workspace_.assign(threads, Eigen::MatrixX3d(maxRows, 3));
    topUpdates_.assign(threads, PointRows(schedule_.topColumns, 3));
    phases_.setupMs = millisecondsSince(start);
    return true;
  }

  FactorPhases phases() const override { return phases_; }

  // One parallel region for the whole solve: each thread permutes in its parts' columns, sweeps their subtrees
  // down, one thread does the top down and up, then each sweeps its parts' subtrees up and permutes their columns
  // out. The schedule's parts are fixed at the factorization; a team smaller than the parts (the caller allows
  // fewer threads now) takes several each, which does the same arithmetic, so the result is the same bits.
  void solve(const Eigen::MatrixX3d& rhs, Eigen::MatrixX3d& x) override {
    x.resize(static_cast<Eigen::Index>(factor_->n), 3);
    const int parts = static_cast<int>(schedule_.threadSupernodes.size());
    const int team = partsTeam(parts);
#pragma omp parallel num_threads(team) if (team > 1)
    {
      forThisThreadsParts(parts, [&](int t) {
        permuteIn(rhs, t);
        sweepDown(t);
      });
#pragma omp barrier
#pragma omp single
      sweepTop();
      forThisThreadsParts(parts, [&](int t) {
        sweepUp(t);
        permuteOut(x, t);
      });
    }
  }

 private:
  // Supernode s of the packed factor.
  Supernode supernode(int s) const {
    return {layout_.firstColumn(s), layout_.columnCount(s), layout_.rowCount(s), layout_.rows(s),
            values_.get() + packedOffset_[s]};
  }

  // The parts the factorization and the solves split the tree into: kSweepParts, or one on a small system. Never
  // the thread count: the top's rows are summed part by part, so another split would give other bits.
  static int partsFor(int n) { return n < kParallelThreshold ? 1 : kSweepParts; }

  // Rewrites the supernodes (nr by nc, column-major, the upper triangle of the diagonal block stored but never read:
  // about a sixth of the factor on a 3-D bar) in place, in the same order, to the trapezoids of Supernode, so that
  // the sweeps stream only what they use and each column is one contiguous run. A supernode never moves to a later
  // offset, and is read through a copy of itself.
  void packFactor() {
    const int count = layout_.supernodes;
    double* x = values_.get();
    packedOffset_.assign(static_cast<std::size_t>(count), 0);
    std::vector<double> block;
    double* to = x;
    for (int s = 0; s < count; ++s) {
      const int columns = layout_.columnCount(s);
      const int rows = layout_.rowCount(s);
      const double* from = x + layout_.px[s];
      block.assign(from, from + static_cast<std::ptrdiff_t>(rows) * columns);
      packedOffset_[s] = to - x;
      for (int c = 0; c < columns; ++c) {
        to = std::copy_n(block.data() + static_cast<std::ptrdiff_t>(c) * (rows + 1), rows - c, to);
      }
    }
  }

  // The solves' split of the supernodal elimination tree (`parents`), by the factor's entries: what a sweep reads.
  SolveSchedule makeSchedule(const std::vector<int>& parents) const {
    std::vector<double> work(static_cast<std::size_t>(layout_.supernodes));
    for (int s = 0; s < layout_.supernodes; ++s) {
      work[s] = static_cast<double>(layout_.rowCount(s)) * layout_.columnCount(s);
    }
    SubtreeSplit split = splitSubtrees(parents, work, partsFor(layout_.columns), kBalanceSlack, kMaxTopSupernodes);
    SolveSchedule schedule;
    schedule.threadSupernodes = std::move(split.parts);
    schedule.top = std::move(split.top);
    schedule.topSlot.assign(static_cast<std::size_t>(layout_.columns), -1);
    for (const int s : schedule.top) {
      const Supernode node = supernode(s);
      for (int c = 0; c < node.columns; ++c) schedule.topSlot[node.first + c] = schedule.topColumns++;
    }
    schedule.threadColumns = columnRuns(schedule);
    return schedule;
  }

  // Each thread's columns as runs {first, count}: its supernodes', then its share of the top's.
  std::vector<std::vector<std::pair<int, int>>> columnRuns(const SolveSchedule& schedule) const {
    const auto threads = schedule.threadSupernodes.size();
    std::vector<std::vector<std::pair<int, int>>> runs(threads);
    const auto add = [&runs](std::size_t t, int first, int count) {
      if (count <= 0) return;
      auto& mine = runs[t];
      if (!mine.empty() && mine.back().first + mine.back().second == first) {
        mine.back().second += count;
      } else {
        mine.emplace_back(first, count);
      }
    };
    for (std::size_t t = 0; t < threads; ++t) {
      for (const int s : schedule.threadSupernodes[t]) add(t, supernode(s).first, supernode(s).columns);
    }
    std::vector<int> topColumns;
    for (const int s : schedule.top) {
      for (int c = supernode(s).first; c < supernode(s).first + supernode(s).columns; ++c) topColumns.push_back(c);
    }
    const std::size_t share = (topColumns.size() + threads - 1) / threads;
    for (std::size_t k = 0; k < topColumns.size(); ++k) add(k / share, topColumns[k], 1);
    return runs;
  }

  // L y = b for one supernode. Rows in the top go to `topUpdate` when given (a thread below the top), else to y.
  // The columns go in blocks of four: the block's own rows one column after the other, then the rows below the block
  // in one pass that applies all four columns, so that each row of w is loaded and stored once per block rather than
  // once per column (down's columns took 7.3-7.9 ms instead of 8.9-9.9 on one thread at 200K vertices).
  ARAP_VECTOR_CLONES void down(int s, Eigen::MatrixX3d& workspace, PointRows* topUpdate) {
    const Supernode node = supernode(s);
    const Columns3 w = load(node, workspace);
    for (int r = node.columns; r < node.rows; ++r) w.c[0][r] = w.c[1][r] = w.c[2][r] = 0.0;
    int c = 0;
    for (; c + 4 <= node.columns; c += 4) downBlock(node, c, w);
    for (; c < node.columns; ++c) {  // The last columns, fewer than a block, one at a time.
      const int below = node.rows - c - 1;
      const double* l = node.trapezoid + node.columnOffset(c) + 1;
      prefetch(l, below, kPrefetchAhead);
      const double inverse = inverseDiagonal_[node.first + c];
      const double y0 = w.c[0][c] *= inverse, y1 = w.c[1][c] *= inverse, y2 = w.c[2][c] *= inverse;
      // One (vectorized) pass over the column for the three coordinates: each value of L is loaded once.
      double* w0 = w.c[0] + c + 1;
      double* w1 = w.c[1] + c + 1;
      double* w2 = w.c[2] + c + 1;
#pragma omp simd
      for (int r = 0; r < below; ++r) {
        w0[r] -= l[r] * y0;
        w1[r] -= l[r] * y1;
        w2[r] -= l[r] * y2;
      }
    }
    store(node, w);
    double* y = work_.data();
    for (int r = node.columns; r < node.rows; ++r) {  // Here w holds minus the updates of rows outside.
      const int row = node.rowIndex[r];
      const int slot = topUpdate ? schedule_.topSlot[row] : -1;
      double* target = slot >= 0 ? topUpdate->data() + 3 * slot : y + 3 * row;
      for (int k = 0; k < 3; ++k) target[k] += w.c[k][r];
    }
  }

  // Columns c .. c + 3 of down: their solution in rows c .. c + 3, then their updates of every row below.
  ARAP_VECTOR_CLONES void downBlock(const Supernode& node, int c, const Columns3& w) const {
    const double* l[4];  // l[j][r]: row r of column c + j.
    double y[4][3];
    for (int j = 0; j < 4; ++j) {
      l[j] = node.trapezoid + node.columnOffset(c + j) - (c + j);
      prefetch(l[j] + c + j, node.rows - c - j, kPrefetchAhead);
      const double inverse = inverseDiagonal_[node.first + c + j];
      for (int k = 0; k < 3; ++k) {
        double value = w.c[k][c + j];
        for (int i = 0; i < j; ++i) value -= l[i][c + j] * y[i][k];
        y[j][k] = value * inverse;
        w.c[k][c + j] = y[j][k];
      }
    }
    const double *l0 = l[0], *l1 = l[1], *l2 = l[2], *l3 = l[3];
    double* w0 = w.c[0];
    double* w1 = w.c[1];
    double* w2 = w.c[2];
    const double y00 = y[0][0], y01 = y[0][1], y02 = y[0][2], y10 = y[1][0], y11 = y[1][1], y12 = y[1][2];
    const double y20 = y[2][0], y21 = y[2][1], y22 = y[2][2], y30 = y[3][0], y31 = y[3][1], y32 = y[3][2];
#pragma omp simd
    for (int r = c + 4; r < node.rows; ++r) {
      w0[r] -= l0[r] * y00 + l1[r] * y10 + l2[r] * y20 + l3[r] * y30;
      w1[r] -= l0[r] * y01 + l1[r] * y11 + l2[r] * y21 + l3[r] * y31;
      w2[r] -= l0[r] * y02 + l1[r] * y12 + l2[r] * y22 + l3[r] * y32;
    }
  }

  // Lᵀ x = y for one supernode; every row it reads is already final.
  ARAP_VECTOR_CLONES void up(int s, Eigen::MatrixX3d& workspace) {
    const Supernode node = supernode(s);
    const Columns3 w = load(node, workspace);
    const double* y = work_.data();
    for (int r = node.columns; r < node.rows; ++r) {
      const double* yr = y + 3 * node.rowIndex[r];
      for (int k = 0; k < 3; ++k) w.c[k][r] = yr[k];
    }
    for (int c = node.columns - 1; c >= 0; --c) {
      const int below = node.rows - c - 1;
      const double* l = node.trapezoid + node.columnOffset(c) + 1;
      prefetch(l, below, -kPrefetchBehind);  // Up runs through the factor backwards.
      // The three dot products in one (vectorized) pass, as in down; the reduction clause lets the sums be reordered.
      const double* w0 = w.c[0] + c + 1;
      const double* w1 = w.c[1] + c + 1;
      const double* w2 = w.c[2] + c + 1;
      double sum0 = 0, sum1 = 0, sum2 = 0;
#pragma omp simd reduction(+ : sum0, sum1, sum2)
      for (int r = 0; r < below; ++r) {
        sum0 += l[r] * w0[r];
        sum1 += l[r] * w1[r];
        sum2 += l[r] * w2[r];
      }
      const double inverse = inverseDiagonal_[node.first + c];
      w.c[0][c] = (w.c[0][c] - sum0) * inverse;
      w.c[1][c] = (w.c[1][c] - sum1) * inverse;
      w.c[2][c] = (w.c[2][c] - sum2) * inverse;
    }
    store(node, w);
  }

  // The supernode's own rows of y, de-interleaved into the first nc rows of `workspace`; and back.
  Columns3 load(const Supernode& node, Eigen::MatrixX3d& workspace) const {
    const Columns3 w{{workspace.col(0).data(), workspace.col(1).data(), workspace.col(2).data()}};
    const double* y = work_.data() + 3 * static_cast<std::ptrdiff_t>(node.first);
    for (int r = 0; r < node.columns; ++r) {
      for (int k = 0; k < 3; ++k) w.c[k][r] = y[3 * r + k];
    }
    return w;
  }
  void store(const Supernode& node, const Columns3& w) {
    double* y = work_.data() + 3 * static_cast<std::ptrdiff_t>(node.first);
    for (int r = 0; r < node.columns; ++r) {
      for (int k = 0; k < 3; ++k) y[3 * r + k] = w.c[k][r];
    }
  }

  // P A Pᵀ = L Lᵀ: the permuted system's right-hand side is (P b)_k = b_perm[k], and its solution z gives
  // x_perm[k] = z_k. Each over thread t's columns only.
  void permuteIn(const Eigen::MatrixX3d& rhs, int t) {
    const int* perm = static_cast<const int*>(factor_->Perm);
    for (const auto& [first, count] : schedule_.threadColumns[t]) {
      for (int k = first; k < first + count; ++k) work_.row(k) = rhs.row(perm[k]);
    }
  }
  void permuteOut(Eigen::MatrixX3d& x, int t) const {
    const int* perm = static_cast<const int*>(factor_->Perm);
    for (const auto& [first, count] : schedule_.threadColumns[t]) {
      for (int k = first; k < first + count; ++k) x.row(perm[k]) = work_.row(k);
    }
  }

  void sweepDown(int t) {
    const bool parallel = schedule_.threadSupernodes.size() > 1;
    topUpdates_[t].setZero();
    for (const int s : schedule_.threadSupernodes[t]) down(s, workspace_[t], parallel ? &topUpdates_[t] : nullptr);
  }

  // The top alone, once every thread's subtrees are swept down: their updates are added, then both sweeps.
  void sweepTop() {
    double* y = work_.data();
    for (const int s : schedule_.top) {
      const Supernode node = supernode(s);
      for (int c = 0; c < node.columns; ++c) {
        const int slot = schedule_.topSlot[node.first + c];
        for (const PointRows& update : topUpdates_) {
          for (int k = 0; k < 3; ++k) y[3 * (node.first + c) + k] += update(slot, k);
        }
      }
    }
    for (const int s : schedule_.top) down(s, workspace_[0], nullptr);
    for (auto s = schedule_.top.rbegin(); s != schedule_.top.rend(); ++s) up(*s, workspace_[0]);
  }

  void sweepUp(int t) {
    const auto& mine = schedule_.threadSupernodes[t];
    for (auto s = mine.rbegin(); s != mine.rend(); ++s) up(*s, workspace_[t]);
  }

  cholmod_common common_{};
  cholmod_factor* factor_ = nullptr;  // CHOLMOD's symbolic analysis: the ordering and the supernodes.
  SupernodalLayout layout_;           // factor_'s supernodes.
  std::unique_ptr<double[]> values_;  // L: px[nsuper] values, the supernodes packed by packFactor.
  FactorPhases phases_;
  SolveSchedule schedule_;
  PointRows work_;                            // The permuted right-hand side, then the solution, n by 3.
  std::vector<double> inverseDiagonal_;       // 1 / L_jj, n.
  std::vector<std::ptrdiff_t> packedOffset_;  // Where each supernode's trapezoid starts in values_, nsuper.
  std::vector<Eigen::MatrixX3d> workspace_;   // Per thread: one supernode's rows (nr by 3), see Columns3.
  std::vector<PointRows> topUpdates_;         // Per thread: its subtrees' updates of the top rows, by 3.
};

}  // namespace

std::unique_ptr<LinearBackend> makeCholmodBackend() { return std::make_unique<CholmodBackend>(); }

}  // namespace arap
