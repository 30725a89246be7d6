// Left-looking, as CHOLMOD's supernodal factorization: each supernode gathers its columns of P A Pᵀ into its dense
// block, subtracts the update of every earlier supernode whose rows reach its columns (one dense product per such
// supernode, BLAS's dsyrk and dgemm, scattered through a map of its rows), then factors its diagonal block (dpotrf)
// and solves for the rows below (dtrsm). A supernode reads only its descendants, so disjoint subtrees are independent:
// here each thread takes whole subtrees, and only the top of the tree is left to one thread.
//
// Why not CHOLMOD's own (cholmod_factorize)? Its assembly loops open OpenMP regions of their own, each waking and
// switching threads, and Debian builds it for a team of four whatever the cores. `arap_bench factor` times both on
// the same analysis, and the benchmark's phase table says whether this one still earns its keep.

#include "supernodal_cholesky.h"

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <numeric>

extern "C" {
// BLAS and LAPACK, Fortran calling convention (the trailing lengths are those of the character arguments).
void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k, const double* alpha, const double* a,
            const int* lda, const double* beta, double* c, const int* ldc, std::size_t, std::size_t);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
            const int* ldc, std::size_t, std::size_t);
void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info, std::size_t);
void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m, const int* n,
            const double* alpha, const double* a, const int* lda, double* b, const int* ldb, std::size_t, std::size_t,
            std::size_t, std::size_t);
}

namespace arap {
namespace {

// The lower triangle of P A Pᵀ by columns (rows within a column in no particular order).
struct PermutedLower {
  std::vector<int> start;  // n + 1.
  std::vector<int> row;
  std::vector<double> value;
};

PermutedLower permuteLower(const Eigen::SparseMatrix<double>& A, const int* perm) {
  const int n = static_cast<int>(A.cols());
  std::vector<int> inverse(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) inverse[perm[k]] = k;
  PermutedLower C;
  C.start.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int j = 0; j < n; ++j) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
      if (it.row() >= j) ++C.start[std::min(inverse[it.row()], inverse[j]) + 1];
    }
  }
  std::partial_sum(C.start.begin(), C.start.end(), C.start.begin());
  C.row.resize(static_cast<std::size_t>(C.start[n]));
  C.value.resize(static_cast<std::size_t>(C.start[n]));
  std::vector<int> next(C.start.begin(), C.start.end() - 1);
  for (int j = 0; j < n; ++j) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
      if (it.row() < j) continue;
      const int a = inverse[it.row()], b = inverse[j];
      const int at = next[std::min(a, b)]++;
      C.row[at] = std::max(a, b);
      C.value[at] = it.value();
    }
  }
  return C;
}

// Supernode d updates supernode s (an ancestor) from row firstRow of d's rows: its rows firstRow .. pastRow − 1 fall
// in s's columns and give the update's columns; all of its rows from firstRow on give the update's rows.
struct Update {
  int from;
  int firstRow;
  int pastRow;
};

// The updates each supernode receives, ascending by sender: the fixed order in which they are summed.
struct UpdateLists {
  std::vector<int> start;  // nsuper + 1.
  std::vector<Update> items;
  std::ptrdiff_t largest = 0;  // The most values one update's product takes.
};

UpdateLists updateLists(const SupernodalLayout& layout) {
  const std::vector<int> superOfColumn = supernodeOfColumns(layout);
  UpdateLists lists;
  lists.start.assign(static_cast<std::size_t>(layout.supernodes) + 1, 0);
  // Two passes over each supernode's rows below its columns, grouped by the supernode they fall in: count, then fill.
  const auto forEachUpdate = [&](auto&& visit) {
    for (int d = 0; d < layout.supernodes; ++d) {
      const int* rows = layout.rows(d);
      const int rowCount = layout.rowCount(d);
      for (int r = layout.columnCount(d); r < rowCount;) {
        const int s = superOfColumn[rows[r]];
        const int end = layout.firstColumn(s) + layout.columnCount(s);
        int past = r;
        while (past < rowCount && rows[past] < end) ++past;
        visit(s, d, r, past);
        r = past;
      }
    }
  };
  forEachUpdate([&](int s, int, int, int) { ++lists.start[s + 1]; });
  std::partial_sum(lists.start.begin(), lists.start.end(), lists.start.begin());
  lists.items.resize(static_cast<std::size_t>(lists.start[layout.supernodes]));
  std::vector<int> next(lists.start.begin(), lists.start.end() - 1);
  forEachUpdate([&](int s, int d, int first, int past) {
    lists.items[next[s]++] = {d, first, past};
    const std::ptrdiff_t values = static_cast<std::ptrdiff_t>(past - first) * (layout.rowCount(d) - first);
    lists.largest = std::max(lists.largest, values);
  });
  return lists;
}

// One thread's scratch: where each row sits in the supernode being factored, and an update's product.
struct Workspace {
  std::vector<int> position;  // n.
  std::vector<double> product;
};

