#include "lbfgs.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "fixed_order_sum.h"
#include "parallel_threshold.h"
#include "vector_clones.h"

namespace arap {
namespace {

// Rows (vertices) per chunk: a chunk of every vector of a pass stays in the first or second level cache while the
// pass uses it.
constexpr Eigen::Index kChunkRows = 512;

// The largest scale of the initial inverse Hessian (direction()). Larger scales settle faster on the hard cases of
// src/bench/scenes (up to 4; beyond, steps backtrack), but longer steps early on can carry the iterate over a ridge
// of the energy into another valley: on data/bar.json with spokes-and-rims, 2 and 4 settled on a creased shape of
// 3% more energy than the plain iteration's, while 1.75 and below found the plain iteration's shape there and on
// every other case measured.
constexpr double kLargestScale = 1.5;

// The chunks of a pass over `rows` rows: chunk c covers rows [c·kChunkRows, min(rows, (c+1)·kChunkRows)).
Eigen::Index chunkCount(Eigen::Index rows) { return (rows + kChunkRows - 1) / kChunkRows; }

// out[k] += Σ_i coefficients[i]·columns[i][k] for k in [begin, end).
ARAP_VECTOR_CLONES void addColumns(const float* const* columns, const double* coefficients, int count,
                                   Eigen::Index begin, Eigen::Index end, double* out) {
  for (int i = 0; i < count; ++i) {
    const float* column = columns[i];
    const double c = coefficients[i];
#pragma omp simd
    for (Eigen::Index k = begin; k < end; ++k) out[k] += c * column[k];
  }
}

// sums[i] = columns[i] · v over [begin, end).
ARAP_VECTOR_CLONES void dotColumns(const float* const* columns, int count, const double* v, Eigen::Index begin,
                                   Eigen::Index end, double* sums) {
  for (int i = 0; i < count; ++i) {
    const float* column = columns[i];
    double sum = 0;
#pragma omp simd reduction(+ : sum)
    for (Eigen::Index k = begin; k < end; ++k) sum += double(column[k]) * v[k];
    sums[i] = sum;
  }
}

// a · b over [begin, end).
ARAP_VECTOR_CLONES double dotRange(const double* a, const double* b, Eigen::Index begin, Eigen::Index end) {
  double sum = 0;
#pragma omp simd reduction(+ : sum)
  for (Eigen::Index k = begin; k < end; ++k) sum += a[k] * b[k];
  return sum;
}

// What record() reads and writes, for recordChunk().
struct RecordPass {
  const LbfgsHistory::Step& step;
  Eigen::Index rows;
  int m;  // Pairs remembered.
  float* newS;
  float* newY;
  const float* const* oldS;
  const float* const* oldY;
  double* largest;
};

// Chunk `chunk` of record()'s pass, the rows [first, end): the new pair, rounded, into its slot; the chunk's share
// of every inner product, into `sums` (4·m + 6 values, see record()); the largest vertex move in the chunk.
ARAP_VECTOR_CLONES void recordChunk(const RecordPass& pass, Eigen::Index chunk, Eigen::Index first, Eigen::Index end,
                                    double* sums) {
  const LbfgsHistory::Step& step = pass.step;
  const Eigen::Index rows = pass.rows;
  const int m = pass.m;
  float* newS = pass.newS;
  float* newY = pass.newY;
  const float* const* oldS = pass.oldS;
  const float* const* oldY = pass.oldY;
  const Eigen::Index length = end - first;
  double laplacianStep[3 * kChunkRows];
  double rowNorms[kChunkRows] = {};
  double ss = 0, yy = 0, sy = 0, sg = 0, sls = 0;
  for (int column = 0; column < 3; ++column) {
    const Eigen::Index begin = column * rows + first;
    double* ls = laplacianStep + column * kChunkRows;
#pragma omp simd reduction(+ : ss, yy, sy, sg, sls)
    for (Eigen::Index r = 0; r < length; ++r) {
      const Eigen::Index k = begin + r;
      const float s = static_cast<float>(step.x[k] - step.previousX[k]);
      const double y = step.gradient[k] - step.previousGradient[k];
      const float yRounded = static_cast<float>(y);
      newS[k] = s;
      newY[k] = yRounded;
      ls[r] = y + (step.rhs[k] - step.previousRhs[k]);
      ss += double(s) * s;
      yy += double(yRounded) * yRounded;
      sy += double(s) * yRounded;
      sg += double(s) * step.gradient[k];
      sls += double(s) * ls[r];
      rowNorms[r] += double(s) * s;
    }
  }
  for (int i = 0; i < m; ++i) {
    double sig = 0, siy = 0, yis = 0, sils = 0;
    for (int column = 0; column < 3; ++column) {
      const Eigen::Index begin = column * rows + first;
      const float* si = oldS[i] + begin;
      const float* yi = oldY[i] + begin;
      const float* s = newS + begin;
      const float* y = newY + begin;
      const double* g = step.gradient + begin;
      const double* ls = laplacianStep + column * kChunkRows;
#pragma omp simd reduction(+ : sig, siy, yis, sils)
      for (Eigen::Index r = 0; r < length; ++r) {
        sig += double(si[r]) * g[r];
        siy += double(si[r]) * y[r];
        yis += double(yi[r]) * s[r];
        sils += double(si[r]) * ls[r];
      }
    }
    sums[4 * i] = sig;
    sums[4 * i + 1] = siy;
    sums[4 * i + 2] = yis;
    sums[4 * i + 3] = sils;
  }
  double sumSquares = 0, most = 0;
  for (Eigen::Index r = 0; r < length; ++r) {
    sumSquares += rowNorms[r];
    most = std::max(most, rowNorms[r]);
  }
  double* tail = sums + 4 * m;
  tail[0] = ss, tail[1] = yy, tail[2] = sy, tail[3] = sg, tail[4] = sls, tail[5] = sumSquares;
  pass.largest[chunk] = most;
}

}  // namespace

LbfgsHistory::LbfgsHistory(int capacity, Eigen::Index size)
    : capacity_(capacity),
      size_(size),
      steps_(size, capacity + 1),
      changes_(size, capacity + 1),
      sy_(capacity + 1, capacity + 1),
      sls_(capacity + 1, capacity + 1),
      gradientDots_(static_cast<std::size_t>(capacity) + 1),
      q_(size) {
  clear();
}

void LbfgsHistory::clear() {
  order_.clear();
  spare_ = 0;
}

LbfgsHistory::StepSize LbfgsHistory::record(const Step& step) {
  const Eigen::Index rows = size_ / 3;
  const Eigen::Index chunks = chunkCount(rows);
  const int m = size();
  // Per chunk: s_iᵀ∇, s_iᵀy, y_iᵀs, s_iᵀLs for each remembered pair i, then sᵀs, yᵀy, sᵀy, sᵀ∇, sᵀLs, Σ|s_i|².
  const int count = 4 * m + 6;
  std::vector<double> partial;
  std::vector<double> largest(static_cast<std::size_t>(chunks), 0.0);
  float* newS = steps_.col(spare_).data();
  float* newY = changes_.col(spare_).data();
  std::vector<const float*> oldS, oldY;
  for (const int slot : order_) {
    oldS.push_back(steps_.col(slot).data());
    oldY.push_back(changes_.col(slot).data());
  }
  const RecordPass pass{step, rows, m, newS, newY, oldS.data(), oldY.data(), largest.data()};
  std::vector<double> dots(static_cast<std::size_t>(count));
  fixedOrderSums(rows, kChunkRows, count, partial, dots.data(),
                 [&pass](Eigen::Index chunk, Eigen::Index first, Eigen::Index end, double* sums) {
                   recordChunk(pass, chunk, first, end, sums);
                 });
  StepSize size;
  size.largestMove = std::sqrt(*std::max_element(largest.begin(), largest.end()));
  const double* tail = dots.data() + 4 * m;
  size.squaredNorm = tail[5];
  for (int i = 0; i < m; ++i) gradientDots_[static_cast<std::size_t>(order_[i])] = dots[4 * i];

  // sᵀy > 0 holds for a step along which the energy is convex; a pair that breaks it would make H indefinite.
  const double curvature = tail[2];
  if (!(curvature > 1e-12 * std::sqrt(tail[0] * tail[1]))) return size;
  const int p = spare_;
  for (int i = 0; i < m; ++i) {
    const int slot = order_[i];
    sy_(slot, p) = dots[4 * i + 1];
    sy_(p, slot) = dots[4 * i + 2];
    sls_(slot, p) = sls_(p, slot) = dots[4 * i + 3];
  }
  sy_(p, p) = curvature;
  sls_(p, p) = tail[4];
  gradientDots_[static_cast<std::size_t>(p)] = tail[3];
  if (m == capacity_) {
    spare_ = order_.front();
    order_.erase(order_.begin());
  } else {
    spare_ = m + 1;  // Slots are first used in order: m + 1 has not been yet.
  }
  order_.push_back(p);
  return size;
}

double LbfgsHistory::direction(const double* gradient,
                               const std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>& applyH0,
                               Eigen::VectorXd& z) {
  const Eigen::Index n = size_;
  const int m = size();
  // The two-loop recursion in the coefficients of the stored vectors (the "vector-free" form of Chen, Wang & Zhou
  // 2014): every inner product it needs is s_iᵀ∇ or s_iᵀy_j (from record()) or y_iᵀz0 (one pass below).
  // First loop, newest to oldest: α_i = ρ_i s_iᵀ q_i with q_i = ∇ − Σ_{j newer than i} α_j y_j.
  std::vector<double> alpha(static_cast<std::size_t>(m));
  for (int age = m - 1; age >= 0; --age) {
    const int i = order_[age];
    double sq = gradientDots_[static_cast<std::size_t>(i)];
    for (int newer = age + 1; newer < m; ++newer) sq -= alpha[newer] * sy_(i, order_[newer]);
    alpha[age] = sq / sy_(i, i);
  }
  const Eigen::Index valuesPerChunk = 3 * kChunkRows;  // The passes below are flat: any split of the values does.
  const Eigen::Index chunks = (n + valuesPerChunk - 1) / valuesPerChunk;
  const bool parallel = n >= 3 * kParallelThreshold;
  std::vector<const float*> changes, steps;
  for (const int slot : order_) {
    changes.push_back(changes_.col(slot).data());
    steps.push_back(steps_.col(slot).data());
  }
  std::vector<double> minusAlpha(static_cast<std::size_t>(m));
  for (int age = 0; age < m; ++age) minusAlpha[age] = -alpha[age];
#pragma omp parallel for schedule(static) if (parallel)
  for (Eigen::Index chunk = 0; chunk < chunks; ++chunk) {
    const Eigen::Index begin = chunk * valuesPerChunk, end = std::min(n, begin + valuesPerChunk);
    std::copy(gradient + begin, gradient + end, q_.data() + begin);
    addColumns(changes.data(), minusAlpha.data(), m, begin, end, q_.data());
  }
  applyH0(q_, z);
  if (m > 0) {
    // H0 = γ·L⁻¹ (Nocedal & Wright's scaling, eq. 7.20, for a preconditioned H0): γ = sᵀL·s / sᵀy of the newest
    // pair, the inverse Rayleigh quotient of L⁻¹·∇²E along it, is their γ when the step follows one eigenvector.
    // The steps follow the slow modes, so γ lengthens every direction the pairs have not seen; clamped to
    // [1, kLargestScale], it cut the iterations to settle on the hard cases by up to a third.
    const int newest = order_.back();
    const double gamma = std::clamp(sls_(newest, newest) / sy_(newest, newest), 1.0, kLargestScale);
    z *= gamma;
  }

  // Second loop, oldest to newest: β_i = ρ_i y_iᵀ r_i with r_i = z0 + Σ_{j older than i} (α_j − β_j) s_j; and
  // ∇ᵀz = ∇ᵀz0 + Σ (α_i − β_i) s_iᵀ∇.
  const int count = m + 1;
  std::vector<double> partial;
  std::vector<double> dots(static_cast<std::size_t>(count));
  // Split as the passes above, counted in rows: n = 3·rows values, in chunks of 3·kChunkRows values.
  fixedOrderSums(n / 3, kChunkRows, count, partial, dots.data(),
                 [&](Eigen::Index, Eigen::Index first, Eigen::Index end, double* sums) {
                   dotColumns(changes.data(), m, z.data(), 3 * first, 3 * end, sums);
                   sums[m] = dotRange(gradient, z.data(), 3 * first, 3 * end);
                 });
  double slope = dots[static_cast<std::size_t>(m)];
  if (m == 0) return slope;
  std::vector<double> weight(static_cast<std::size_t>(m));  // α_i − β_i
  for (int age = 0; age < m; ++age) {
    const int i = order_[age];
    double yr = dots[age];
    for (int older = 0; older < age; ++older) yr += weight[older] * sy_(order_[older], i);
    weight[age] = alpha[age] - yr / sy_(i, i);
    slope += weight[age] * gradientDots_[static_cast<std::size_t>(i)];
  }
#pragma omp parallel for schedule(static) if (parallel)
  for (Eigen::Index chunk = 0; chunk < chunks; ++chunk) {
    const Eigen::Index begin = chunk * valuesPerChunk, end = std::min(n, begin + valuesPerChunk);
    addColumns(steps.data(), weight.data(), m, begin, end, z.data());
  }
  return slope;
}

double LbfgsHistory::rayleighRitzRate() const {
  const int m = size();
  if (m == 0) return std::numeric_limits<double>::quiet_NaN();
  Eigen::MatrixXd A(m, m), B(m, m);
  for (int r = 0; r < m; ++r) {
    for (int c = 0; c < m; ++c) {
      A(r, c) = 0.5 * (sy_(order_[r], order_[c]) + sy_(order_[c], order_[r]));
      B(r, c) = sls_(order_[r], order_[c]);
    }
  }
  // Nearly parallel steps make B singular: a small ridge keeps the pencil definite and only raises the smallest
  // Ritz value of a direction the steps cannot tell apart.
  B.diagonal().array() += 1e-10 * B.diagonal().maxCoeff();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> pencil(A, B, Eigen::EigenvaluesOnly);
  if (pencil.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  return 1 - pencil.eigenvalues().minCoeff();
}

}  // namespace arap
