#include "lbfgs.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "multi_vector.h"

namespace arap {

LbfgsHistory::LbfgsHistory(int capacity, Eigen::Index size)
    : capacity_(capacity),
      steps_(size, capacity),
      changes_(size, capacity),
      sy_(capacity, capacity),
      sls_(capacity, capacity),
      gradientDots_(static_cast<std::size_t>(capacity)),
      q_(size) {}

void LbfgsHistory::clear() {
  stored_ = 0;
  newest_ = -1;
}

int LbfgsHistory::slot(int age) const { return ((newest_ + 1 - stored_ + age) % capacity_ + capacity_) % capacity_; }

bool LbfgsHistory::update(const Eigen::Ref<const Eigen::VectorXd>& s, const Eigen::Ref<const Eigen::VectorXd>& y,
                          const Eigen::Ref<const Eigen::VectorXd>& laplacianStep,
                          const Eigen::Ref<const Eigen::VectorXd>& gradient) {
  // sᵀy > 0 holds for a step along which the energy is convex; a pair that breaks it would make H indefinite.
  const double curvature = s.dot(y);
  const bool kept = curvature > 1e-12 * std::sqrt(s.squaredNorm() * y.squaredNorm());
  if (kept) {
    newest_ = (newest_ + 1) % capacity_;
    stored_ = std::min(stored_ + 1, capacity_);
    steps_.col(newest_) = s;
    changes_.col(newest_) = y;
  }
  // One pass for every inner product with the new vectors: the two-loop recursion then runs on the coefficients of
  // the stored vectors (the "vector-free" form of Chen, Wang & Zhou 2014) and streams them three times in all, not
  // four times per pair.
  std::vector<const double*> a, b;
  std::vector<std::pair<int, int>> sy, sls;
  for (int age = 0; age < stored_; ++age) {
    const int i = slot(age);
    a.push_back(steps_.col(i).data());
    b.push_back(gradient.data());
    if (!kept) continue;
    sy.emplace_back(i, newest_);
    a.push_back(steps_.col(i).data());
    b.push_back(changes_.col(newest_).data());
    sls.emplace_back(i, newest_);
    a.push_back(steps_.col(i).data());
    b.push_back(laplacianStep.data());
    if (i == newest_) continue;
    sy.emplace_back(newest_, i);
    a.push_back(steps_.col(newest_).data());
    b.push_back(changes_.col(i).data());
  }
  std::vector<double> dots(a.size());
  dotPairs(a.data(), b.data(), static_cast<int>(a.size()), s.size(), dots.data());
  std::size_t next = 0;
  std::size_t nextSy = 0, nextSls = 0;
  for (int age = 0; age < stored_; ++age) {
    const int i = slot(age);
    gradientDots_[static_cast<std::size_t>(i)] = dots[next++];
    if (!kept) continue;
    sy_(sy[nextSy].first, sy[nextSy].second) = dots[next++];
    ++nextSy;
    const auto [p, q] = sls[nextSls++];
    sls_(p, q) = sls_(q, p) = dots[next++];
    if (i == newest_) continue;
    sy_(sy[nextSy].first, sy[nextSy].second) = dots[next++];
    ++nextSy;
  }
  return kept;
}

void LbfgsHistory::direction(const Eigen::Ref<const Eigen::VectorXd>& gradient,
                             const std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>& applyH0,
                             Eigen::VectorXd& z) {
  const Eigen::Index n = gradient.size();
  const int m = stored_;
  // First loop, newest to oldest: α_i = ρ_i s_iᵀ q_i with q_i = ∇ − Σ_{j newer than i} α_j y_j.
  std::vector<double> alpha(static_cast<std::size_t>(m)), minusAlpha(static_cast<std::size_t>(m));
  for (int age = m - 1; age >= 0; --age) {
    const int i = slot(age);
    double sq = gradientDots_[static_cast<std::size_t>(i)];
    for (int newer = age + 1; newer < m; ++newer) sq -= alpha[newer] * sy_(i, slot(newer));
    alpha[age] = sq / sy_(i, i);
    minusAlpha[age] = -alpha[age];
  }
  std::vector<const double*> ys, ss;
  for (int age = 0; age < m; ++age) {
    ys.push_back(changes_.col(slot(age)).data());
    ss.push_back(steps_.col(slot(age)).data());
  }
  addColumns(gradient.data(), ys.data(), minusAlpha.data(), m, n, q_.data());
  applyH0(q_, z);
  if (m == 0) return;

  // Second loop, oldest to newest: β_i = ρ_i y_iᵀ r_i with r_i = z0 + Σ_{j older than i} (α_j − β_j) s_j.
  std::vector<const double*> zs(static_cast<std::size_t>(m), z.data());
  std::vector<double> yz(static_cast<std::size_t>(m));
  dotPairs(ys.data(), zs.data(), m, n, yz.data());
  std::vector<double> weight(static_cast<std::size_t>(m));  // α_i − β_i
  for (int age = 0; age < m; ++age) {
    const int i = slot(age);
    double yr = yz[age];
    for (int older = 0; older < age; ++older) yr += weight[older] * sy_(slot(older), i);
    weight[age] = alpha[age] - yr / sy_(i, i);
  }
  addColumns(z.data(), ss.data(), weight.data(), m, n, z.data());
}

double LbfgsHistory::rayleighRitzRate() const {
  const int m = stored_;
  if (m == 0) return std::numeric_limits<double>::quiet_NaN();
  Eigen::MatrixXd A(m, m), B(m, m);
  for (int r = 0; r < m; ++r) {
    for (int c = 0; c < m; ++c) {
      A(r, c) = 0.5 * (sy_(slot(r), slot(c)) + sy_(slot(c), slot(r)));
      B(r, c) = sls_(slot(r), slot(c));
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
