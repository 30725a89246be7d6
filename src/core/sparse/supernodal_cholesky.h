#pragma once
// The numeric supernodal Cholesky factorization P A Pᵀ = L Lᵀ over a symbolic analysis, left-looking, with the
// independent subtrees of the elimination tree factored on several threads.

#include <Eigen/Sparse>
#include <vector>

#include "supernodal_layout.h"

namespace arap {

/// Factors the symmetric positive definite `A` (n by n; its lower triangle is read) permuted by `perm` (row k of
/// P A Pᵀ is row perm[k] of A) into `values` (layout.px[nsuper] doubles, whatever they hold before; CHOLMOD's
/// column-major supernodes, the upper triangles of the diagonal blocks zero). Each of `split`'s parts runs on a thread
/// of its own when
/// the team has several (the result is the same bits whatever the team: each supernode sums its updates in one
/// fixed order), then the top on one. Returns false when A is not positive definite (numerically). Calls BLAS and
/// LAPACK (dsyrk, dgemm, dpotrf, dtrsm).
bool factorSupernodes(const SupernodalLayout& layout, const Eigen::SparseMatrix<double>& A, const int* perm,
                      const SubtreeSplit& split, double* values);

/// The floating-point work of factoring each supernode with its updates: a weight for splitSubtrees.
std::vector<double> factorWork(const SupernodalLayout& layout);

}  // namespace arap
