// CHOLMOD's supernodal LLᵀ (its own choice of AMD or METIS ordering), whose dense supernodes let an optimized BLAS
// factor several times faster than a simplicial method. The solve is ours: CHOLMOD hands three right-hand sides to
// BLAS routines made for many, and a sparse substitution pays an index per nonzero. Here each supernode's dense
// block (nr rows by nc columns, column-major; its first nc rows are its own columns) is swept once with the three
// coordinates of a row kept together, and rows outside the supernode are gathered or scattered once each.
//
// Both sweeps run on several threads: disjoint subtrees of the supernodal elimination tree are independent, so each
// thread takes a set of subtrees of about equal work, and the supernodes above them (the "top") are done alone.
// Going down (L y = b) a subtree's updates of top rows go to a buffer of its thread's, added once all are done;
// going up (Lᵀ x = y) the top is done first and the subtrees then only read it.

#include <cholmod.h>

#include <algorithm>
#include <numeric>
#include <utility>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "linear_backend.h"

namespace arap {
namespace {

using RowMajorX3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

// Below this many unknowns one thread does the whole solve: splitting costs more than it saves.
constexpr int kParallelSolveThreshold = 20000;
// Subtrees are split until the busiest thread has at most this much more work than the mean.
constexpr double kBalanceSlack = 0.05;
// Splitting stops after this many supernodes have moved to the top, whatever the balance.
constexpr std::size_t kMaxTopSupernodes = 64;

struct Supernode {
  int first, columns, rows;  // First column, nc, nr.
  const int* rowIndex;       // nr row indices; the first nc are first .. first + nc − 1.
  const double* block;       // nr by nc, column-major.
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
    cholmod_start(&common_);
    common_.print = 0;
    common_.error_handler = nullptr;
    common_.supernodal = CHOLMOD_SUPERNODAL;
  }
  ~CholmodBackend() override {
    if (factor_) cholmod_free_factor(&factor_, &common_);
    cholmod_finish(&common_);
  }
  CholmodBackend(const CholmodBackend&) = delete;
  CholmodBackend& operator=(const CholmodBackend&) = delete;

  bool factor(const Eigen::SparseMatrix<double>& A) override {
    if (factor_) cholmod_free_factor(&factor_, &common_);
    // A view of Eigen's compressed columns; CHOLMOD reads only the lower triangle (stype −1).
    cholmod_sparse view{};
    view.nrow = view.ncol = static_cast<std::size_t>(A.rows());
    view.nzmax = static_cast<std::size_t>(A.nonZeros());
    view.p = const_cast<int*>(A.outerIndexPtr());
    view.i = const_cast<int*>(A.innerIndexPtr());
    view.x = const_cast<double*>(A.valuePtr());
    view.stype = -1;
    view.itype = CHOLMOD_INT;
    view.xtype = CHOLMOD_REAL;
    view.dtype = CHOLMOD_DOUBLE;
    view.sorted = 1;
    view.packed = 1;
    factor_ = cholmod_analyze(&view, &common_);
    if (!factor_ || common_.status != CHOLMOD_OK) return false;
    if (!cholmod_factorize(&view, factor_, &common_) || common_.status != CHOLMOD_OK ||
        factor_->minor != factor_->n || !factor_->is_super) {
      return false;  // Not positive definite (CHOLMOD_NOT_POSDEF), or out of memory.
    }
    work_.resize(A.rows(), 3);
    schedule_ = makeSchedule();
    // Stored once per factorization: the same quotient as computing 1 / L_jj in every solve.
    inverseDiagonal_.resize(factor_->n);
    for (int s = 0; s < static_cast<int>(factor_->nsuper); ++s) {
      const Supernode node = supernode(s);
      for (int c = 0; c < node.columns; ++c) {
        inverseDiagonal_[node.first + c] = 1.0 / node.block[static_cast<std::ptrdiff_t>(c) * (node.rows + 1)];
      }
    }
    const auto threads = schedule_.threadSupernodes.size();
    below_.assign(threads, Eigen::MatrixX3d(static_cast<Eigen::Index>(factor_->maxesize), 3));
    topUpdates_.assign(threads, RowMajorX3(schedule_.topColumns, 3));
    return true;
  }

  // One parallel region for the whole solve: each thread permutes in its columns, sweeps its subtrees down, one
  // thread does the top down and up, then each sweeps its subtrees up and permutes its columns out.
  void solve(const Eigen::MatrixX3d& rhs, Eigen::MatrixX3d& x) override {
    x.resize(static_cast<Eigen::Index>(factor_->n), 3);
    const int threads = static_cast<int>(schedule_.threadSupernodes.size());
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
      int t = 0;
#ifdef _OPENMP
      t = omp_get_thread_num();
#endif
      permuteIn(rhs, t);
      sweepDown(t);
#pragma omp barrier
#pragma omp single
      sweepTop();
      sweepUp(t);
      permuteOut(x, t);
    }
  }

