// The numeric supernodal factorization against CHOLMOD's own, on CHOLMOD's analysis of the same matrices.

#include <cholmod.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "arap/cotan_weights.h"
#include "cholmod_setup.h"
#include "supernodal_cholesky.h"
#include "test_meshes.h"

namespace arap {
namespace {

// Of the largest entry of L: the two factorizations sum the same products, CHOLMOD's in another order.
constexpr double kFactorAgreement = 1e-12;
// Splits as the backend makes them.
constexpr double kSlack = 0.05;
constexpr std::size_t kMaxTop = 64;

// The cotangent Laplacian of `mesh` with `shift` added to its diagonal: positive definite when shift > 0, and
// indefinite when shift < 0 (L is only semidefinite: L·1 = 0).
Eigen::SparseMatrix<double> shiftedLaplacian(const MeshData& mesh, double shift) {
  const auto n = static_cast<int>(mesh.positions.rows());
  Eigen::SparseMatrix<double> A =
      laplacian(mesh.triangles, cornerWeights(mesh.positions, mesh.triangles, Weighting::Cotangent), n);
  for (int i = 0; i < n; ++i) A.coeffRef(i, i) += shift;
  return A;
}

// CHOLMOD's supernodal analysis of a matrix (its lower triangle), and CHOLMOD's own factorization on it.
class CholmodAnalysis {
 public:
  explicit CholmodAnalysis(Eigen::SparseMatrix<double>& A) {
    cholmod_start(&common_);
    common_.print = 0;
    common_.error_handler = nullptr;
    common_.supernodal = CHOLMOD_SUPERNODAL;
    view_ = lowerTriangleView(A);
    symbolic_ = cholmod_analyze(&view_, &common_);
  }
  ~CholmodAnalysis() {
    cholmod_free_factor(&symbolic_, &common_);
    cholmod_finish(&common_);
  }
  CholmodAnalysis(const CholmodAnalysis&) = delete;
  CholmodAnalysis& operator=(const CholmodAnalysis&) = delete;

  bool supernodal() const { return symbolic_ && symbolic_->is_super; }
  SupernodalLayout layout() const {
    return {static_cast<int>(symbolic_->n),
            static_cast<int>(symbolic_->nsuper),
            static_cast<const int*>(symbolic_->super),
            static_cast<const int*>(symbolic_->pi),
            static_cast<const int*>(symbolic_->px),
            static_cast<const int*>(symbolic_->s)};
  }
  const int* perm() const { return static_cast<const int*>(symbolic_->Perm); }

  // CHOLMOD's numeric factor in the same layout.
  std::vector<double> cholmodValues() {
    cholmod_factor* numeric = cholmod_copy_factor(symbolic_, &common_);
    cholmod_factorize(&view_, numeric, &common_);
    EXPECT_EQ(common_.status, CHOLMOD_OK);
    EXPECT_TRUE(numeric->is_super);
    const auto* x = static_cast<const double*>(numeric->x);
    std::vector<double> values(x, x + layout().px[layout().supernodes]);
    cholmod_free_factor(&numeric, &common_);
    return values;
  }

 private:
  cholmod_common common_{};
  cholmod_sparse view_{};
  cholmod_factor* symbolic_ = nullptr;
};

// The largest difference between two factors' entries on or below the diagonal, and the largest entry of `a`.
std::pair<double, double> factorDifference(const SupernodalLayout& layout, const std::vector<double>& a,
                                           const std::vector<double>& b) {
  double difference = 0, largest = 0;
  for (int s = 0; s < layout.supernodes; ++s) {
    const int nr = layout.rowCount(s);
    for (int c = 0; c < layout.columnCount(s); ++c) {
      for (int r = c; r < nr; ++r) {
        const std::ptrdiff_t at = layout.px[s] + static_cast<std::ptrdiff_t>(c) * nr + r;
        const double d = std::abs(a[at] - b[at]);
        if (!(d <= difference)) difference = d;  // A NaN, a value never written, shows.
        largest = std::max(largest, std::abs(a[at]));
      }
    }
  }
  return {difference, largest};
}

// The meshes of the family and a bar large enough for the backend to split its tree (over 4,000 unknowns).
std::vector<test::NamedMesh> meshes() {
  std::vector<test::NamedMesh> all = test::meshFamily();
  all.push_back({"bar", makeBox({1, 5, 1}, {16, 80, 16})});
  return all;
}

class ThreadCount {  // Two OpenMP threads while it lives, so that a two-part split runs on two.
 public:
  ThreadCount() {
#ifdef _OPENMP
    saved_ = omp_get_max_threads();
    omp_set_num_threads(2);
#endif
  }
  ~ThreadCount() {
#ifdef _OPENMP
    omp_set_num_threads(saved_);
#endif
  }

