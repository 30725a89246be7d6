#include "linear_backend.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

namespace arap {
namespace {

// Eigen's SparseLU (COLAMD ordering), the design's original backend; Eigen solves its three columns one by one.
class SparseLuBackend final : public LinearBackend {
 public:
  bool factor(const Eigen::SparseMatrix<double>& A) override {
    // SparseLU's analyzePattern only orders the columns and sets no status: info() is defined after factorize only
    // (before it, Eigen asserts, and under NDEBUG it reads an uninitialized member).
    solver_.analyzePattern(A);
    solver_.factorize(A);
    return solver_.info() == Eigen::Success;
  }
  void solve(const Eigen::MatrixX3d& rhs, Eigen::MatrixX3d& x) override { x = solver_.solve(rhs); }

 private:
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> solver_;
};

// Triangular substitutions on a unit lower-triangular factor whose compressed columns hold the entries below the
// diagonal, carrying the three coordinates of each row together (row-major `y`, n by 3): one pass over the factor
// instead of one per column, which matters because the solve is bound by memory traffic.
void forwardSubstitute(const int* outer, const int* inner, const double* value, int n, double* y) {
  for (int j = 0; j < n; ++j) {
    const double y0 = y[3 * j], y1 = y[3 * j + 1], y2 = y[3 * j + 2];
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      double* row = y + 3 * inner[p];
      row[0] -= value[p] * y0;
      row[1] -= value[p] * y1;
      row[2] -= value[p] * y2;
    }
  }
}

// Solves Lᵀ x = y in place, for L as forwardSubstitute takes it.
void backSubstitute(const int* outer, const int* inner, const double* value, int n, double* y) {
  for (int j = n - 1; j >= 0; --j) {
    double y0 = y[3 * j], y1 = y[3 * j + 1], y2 = y[3 * j + 2];
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      const double* row = y + 3 * inner[p];
      y0 -= value[p] * row[0];
      y1 -= value[p] * row[1];
      y2 -= value[p] * row[2];
    }
    y[3 * j] = y0;
    y[3 * j + 1] = y1;
    y[3 * j + 2] = y2;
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
    forwardSubstitute(L.outerIndexPtr(), L.innerIndexPtr(), L.valuePtr(), n, work_.data());
    work_.array().colwise() *= inverseD_.array();
    backSubstitute(L.outerIndexPtr(), L.innerIndexPtr(), L.valuePtr(), n, work_.data());
    x.noalias() = solver_.permutationPinv() * work_;  // x = Pᵀ v
  }

 private:
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
  Eigen::VectorXd inverseD_;
  PointRows work_;
};

}  // namespace

std::unique_ptr<LinearBackend> makeLinearBackend(Backend backend) {
  switch (backend) {
    case Backend::LU:
      return std::make_unique<SparseLuBackend>();
    case Backend::Cholesky:
#ifdef ARAP_WITH_CHOLMOD
      return makeCholmodBackend();
#else
      return std::make_unique<SimplicialLdltBackend>();
#endif
  }
  return nullptr;
}

}  // namespace arap