 private:
  Supernode supernode(int s) const {
    const int* super = static_cast<const int*>(factor_->super);
    const int* pi = static_cast<const int*>(factor_->pi);
    const int* px = static_cast<const int*>(factor_->px);
    return {super[s], super[s + 1] - super[s], pi[s + 1] - pi[s], static_cast<const int*>(factor_->s) + pi[s],
            static_cast<const double*>(factor_->x) + px[s]};
  }

  // Splits the supernodal elimination tree into one set of subtrees per thread plus the top.
  SolveSchedule makeSchedule() const {
    const int count = static_cast<int>(factor_->nsuper);
    const int n = static_cast<int>(factor_->n);
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    if (n < kParallelSolveThreshold) threads = 1;

    std::vector<int> superOfColumn(static_cast<std::size_t>(n));
    std::vector<int> parent(static_cast<std::size_t>(count), -1);
    std::vector<double> work(static_cast<std::size_t>(count));
    for (int s = 0; s < count; ++s) {
      const Supernode node = supernode(s);
      for (int c = 0; c < node.columns; ++c) superOfColumn[node.first + c] = s;
      work[s] = static_cast<double>(node.rows) * node.columns;
    }
    std::vector<std::vector<int>> children(static_cast<std::size_t>(count));
    std::vector<int> roots;
    for (int s = 0; s < count; ++s) {
      const Supernode node = supernode(s);
      if (node.rows > node.columns) {
        parent[s] = superOfColumn[node.rowIndex[node.columns]];
        children[parent[s]].push_back(s);
      } else {
        roots.push_back(s);
      }
    }
    std::vector<double> subtreeWork = work;  // Children come before their parents.
    for (int s = 0; s < count; ++s) {
      if (parent[s] >= 0) subtreeWork[parent[s]] += subtreeWork[s];
    }

    // Greedy: hand the candidate subtrees, largest first, to the least loaded thread; while the result is
    // unbalanced, move the largest candidate to the top and its children into the candidates.
    SolveSchedule schedule;
    std::vector<int> candidates = roots;
    std::vector<int> owner;
    const double total = std::accumulate(work.begin(), work.end(), 0.0);
    for (;;) {
      std::sort(candidates.begin(), candidates.end(), [&](int a, int b) { return subtreeWork[a] > subtreeWork[b]; });
      std::vector<double> load(static_cast<std::size_t>(threads), 0.0);
      owner.assign(candidates.size(), 0);
      for (std::size_t k = 0; k < candidates.size(); ++k) {
        const auto least = std::min_element(load.begin(), load.end()) - load.begin();
        owner[k] = static_cast<int>(least);
        load[least] += subtreeWork[candidates[k]];
      }
      const double busiest = *std::max_element(load.begin(), load.end());
      double topWork = 0;
      for (const int s : schedule.top) topWork += work[s];
      const double mean = (total - topWork) / threads;
      if (threads == 1 || busiest <= (1 + kBalanceSlack) * mean || schedule.top.size() >= kMaxTopSupernodes ||
          candidates.empty()) {
        break;
      }
      const int largest = candidates.front();
      candidates.erase(candidates.begin());
      schedule.top.push_back(largest);
      candidates.insert(candidates.end(), children[largest].begin(), children[largest].end());
    }

    // Each candidate's subtree goes to its owner.
    std::vector<int> assigned(static_cast<std::size_t>(count), -1);
    for (std::size_t k = 0; k < candidates.size(); ++k) assigned[candidates[k]] = owner[k];
    for (int s = count - 1; s >= 0; --s) {  // Parents after children: walk down from each candidate.
      if (assigned[s] < 0 && parent[s] >= 0 && assigned[parent[s]] >= 0 &&
          std::find(schedule.top.begin(), schedule.top.end(), s) == schedule.top.end()) {
        assigned[s] = assigned[parent[s]];
      }
    }
    schedule.threadSupernodes.assign(static_cast<std::size_t>(threads), {});
    for (int s = 0; s < count; ++s) {
      if (assigned[s] >= 0) schedule.threadSupernodes[assigned[s]].push_back(s);
    }
    std::sort(schedule.top.begin(), schedule.top.end());
    schedule.topSlot.assign(static_cast<std::size_t>(n), -1);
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
  void down(int s, Eigen::MatrixX3d& below, RowMajorX3* topUpdate) {
    double* y = work_.data();
    const Supernode node = supernode(s);
    const int extra = node.rows - node.columns;
    // The rows below the diagonal block accumulate in three separate columns so that the inner loops vectorize.
    double* t0 = below.col(0).data();
    double* t1 = below.col(1).data();
    double* t2 = below.col(2).data();
    std::fill(t0, t0 + extra, 0.0);
    std::fill(t1, t1 + extra, 0.0);
    std::fill(t2, t2 + extra, 0.0);
    for (int c = 0; c < node.columns; ++c) {
      const double* column = node.block + static_cast<std::ptrdiff_t>(c) * node.rows;
      double* yc = y + 3 * (node.first + c);
      const double inverse = inverseDiagonal_[node.first + c];
      const double y0 = yc[0] *= inverse;
      const double y1 = yc[1] *= inverse;
      const double y2 = yc[2] *= inverse;
      for (int r = c + 1; r < node.columns; ++r) {
        double* yr = y + 3 * (node.first + r);
        yr[0] -= column[r] * y0;
        yr[1] -= column[r] * y1;
        yr[2] -= column[r] * y2;
      }
      const double* l = column + node.columns;
      for (int r = 0; r < extra; ++r) {
        t0[r] += l[r] * y0;
        t1[r] += l[r] * y1;
        t2[r] += l[r] * y2;
      }
    }
    for (int r = 0; r < extra; ++r) {
      const int row = node.rowIndex[node.columns + r];
      const int slot = topUpdate ? schedule_.topSlot[row] : -1;
      double* target = slot >= 0 ? topUpdate->data() + 3 * slot : y + 3 * row;
      target[0] -= t0[r];
      target[1] -= t1[r];
      target[2] -= t2[r];
    }
  }

  // Lᵀ x = y for one supernode; every row it reads is already final.
  void up(int s, Eigen::MatrixX3d& below) {
    using ConstVector = Eigen::Map<const Eigen::VectorXd>;
    double* y = work_.data();
    const Supernode node = supernode(s);
    const int extra = node.rows - node.columns;
    double* t0 = below.col(0).data();
    double* t1 = below.col(1).data();
    double* t2 = below.col(2).data();
    for (int r = 0; r < extra; ++r) {
      const double* yr = y + 3 * node.rowIndex[node.columns + r];
      t0[r] = yr[0];
      t1[r] = yr[1];
      t2[r] = yr[2];
    }
    const ConstVector b0(t0, extra), b1(t1, extra), b2(t2, extra);
    for (int c = node.columns - 1; c >= 0; --c) {
      const double* column = node.block + static_cast<std::ptrdiff_t>(c) * node.rows;
      const ConstVector l(column + node.columns, extra);
      double* yc = y + 3 * (node.first + c);
      // Eigen's dot products are vectorized (the compiler may not reorder a plain loop's sum).
      double y0 = yc[0] - l.dot(b0);
      double y1 = yc[1] - l.dot(b1);
      double y2 = yc[2] - l.dot(b2);
      for (int r = c + 1; r < node.columns; ++r) {
        const double* yr = y + 3 * (node.first + r);
        y0 -= column[r] * yr[0];
        y1 -= column[r] * yr[1];
        y2 -= column[r] * yr[2];
      }
      const double inverse = inverseDiagonal_[node.first + c];
      yc[0] = y0 * inverse;
      yc[1] = y1 * inverse;
      yc[2] = y2 * inverse;
    }
  }

  // P A Pᵀ = L Lᵀ, so (P b)_k = b_perm[k] and x_perm[k] = (Pᵀ-solved)_k, over thread t's columns.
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
    for (const int s : schedule_.threadSupernodes[t]) down(s, below_[t], parallel ? &topUpdates_[t] : nullptr);
  }