 private:
  int saved_ = 1;
};

TEST(SupernodalCholesky, AgreesWithCholmodsOwnFactorization) {
  const ThreadCount twoThreads;
  for (auto& [name, mesh] : meshes()) {
    Eigen::SparseMatrix<double> A = shiftedLaplacian(mesh, 1e-3);
    CholmodAnalysis analysis(A);
    ASSERT_TRUE(analysis.supernodal()) << name;
    const SupernodalLayout layout = analysis.layout();
    const std::vector<double> reference = analysis.cholmodValues();
    for (const int parts : {1, 2}) {
      const SubtreeSplit split = splitSubtrees(supernodeParents(layout), factorWork(layout), parts, kSlack, kMaxTop);
      std::vector<double> values(reference.size(), std::nan(""));
      ASSERT_TRUE(factorSupernodes(layout, A, analysis.perm(), split, values.data())) << name;
      const auto [difference, largest] = factorDifference(layout, reference, values);
      EXPECT_LE(difference, kFactorAgreement * largest) << name << ", " << parts << " parts";
    }
  }
}

TEST(SupernodalCholesky, GivesTheSameBitsWhateverTheSplit) {
  const ThreadCount twoThreads;
  const MeshData bar = makeBox({1, 5, 1}, {16, 80, 16});
  Eigen::SparseMatrix<double> A = shiftedLaplacian(bar, 1e-3);
  CholmodAnalysis analysis(A);
  const SupernodalLayout layout = analysis.layout();
  const std::vector<int> parents = supernodeParents(layout);
  std::vector<double> values[2];  // Filled with different values first: none of them may show through.
  for (const int parts : {1, 2}) {
    const SubtreeSplit split = splitSubtrees(parents, factorWork(layout), parts, kSlack, kMaxTop);
    if (parts == 2) {
      ASSERT_FALSE(split.parts[0].empty());
      ASSERT_FALSE(split.parts[1].empty());
    }
    values[parts - 1].assign(static_cast<std::size_t>(layout.px[layout.supernodes]), parts == 1 ? 1.0 : 2.0);
    ASSERT_TRUE(factorSupernodes(layout, A, analysis.perm(), split, values[parts - 1].data()));
  }
  EXPECT_EQ(values[0], values[1]);  // The upper triangles of the diagonal blocks too (zero).
}

TEST(SupernodalCholesky, RefusesAMatrixThatIsNotPositiveDefinite) {
  const ThreadCount twoThreads;
  for (auto& [name, mesh] : meshes()) {
    Eigen::SparseMatrix<double> A = shiftedLaplacian(mesh, -1e-3);
    CholmodAnalysis analysis(A);
    const SupernodalLayout layout = analysis.layout();
    for (const int parts : {1, 2}) {
      const SubtreeSplit split = splitSubtrees(supernodeParents(layout), factorWork(layout), parts, kSlack, kMaxTop);
      std::vector<double> values(static_cast<std::size_t>(layout.px[layout.supernodes]));
      EXPECT_FALSE(factorSupernodes(layout, A, analysis.perm(), split, values.data()))
          << name << ", " << parts << " parts";
    }
  }
}

TEST(SplitSubtrees, PartsHoldWholeSubtreesAndTheTopTheirAncestors) {
  const MeshData bar = makeBox({1, 5, 1}, {16, 80, 16});
  Eigen::SparseMatrix<double> A = shiftedLaplacian(bar, 1e-3);
  CholmodAnalysis analysis(A);
  const SupernodalLayout layout = analysis.layout();
  const std::vector<int> parent = supernodeParents(layout);
  const SubtreeSplit split = splitSubtrees(parent, factorWork(layout), 2, kSlack, kMaxTop);
  std::vector<int> owner(parent.size(), -2);  // −1: the top.
  std::vector<int> seen(parent.size(), 0);
  for (const int s : split.top) owner[s] = -1, ++seen[s];
  for (int t = 0; t < 2; ++t) {
    EXPECT_FALSE(split.parts[t].empty());
    EXPECT_TRUE(std::is_sorted(split.parts[t].begin(), split.parts[t].end()));
    for (const int s : split.parts[t]) owner[s] = t, ++seen[s];
  }
  for (std::size_t s = 0; s < parent.size(); ++s) {
    ASSERT_EQ(seen[s], 1) << "supernode " << s << " is in " << seen[s] << " places";
    // A part's parent is in the same part or in the top; the top's parent is in the top.
    if (parent[s] >= 0) {
      EXPECT_TRUE(owner[parent[s]] == owner[s] || owner[parent[s]] == -1) << "supernode " << s;
    }
  }
}

}  // namespace
}  // namespace arap
