#include "factor_compare.h"

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "arap/atomic_file.h"
#include "bench_case.h"
#include "cholmod_setup.h"
#include "free_block.h"
#include "linear_backend.h"
#include "measure.h"
#include "median.h"

namespace arap::bench {
namespace {

// CHOLMOD's supernodal analysis of `A` with the backend's settings (AMD alone, postordered), and its own
// numeric factorization on it, timed.
class CholmodOwn {
 public:
  explicit CholmodOwn(const Eigen::SparseMatrix<double>& A) : view_(lowerTriangleView(A)) {
    startCholmodForBackend(common_);
    factor_ = cholmod_analyze(&view_, &common_);
    if (!factor_ || !factor_->is_super) throw std::runtime_error("CHOLMOD's analysis is not supernodal");
  }
  ~CholmodOwn() {
    cholmod_free_factor(&factor_, &common_);
    cholmod_finish(&common_);
  }
  CholmodOwn(const CholmodOwn&) = delete;
  CholmodOwn& operator=(const CholmodOwn&) = delete;

  double factorMs() {
    const auto start = Clock::now();
    if (!cholmod_factorize(&view_, factor_, &common_) || common_.status != CHOLMOD_OK) {
      throw std::runtime_error("cholmod_factorize failed");
    }
    return millisecondsSince(start);
  }

 private:
  cholmod_common common_{};
  cholmod_sparse view_{};
  cholmod_factor* factor_ = nullptr;
};

}  // namespace

void runFactorCompare(const FactorCompareSettings& settings) {
  const BenchCase benchCase = loadBenchCase(settings.spec);
  requireSurface(benchCase, "factor", "factors a surface's Laplacian");
  const Eigen::SparseMatrix<double> A = freeLaplacianBlock(benchCase);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int threadLimit = cores;
#ifdef _OPENMP
  threadLimit = omp_get_thread_limit();
#endif

  // Ours first: the backend keeps the BLAS on one thread, as the solver has it.
  std::vector<double> ours, cholmodOneBlas, cholmodAllBlas;
  double entries = 0;
  for (int repeat = 0; repeat < settings.repeats; ++repeat) {
    const std::unique_ptr<LinearBackend> backend = makeCholmodBackend();
    if (!backend->factor(A)) throw std::runtime_error("our factorization failed");
    ours.push_back(backend->phases().numericMs);
    entries = backend->phases().factorEntries;
  }
  {
    CholmodOwn cholmod(A);
    for (int repeat = 0; repeat < settings.repeats; ++repeat) {
      setOpenBlasThreads(1);
      cholmodOneBlas.push_back(cholmod.factorMs());
      setOpenBlasThreads(cores);
      cholmodAllBlas.push_back(cholmod.factorMs());
    }
    setOpenBlasThreads(1);
  }
  const double oursMs = median(ours);
  const double cholmodMs = std::min(median(cholmodOneBlas), median(cholmodAllBlas));
  const int bestBlas = median(cholmodOneBlas) <= median(cholmodAllBlas) ? 1 : cores;
  const std::string openmp = threadLimit <= cores ? "OpenMP limited to " + std::to_string(threadLimit) + " threads"
                                                  : "OpenMP unlimited";
  std::printf(
      "factor %-16s %8ld free  %.1e entries  numeric: ours %8.1f ms, cholmod_factorize %8.1f ms (BLAS on %d "
      "thread%s, %s, %d cores): CHOLMOD/ours %.2f×\n",
      benchCase.name.c_str(), static_cast<long>(A.rows()), entries, oursMs, cholmodMs, bestBlas,
      bestBlas == 1 ? "" : "s", openmp.c_str(), cores, cholmodMs / oursMs);
  if (!settings.jsonPath.empty()) {
    const nlohmann::json result = {{"case", benchCase.name},
                                   {"free_vertices", A.rows()},
                                   {"factor_entries", entries},
                                   {"cores", cores},
                                   {"omp_thread_limit", threadLimit},
                                   {"ours_numeric_ms", ours},
                                   {"cholmod_numeric_ms_one_blas_thread", cholmodOneBlas},
                                   {"cholmod_numeric_ms_blas_on_every_core", cholmodAllBlas},
                                   {"ours_ms", oursMs},
                                   {"cholmod_ms", cholmodMs},
                                   {"cholmod_blas_threads", bestBlas}};
    writeFileAtomically(settings.jsonPath, [&](std::ostream& out) { out << result.dump(1) << '\n'; });
  }
}

}  // namespace arap::bench
