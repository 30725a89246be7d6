#include "linear_backend.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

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

// Eigen's simplicial LDLᵀ (AMD ordering) for the factorization, with a substitution of our own that carries the
// three coordinates together: one pass over the factor instead of Eigen's three, which matters because the solve is
// bound by memory bandwidth.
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
    const auto& L = solver_.matrixL().nestedExpression();  // Strictly lower, unit diagonal implied, column-major.
    const int* outer = L.outerIndexPtr();
    const int* inner = L.innerIndexPtr();
    const double* value = L.valuePtr();
    const auto n = static_cast<int>(L.cols());
    work_ = solver_.permutationP() * rhs;  // P A Pᵀ = L D Lᵀ
    double* y = work_.data();
    for (int j = 0; j < n; ++j) {  // L z = P b
      const double y0 = y[3 * j], y1 = y[3 * j + 1], y2 = y[3 * j + 2];
      for (int p = outer[j]; p < outer[j + 1]; ++p) {
        double* row = y + 3 * inner[p];
        row[0] -= value[p] * y0;
        row[1] -= value[p] * y1;
        row[2] -= value[p] * y2;
      }
    }
    for (int j = 0; j < n; ++j) {  // D w = z
      for (int c = 0; c < 3; ++c) y[3 * j + c] *= inverseD_[j];
    }
    for (int j = n - 1; j >= 0; --j) {  // Lᵀ v = w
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
    x.noalias() = solver_.permutationPinv() * work_;  // x = Pᵀ v
  }

 private:
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
  Eigen::VectorXd inverseD_;
  RowMajorX3 work_;  // Row-major so that a vertex's three coordinates sit together.
};

}  // namespace

std::unique_ptr<LinearBackend> makeLinearBackend(Backend backend) {
  switch (backend) {
    case Backend::LU:
      return std::make_unique<SparseLuBackend>();
    case Backend::Cholesky:
      return std::make_unique<SimplicialLdltBackend>();
  }
  return nullptr;
}

}  // namespace arap
