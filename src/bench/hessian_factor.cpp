#include "hessian_factor.h"

#include <stdexcept>
#include <vector>

#include "free_block.h"
#include "linear_backend.h"
#include "measure.h"
#include "median.h"

namespace arap::bench {

HessianFactorCost measureHessianFactor(const BenchCase& benchCase, int repeats) {
  // The pattern of A² + A, with values that make it strictly diagonally dominant (−1 off the diagonal, one more
  // than the column's other entries on it): symmetric positive definite and well conditioned whatever A's weights.
  Eigen::SparseMatrix<double> adjacency = freeLaplacianBlock(benchCase);
  for (int column = 0; column < adjacency.outerSize(); ++column) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(adjacency, column); it; ++it) it.valueRef() = 1;
  }
  Eigen::SparseMatrix<double> identity(adjacency.rows(), adjacency.cols());
  identity.setIdentity();  // A vertex in no triangle (some scans have them) keeps its diagonal.
  const Eigen::SparseMatrix<double> twoRing = adjacency * adjacency + identity;
  Eigen::Matrix3d C;
  C << 2, 0.5, 0.5, 0.5, 2, 0.5, 0.5, 0.5, 2;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(9 * static_cast<std::size_t>(twoRing.nonZeros()));
  for (int column = 0; column < twoRing.outerSize(); ++column) {
    const double diagonal = static_cast<double>(twoRing.col(column).nonZeros());
    for (Eigen::SparseMatrix<double>::InnerIterator it(twoRing, column); it; ++it) {
      const double value = it.row() == column ? diagonal : -1.0;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) entries.emplace_back(3 * it.row() + a, 3 * column + b, value * C(a, b));
      }
    }
  }
  Eigen::SparseMatrix<double> H(3 * twoRing.rows(), 3 * twoRing.cols());
  H.setFromTriplets(entries.begin(), entries.end());

  HessianFactorCost cost;
  cost.rows = H.rows();
  std::vector<double> numeric, solve;
  const std::unique_ptr<LinearBackend> backend = makeLinearBackend(Backend::Cholesky);
  const Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Ones(H.rows(), 3);
  Eigen::MatrixX3d x;
  for (int repeat = 0; repeat < repeats; ++repeat) {
    if (!backend->factor(H)) throw std::runtime_error(benchCase.name + ": the Hessian-pattern factorization failed.");
    numeric.push_back(backend->phases().numericMs);
    cost.factorEntries = backend->phases().factorEntries;
    const auto start = Clock::now();
    backend->solve(rhs, x);
    solve.push_back(millisecondsSince(start));
  }
  cost.numericMs = median(numeric);
  cost.solveMs = median(solve);
  return cost;
}

}  // namespace arap::bench
