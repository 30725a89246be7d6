#pragma once
// A factored sparse symmetric positive definite matrix that solves for several right-hand sides at once.

#include <Eigen/Sparse>
#include <memory>
#include <string>

#include "arap/solver_options.h"

namespace arap {

/// n by 3 rows (positions, right-hand sides) with each row's three coordinates together: the local step, the
/// right-hand side and the triangular sweeps gather a row's neighbours, and one cache line per neighbour beats three.
using PointRows = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// What the latest factorization spent, phase by phase (zeros where a backend does not tell them apart).
struct FactorPhases {
  double analyzeMs = 0;        ///< The fill-reducing ordering and the symbolic analysis.
  double numericMs = 0;        ///< The numerical factorization.
  double setupMs = 0;          ///< Our preparation of the factor for the solves (packing, the threads' schedule).
  std::string ordering;        ///< The ordering used ("AMD", "METIS", ...); empty when not known.
  double factorEntries = 0;    ///< Entries of the factor L.
};

/// A sparse factorization kept between solves.
class LinearBackend {
 public:
  virtual ~LinearBackend() = default;
  /// The phases of the latest factor().
  virtual FactorPhases phases() const { return {}; }
  /// Factors `A` (n by n); returns false when the factorization breaks down.
  virtual bool factor(const Eigen::SparseMatrix<double>& A) = 0;
  /// Solves A·x = rhs for the n by 3 `rhs`, writing n by 3 `x`.
  virtual void solve(const Eigen::MatrixX3d& rhs, Eigen::MatrixX3d& x) = 0;
};

/// The backend for `backend`: Eigen's SparseLU (COLAMD ordering); for Cholesky, a supernodal LLᵀ on CHOLMOD's
/// analysis when the build found libsuitesparse-dev (ARAP_WITH_CHOLMOD), else Eigen's simplicial LDLᵀ (AMD ordering),
/// both solved with a three-column substitution of our own.
std::unique_ptr<LinearBackend> makeLinearBackend(Backend backend);

#ifdef ARAP_WITH_CHOLMOD
/// CHOLMOD's analysis, then the project's own supernodal factorization (supernodal_cholesky.h) and three-column
/// supernodal solve (supernodal_sweeps.cpp).
std::unique_ptr<LinearBackend> makeCholmodBackend();
#endif

}  // namespace arap