class Factorization {
 public:
  Factorization(const SupernodalLayout& layout, const PermutedLower& C, const UpdateLists& updates, double* values)
      : layout_(layout), C_(C), updates_(updates), values_(values) {}

  // Supernode s: its columns of C, minus its updates, factored. False when its diagonal block is not positive
  // definite.
  bool factor(int s, Workspace& work) const {
    const int first = layout_.firstColumn(s), nc = layout_.columnCount(s), nr = layout_.rowCount(s);
    const int* rows = layout_.rows(s);
    double* block = values_ + layout_.px[s];
    std::fill_n(block, static_cast<std::ptrdiff_t>(nr) * nc, 0.0);
    for (int r = 0; r < nr; ++r) work.position[rows[r]] = r;
    for (int c = 0; c < nc; ++c) {
      double* column = block + static_cast<std::ptrdiff_t>(c) * nr;
      for (int k = C_.start[first + c]; k < C_.start[first + c + 1]; ++k) {
        column[work.position[C_.row[k]]] += C_.value[k];
      }
    }
    for (int u = updates_.start[s]; u < updates_.start[s + 1]; ++u) subtract(updates_.items[u], s, block, work);
    int info = 0;
    dpotrf_("L", &nc, block, &nr, &info, 1);
    if (info != 0) return false;
    const int below = nr - nc;
    if (below > 0) {
      const double one = 1.0;
      dtrsm_("R", "L", "T", "N", &below, &nc, &one, block, &nr, block + nc, &nr, 1, 1, 1, 1);
    }
    return true;
  }

 private:
  // block −= L_d[rows from firstRow] · L_d[rows in s's columns]ᵀ, its lower part, scattered into s's rows and columns.
  void subtract(const Update& update, int s, double* block, Workspace& work) const {
    const int d = update.from, p1 = update.firstRow, p2 = update.pastRow;
    const int ncd = layout_.columnCount(d), nrd = layout_.rowCount(d);
    const int* rowsD = layout_.rows(d);
    const int m1 = p2 - p1;   // The update's columns: d's rows in s's columns.
    const int m2 = nrd - p1;  // Its rows: d's rows from p1 on.
    const double* Ld = values_ + layout_.px[d];
    double* product = work.product.data();
    const double one = 1.0, zero = 0.0;
    dsyrk_("L", "N", &m1, &ncd, &one, Ld + p1, &nrd, &zero, product, &m2, 1, 1);
    const int rest = m2 - m1;
    if (rest > 0) {
      dgemm_("N", "T", &rest, &m1, &ncd, &one, Ld + p2, &nrd, Ld + p1, &nrd, &zero, product + m1, &m2, 1, 1);
    }
    const int nr = layout_.rowCount(s);
    const int first = layout_.firstColumn(s);
    for (int j = 0; j < m1; ++j) {
      double* column = block + static_cast<std::ptrdiff_t>(rowsD[p1 + j] - first) * nr;
      const double* from = product + static_cast<std::ptrdiff_t>(j) * m2;
      for (int i = j; i < m2; ++i) column[work.position[rowsD[p1 + i]]] -= from[i];
    }
  }

  const SupernodalLayout& layout_;
  const PermutedLower& C_;
  const UpdateLists& updates_;
  double* values_;
};

}  // namespace

std::vector<double> factorWork(const SupernodalLayout& layout) {
  std::vector<double> work(static_cast<std::size_t>(layout.supernodes));
  for (int s = 0; s < layout.supernodes; ++s) {
    // Its own block and, about, the updates it sends (nc·nr² multiply-adds), and a cost per row for the scatter.
    const double nc = layout.columnCount(s), nr = layout.rowCount(s);
    work[s] = nc * nr * nr + 16 * nr;
  }
  return work;
}

bool factorSupernodes(const SupernodalLayout& layout, const Eigen::SparseMatrix<double>& A, const int* perm,
                      const SubtreeSplit& split, double* values) {
  const PermutedLower C = permuteLower(A, perm);
  const UpdateLists updates = updateLists(layout);
  const Factorization factorization(layout, C, updates, values);
  const int parts = static_cast<int>(split.parts.size());
  const int team = partsTeam(parts);
  std::atomic<bool> definite{true};
#pragma omp parallel num_threads(team) if (team > 1)
  {
    Workspace work{std::vector<int>(static_cast<std::size_t>(layout.columns)),
                   std::vector<double>(static_cast<std::size_t>(updates.largest))};
    forThisThreadsParts(parts, [&](int t) {
      for (const int s : split.parts[t]) {
        if (!definite.load(std::memory_order_relaxed)) break;
        if (!factorization.factor(s, work)) definite = false;
      }
    });
#pragma omp barrier
#pragma omp single
    for (const int s : split.top) {
      if (!definite.load(std::memory_order_relaxed)) break;
      if (!factorization.factor(s, work)) definite = false;
    }
  }
  return definite;
}

}  // namespace arap
