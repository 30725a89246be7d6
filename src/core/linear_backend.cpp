#include "linear_backend.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

namespace arap {
namespace {

// Eigen's sparse solvers share one interface; this adapts any of them.
template <typename EigenSolver>
class EigenBackend final : public LinearBackend {
 public:
  bool factor(const Eigen::SparseMatrix<double>& A) override {
    solver_.analyzePattern(A);
    if (solver_.info() != Eigen::Success) return false;
    solver_.factorize(A);
    return solver_.info() == Eigen::Success;
  }
  void solve(const Eigen::MatrixX3d& rhs, Eigen::MatrixX3d& x) override { x = solver_.solve(rhs); }

 private:
  EigenSolver solver_;
};

}  // namespace

std::unique_ptr<LinearBackend> makeLinearBackend(Backend backend) {
  switch (backend) {
    case Backend::LU:
      return std::make_unique<EigenBackend<Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>>>>();
    case Backend::Cholesky:
      return std::make_unique<EigenBackend<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>>();
  }
  return nullptr;
}

}  // namespace arap