  // The top alone, once every thread's subtrees are swept down: their updates are added, then both sweeps.
  void sweepTop() {
    double* y = work_.data();
    for (const int s : schedule_.top) {
      const Supernode node = supernode(s);
      for (int c = 0; c < node.columns; ++c) {
        const int slot = schedule_.topSlot[node.first + c];
        for (const RowMajorX3& update : topUpdates_) {
          for (int k = 0; k < 3; ++k) y[3 * (node.first + c) + k] += update(slot, k);
        }
      }
    }
    for (const int s : schedule_.top) down(s, below_[0], nullptr);
    for (auto s = schedule_.top.rbegin(); s != schedule_.top.rend(); ++s) up(*s, below_[0]);
  }

  void sweepUp(int t) {
    const auto& mine = schedule_.threadSupernodes[t];
    for (auto s = mine.rbegin(); s != mine.rend(); ++s) up(*s, below_[t]);
  }

  cholmod_common common_{};
  cholmod_factor* factor_ = nullptr;
  SolveSchedule schedule_;
  RowMajorX3 work_;                         // The permuted right-hand side, then the solution, n by 3.
  std::vector<double> inverseDiagonal_;     // 1 / L_jj, n.
  std::vector<Eigen::MatrixX3d> below_;     // Per thread: one supernode's rows below its diagonal block, by 3.
  std::vector<RowMajorX3> topUpdates_;      // Per thread: its subtrees' updates of the top rows, by 3.
};

}  // namespace

std::unique_ptr<LinearBackend> makeCholmodBackend() { return std::make_unique<CholmodBackend>(); }

}  // namespace arap
