#pragma once
// How the Cholesky backend talks to CHOLMOD: its settings for the analysis, and a view of an Eigen matrix. Shared
// with the benchmark, which times CHOLMOD's own factorization on the backend's analysis, and the tests.

#include <cholmod.h>
#include <dlfcn.h>

#include <Eigen/Sparse>
#include <cstddef>

namespace arap {

/// Starts `common` with the backend's settings: no printing or error handler (failures are read from its status),
/// a supernodal factor, AMD alone and postordered. By default CHOLMOD also tries METIS when AMD's fill looks high, as
/// it does on the long bars; there METIS's analysis took ten times AMD's for a factor a few percent smaller, and
/// neither the numeric factorization nor the solves were faster with it. Pair with cholmod_finish.
inline void startCholmodForBackend(cholmod_common& common) {
  cholmod_start(&common);
  common.print = 0;
  common.error_handler = nullptr;
  common.supernodal = CHOLMOD_SUPERNODAL;
  common.nmethods = 1;
  common.method[0].ordering = CHOLMOD_AMD;
  common.postorder = 1;
}

/// CHOLMOD's view of `A` (n by n, compressed columns), read as symmetric from its lower triangle (stype −1), without
/// a copy: `A` must outlive the view. CHOLMOD's analysis and factorization only read through it.
inline cholmod_sparse lowerTriangleView(const Eigen::SparseMatrix<double>& A) {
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
  return view;
}

/// Sets OpenBLAS's thread count when the BLAS linked is OpenBLAS (found at run time, so that any BLAS links);
/// does nothing otherwise.
inline void setOpenBlasThreads(int threads) {
  using SetThreads = void (*)(int);
  if (const auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(threads);
}

}  // namespace arap
