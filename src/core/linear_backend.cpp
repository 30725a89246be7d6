#include "linear_backend.h"

#include <algorithm>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#ifdef ARAP_WITH_CHOLMOD
#include <cholmod.h>
#endif

namespace arap {
namespace {

using RowMajorX3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

// Eigen's SparseLU (COLAMD ordering), the design's original backend; Eigen solves its three columns one by one.
class SparseLuBackend final : public LinearBackend {
 public:
  bool factor(const Eigen::SparseMatrix<double>& A) override {
    solver_.analyzePattern(A);
    if (solver_.info() != Eigen::Success) return false;
    solver_.factorize(A);
    return solver_.info() == Eigen::Success;
  }
  void solve(const Eigen::MatrixX3d& rhs, Eigen::MatrixX3d& x) override { x = solver_.solve(rhs); }

 private:
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> solver_;
};

// Triangular substitutions on a lower-triangular factor in compressed columns, carrying the three coordinates of
// each row together (row-major `y`, n by 3): one pass over the factor instead of one per column, which matters
// because the solve is bound by memory bandwidth. With `unitDiagonal` the columns hold only the entries below the
// diagonal; otherwise each column starts with its diagonal entry.
void forwardSubstitute(const int* outer, const int* inner, const double* value, int n, bool unitDiagonal,
                       double* y) {
  for (int j = 0; j < n; ++j) {
    int p = outer[j];
    if (!unitDiagonal) {
      const double inverse = 1.0 / value[p++];
      for (int c = 0; c < 3; ++c) y[3 * j + c] *= inverse;
    }
    const double y0 = y[3 * j], y1 = y[3 * j + 1], y2 = y[3 * j + 2];
    for (; p < outer[j + 1]; ++p) {
      double* row = y + 3 * inner[p];
      row[0] -= value[p] * y0;
      row[1] -= value[p] * y1;
      row[2] -= value[p] * y2;
    }
  }
}

// Solves Lᵀ x = y in place, for L as forwardSubstitute takes it.
void backSubstitute(const int* outer, const int* inner, const double* value, int n, bool unitDiagonal, double* y) {
  for (int j = n - 1; j >= 0; --j) {
    const int first = outer[j] + (unitDiagonal ? 0 : 1);
    double y0 = y[3 * j], y1 = y[3 * j + 1], y2 = y[3 * j + 2];
    for (int p = first; p < outer[j + 1]; ++p) {
      const double* row = y + 3 * inner[p];
      y0 -= value[p] * row[0];
      y1 -= value[p] * row[1];
      y2 -= value[p] * row[2];
    }
    const double scale = unitDiagonal ? 1.0 : 1.0 / value[outer[j]];
    y[3 * j] = y0 * scale;
    y[3 * j + 1] = y1 * scale;
    y[3 * j + 2] = y2 * scale;
  }
}

// Eigen's simplicial LDLᵀ (AMD ordering) for the factorization, with the three-column substitutions above.
class SimplicialLdltBackend final : public LinearBackend {
 public:
  bool factor(const Eigen::SparseMatrix<double>& A) override {
    solver_.analyzePattern(A);
    if (solver_.info() != Eigen::Success) return false;
    solver_.factorize(A);
    if (solver_.info() != Eigen::Success) return false;
    const auto& D = solver_.vectorD();
    // A zero pivot means the free block is singular; LDLᵀ would not report it.
    if (!(D.array().abs() > 0).all() || !D.allFinite()) return false;
    inverseD_ = D.cwiseInverse();
    work_.resize(A.rows(), 3);
    return true;
  }

  void solve(const Eigen::MatrixX3d& rhs, Eigen::MatrixX3d& x) override {
    const auto& L = solver_.matrixL().nestedExpression();  // Strictly lower, unit diagonal implied.
    const auto n = static_cast<int>(L.cols());
    work_ = solver_.permutationP() * rhs;  // P A Pᵀ = L D Lᵀ
    forwardSubstitute(L.outerIndexPtr(), L.innerIndexPtr(), L.valuePtr(), n, true, work_.data());
    work_.array().colwise() *= inverseD_.array();
    backSubstitute(L.outerIndexPtr(), L.innerIndexPtr(), L.valuePtr(), n, true, work_.data());
    x.noalias() = solver_.permutationPinv() * work_;  // x = Pᵀ v
  }

