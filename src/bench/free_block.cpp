#include "free_block.h"

#include <vector>

#include "arap/cotan_weights.h"

namespace arap::bench {

Eigen::SparseMatrix<double> freeLaplacianBlock(const BenchCase& benchCase) {
  const auto n = static_cast<int>(benchCase.rest.rows());
  std::vector<int> index(static_cast<std::size_t>(n), 0);
  for (const int v : benchCase.constraints.stable) index[v] = -1;
  for (const HandleGroup& group : benchCase.constraints.handles) {
    for (const int v : group.vertices) index[v] = -1;
  }
  int free = 0;
  for (int& i : index) i = i < 0 ? -1 : free++;
  const Eigen::SparseMatrix<double> L = laplacian(
      benchCase.triangles, cornerWeights(benchCase.rest, benchCase.triangles, Weighting::Cotangent), n);
  std::vector<Eigen::Triplet<double>> entries;
  for (int column = 0; column < L.outerSize(); ++column) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, column); it; ++it) {
      if (index[it.row()] >= 0 && index[column] >= 0) entries.emplace_back(index[it.row()], index[column], it.value());
    }
  }
  Eigen::SparseMatrix<double> A(free, free);
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

}  // namespace arap::bench
