#include "anderson.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "fixed_order_sum.h"
#include "parallel_threshold.h"
#include "vector_clones.h"

namespace arap {
namespace {

// Values per part of a pass: a part of every vector the pass reads stays in the first or second level cache.
constexpr Eigen::Index kPartValues = 2048;

// Directions of the input differences' span shorter than this fraction of its longest, squared, are rounding.
constexpr double kIndependent = 1e-8;

// The least-squares weights' regularization, relative to the mean squared length of the residual differences.
constexpr double kRegularization = 1e-10;

// Rounds a[k] − b[k] into out[k] over [begin, end).
ARAP_VECTOR_CLONES void roundedDifference(const double* a, const double* b, Eigen::Index begin, Eigen::Index end,
                                          float* out) {
#pragma omp simd
  for (Eigen::Index k = begin; k < end; ++k) out[k] = static_cast<float>(a[k] - b[k]);
}

// sums[i] = columns[i] · v over [begin, end), for `count` float columns and a float or double v.
template <class Value>
[[gnu::always_inline]] inline void dotColumnsOf(const float* const* columns, int count, const Value* v,
                                                Eigen::Index begin, Eigen::Index end, double* sums) {
  for (int i = 0; i < count; ++i) {
    const float* column = columns[i];
    double sum = 0;
#pragma omp simd reduction(+ : sum)
    for (Eigen::Index k = begin; k < end; ++k) sum += double(column[k]) * double(v[k]);
    sums[i] = sum;
  }
}
ARAP_VECTOR_CLONES void dotColumns(const float* const* columns, int count, const float* v, Eigen::Index begin,
                                   Eigen::Index end, double* sums) {
  dotColumnsOf(columns, count, v, begin, end, sums);
}
ARAP_VECTOR_CLONES void dotColumns(const float* const* columns, int count, const double* v, Eigen::Index begin,
                                   Eigen::Index end, double* sums) {
  dotColumnsOf(columns, count, v, begin, end, sums);
}

// Σ (a[k] − b[k])² over [begin, end).
ARAP_VECTOR_CLONES double squaredDistance(const double* a, const double* b, Eigen::Index begin, Eigen::Index end) {
  double sum = 0;
#pragma omp simd reduction(+ : sum)
  for (Eigen::Index k = begin; k < end; ++k) sum += (a[k] - b[k]) * (a[k] - b[k]);
  return sum;
}

// out[k] = base[k] − Σ_i coefficients[i]·columns[i][k] over [begin, end).
ARAP_VECTOR_CLONES void subtractColumns(const double* base, const float* const* columns, const double* coefficients,
                                        int count, Eigen::Index begin, Eigen::Index end, double* out) {
#pragma omp simd
  for (Eigen::Index k = begin; k < end; ++k) out[k] = base[k];
  for (int i = 0; i < count; ++i) {
    const float* column = columns[i];
    const double c = coefficients[i];
#pragma omp simd
    for (Eigen::Index k = begin; k < end; ++k) out[k] -= c * column[k];
  }
}

}  // namespace

AndersonMixing::AndersonMixing(int capacity, Eigen::Index size)
    : capacity_(std::max(1, capacity)),
      size_(size),
      latestResidual_(size),
      latestOutput_(size),
      residualChanges_(size, capacity_),
      outputChanges_(size, capacity_),
      ff_(capacity_, capacity_),
      gf_(capacity_, capacity_),
      gg_(capacity_, capacity_) {
  order_.reserve(static_cast<std::size_t>(capacity_));
  residualColumns_.reserve(static_cast<std::size_t>(capacity_));
  outputColumns_.reserve(static_cast<std::size_t>(capacity_));
}

void AndersonMixing::clear() {
  order_.clear();
  residualColumns_.clear();
  outputColumns_.clear();
  hasLatest_ = false;
}

void AndersonMixing::record(const double* input, const double* output) {
  const Eigen::Map<const Eigen::VectorXd> z(input, size_), g(output, size_);
  if (!hasLatest_) {
    latestResidualSquared_ = residualSquared(input, output);
    latestResidual_ = g - z;
    latestOutput_ = g;
    hasLatest_ = true;
    return;
  }
  // The slot of the new difference: a free one, or the oldest's.
  int slot;
  if (size() < capacity_) {
    slot = size();
  } else {
    slot = order_.front();
    order_.erase(order_.begin());
  }
  order_.push_back(slot);
  residualColumns_.clear();
  outputColumns_.clear();
  for (const int s : order_) {
    residualColumns_.push_back(residualChanges_.col(s).data());
    outputColumns_.push_back(outputChanges_.col(s).data());
  }
  float* df = residualChanges_.col(slot).data();
  float* dg = outputChanges_.col(slot).data();
  const Eigen::Index partCount = (size_ + kPartValues - 1) / kPartValues;
#pragma omp parallel for schedule(static) if (size_ >= kParallelThreshold)
  for (Eigen::Index p = 0; p < partCount; ++p) {
    const Eigen::Index begin = p * kPartValues, end = std::min(size_, begin + kPartValues);
    for (Eigen::Index k = begin; k < end; ++k) {
      const double f = output[k] - input[k];
      df[k] = static_cast<float>(f - latestResidual_[k]);
      latestResidual_[k] = f;
    }
    roundedDifference(output, latestOutput_.data(), begin, end, dg);
    std::copy(output + begin, output + end, latestOutput_.data() + begin);
  }

  // The new difference's inner products with every remembered one (itself too), and the squared residual (in the
  // parts of residualSquared(), so with its bits), in one pass.
  const int count = size();
  const float* const* fs = residualColumns_.data();
  const float* const* gs = outputColumns_.data();
  sums_.resize(static_cast<std::size_t>(4 * count + 1));
  fixedOrderSums(size_, kPartValues, 4 * count + 1, parts_, sums_.data(),
                 [&](Eigen::Index, Eigen::Index begin, Eigen::Index end, double* out) {
                   dotColumns(fs, count, df, begin, end, out);              // ΔF_jᵀ ΔF_new
                   dotColumns(fs, count, dg, begin, end, out + count);      // ΔF_jᵀ ΔG_new
                   dotColumns(gs, count, df, begin, end, out + 2 * count);  // ΔG_jᵀ ΔF_new
                   dotColumns(gs, count, dg, begin, end, out + 3 * count);  // ΔG_jᵀ ΔG_new
                   out[4 * count] = squaredDistance(input, output, begin, end);
                 });
  for (int j = 0; j < count; ++j) {
    const int s = order_[j];
    ff_(slot, s) = ff_(s, slot) = sums_[j];
    gf_(slot, s) = sums_[count + j];
    gf_(s, slot) = sums_[2 * count + j];
    gg_(slot, s) = gg_(s, slot) = sums_[3 * count + j];
  }
  latestResidualSquared_ = sums_[4 * count];
}

double AndersonMixing::residualSquared(const double* input, const double* output) {
  return fixedOrderSum(size_, kPartValues, parts_, [&](Eigen::Index, Eigen::Index begin, Eigen::Index end) {
    return squaredDistance(input, output, begin, end);
  });
}

void AndersonMixing::latestOutput(double* out) const { std::copy(latestOutput_.begin(), latestOutput_.end(), out); }

void AndersonMixing::propose(double* next) {
  const int count = size();
  Eigen::VectorXd gamma = Eigen::VectorXd::Zero(count);
  if (count > 0) {
    Eigen::VectorXd projections(count);
    fixedOrderSums(size_, kPartValues, count, parts_, projections.data(),
                   [&](Eigen::Index, Eigen::Index begin, Eigen::Index end, double* out) {
                     dotColumns(residualColumns_.data(), count, latestResidual_.data(), begin, end, out);
                   });
    Eigen::MatrixXd gram(count, count);
    for (int i = 0; i < count; ++i) {
      for (int j = 0; j < count; ++j) gram(i, j) = ff_(order_[i], order_[j]);
    }
    gram.diagonal().array() += kRegularization * gram.trace() / count;
    gamma = gram.ldlt().solve(projections);
    if (!gamma.allFinite()) gamma.setZero();
  }
  const Eigen::Index partCount = (size_ + kPartValues - 1) / kPartValues;
#pragma omp parallel for schedule(static) if (size_ >= kParallelThreshold)
  for (Eigen::Index p = 0; p < partCount; ++p) {
    const Eigen::Index begin = p * kPartValues, end = std::min(size_, begin + kPartValues);
    subtractColumns(latestOutput_.data(), outputColumns_.data(), gamma.data(), count, begin, end, next);
  }
}

double AndersonMixing::contractionRate() const {
  const int count = size();
  if (count == 0) return std::numeric_limits<double>::quiet_NaN();
  // With ΔZ = ΔG − ΔF: ΔZᵀΔZ and ΔZᵀΔG (= ΔZᵀ J ΔZ, as J ΔZ ≈ ΔG) from the kept inner products.
  Eigen::MatrixXd zz(count, count), zg(count, count);
  for (int i = 0; i < count; ++i) {
    for (int j = 0; j < count; ++j) {
      const int a = order_[i], b = order_[j];
      zz(i, j) = gg_(a, b) - gf_(a, b) - gf_(b, a) + ff_(a, b);
      zg(i, j) = gg_(a, b) - gf_(b, a);
    }
  }
  // An orthonormal basis of the span, ΔZ·W: the directions of ΔZᵀΔZ's eigenvectors whose eigenvalues stand above
  // the single-precision rounding of the differences (the steps of a slow iteration grow nearly parallel, and the
  // directions between them are noise).
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> gram(zz);
  if (gram.info() != Eigen::Success || !(gram.eigenvalues().maxCoeff() > 0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double cutoff = kIndependent * gram.eigenvalues().maxCoeff();
  std::vector<Eigen::Index> kept;
  for (Eigen::Index k = 0; k < count; ++k) {
    if (gram.eigenvalues()[k] > cutoff) kept.push_back(k);
  }
  Eigen::MatrixXd w(count, static_cast<Eigen::Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k) {
    w.col(static_cast<Eigen::Index>(k)) = gram.eigenvectors().col(kept[k]) / std::sqrt(gram.eigenvalues()[kept[k]]);
  }
  const Eigen::VectorXcd values = (w.transpose() * zg * w).eigenvalues();
  double largest = 0;
  for (Eigen::Index k = 0; k < values.size(); ++k) largest = std::max(largest, std::abs(values[k]));
  return largest;
}

}  // namespace arap