 private:
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
  Eigen::VectorXd inverseD_;
  RowMajorX3 work_;  // Row-major so that a vertex's three coordinates sit together.
};

#ifdef ARAP_WITH_CHOLMOD
// CHOLMOD's supernodal LLᵀ (its own choice of AMD or METIS ordering), whose dense supernodes let an optimized BLAS
// factor several times faster than a simplicial method. The solve is ours: CHOLMOD hands three right-hand sides to
// BLAS routines made for many, and a sparse substitution pays an index per nonzero. Here each supernode's dense
// block (nr rows by nc columns, column-major; its first nc rows are its own columns) is swept once with the three
// coordinates of a row kept together, and rows outside the supernode are gathered or scattered once each.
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
    below_.resize(static_cast<Eigen::Index>(factor_->maxesize), 3);
    return true;
  }

  void solve(const Eigen::MatrixX3d& rhs, Eigen::MatrixX3d& x) override {
    const int n = static_cast<int>(factor_->n);
    const int* perm = static_cast<const int*>(factor_->Perm);
    for (int k = 0; k < n; ++k) work_.row(k) = rhs.row(perm[k]);  // P A Pᵀ = L Lᵀ, (P b)_k = b_perm[k]
    forward();
    backward();
    x.resize(n, 3);
    for (int k = 0; k < n; ++k) x.row(perm[k]) = work_.row(k);
  }

 private:
  struct Supernode {
    int first, columns, rows;  // First column, nc, nr.
    const int* rowIndex;       // nr row indices; the first nc are first .. first + nc − 1.
    const double* block;       // nr by nc, column-major.
  };
  Supernode supernode(std::size_t s) const {
    const int* super = static_cast<const int*>(factor_->super);
    const int* pi = static_cast<const int*>(factor_->pi);
    const int* px = static_cast<const int*>(factor_->px);
    return {super[s], super[s + 1] - super[s], pi[s + 1] - pi[s], static_cast<const int*>(factor_->s) + pi[s],
            static_cast<const double*>(factor_->x) + px[s]};
  }

  // L y = b, in place in work_. The rows below a supernode's diagonal block are accumulated in three separate
  // columns of below_ so that the inner loops vectorize.
  void forward() {
    double* y = work_.data();
    double* t0 = below_.col(0).data();
    double* t1 = below_.col(1).data();
    double* t2 = below_.col(2).data();
    for (std::size_t s = 0; s < factor_->nsuper; ++s) {
      const Supernode node = supernode(s);
      const int extra = node.rows - node.columns;
      std::fill(t0, t0 + extra, 0.0);
      std::fill(t1, t1 + extra, 0.0);
      std::fill(t2, t2 + extra, 0.0);
      for (int c = 0; c < node.columns; ++c) {
        const double* column = node.block + static_cast<std::ptrdiff_t>(c) * node.rows;
        double* yc = y + 3 * (node.first + c);
        const double inverse = 1.0 / column[c];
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
        double* yr = y + 3 * node.rowIndex[node.columns + r];
        yr[0] -= t0[r];
        yr[1] -= t1[r];
        yr[2] -= t2[r];
      }
    }
  }

  // Lᵀ x = y, in place in work_.
  void backward() {
    using ConstVector = Eigen::Map<const Eigen::VectorXd>;
    double* y = work_.data();
    double* t0 = below_.col(0).data();
    double* t1 = below_.col(1).data();
    double* t2 = below_.col(2).data();
    for (std::size_t s = factor_->nsuper; s-- > 0;) {
      const Supernode node = supernode(s);
      const int extra = node.rows - node.columns;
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
        const double inverse = 1.0 / column[c];
        yc[0] = y0 * inverse;
        yc[1] = y1 * inverse;
        yc[2] = y2 * inverse;
      }
    }
  }

  cholmod_common common_{};
  cholmod_factor* factor_ = nullptr;
  RowMajorX3 work_;   // The permuted right-hand side, then the solution, n by 3.
  Eigen::MatrixX3d below_;  // One supernode's rows below its diagonal block, by 3 (column-major).
};
#endif

}  // namespace

std::unique_ptr<LinearBackend> makeLinearBackend(Backend backend) {
  switch (backend) {
    case Backend::LU:
      return std::make_unique<SparseLuBackend>();
    case Backend::Cholesky:
#ifdef ARAP_WITH_CHOLMOD
      return std::make_unique<CholmodBackend>();
#else
      return std::make_unique<SimplicialLdltBackend>();
#endif
  }
  return nullptr;
}

}  // namespace arap
