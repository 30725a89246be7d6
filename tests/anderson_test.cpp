// Anderson mixing (src/core/solver/anderson.h) on linear fixed-point maps G(z) = J z + c, whose fixed point
// z* = (I − J)⁻¹ c and contraction rate (J's largest eigenvalue) are known exactly.

#include "anderson.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

namespace arap {
namespace {

// λ spread geometrically from `slowest` down to 0.01 over n values.
Eigen::VectorXd spread(int n, double slowest) {
  Eigen::VectorXd lambda(n);
  for (int i = 0; i < n; ++i) lambda[i] = slowest * std::pow(0.01 / slowest, double(i) / (n - 1));
  return lambda;
}

// A map with J = Q diag(λ) Qᵀ for a random orthogonal Q.
struct LinearMap {
  Eigen::MatrixXd J;
  Eigen::VectorXd c;

  LinearMap(const Eigen::VectorXd& lambda, unsigned seed) {
    const auto n = static_cast<int>(lambda.size());
    std::mt19937 random(seed);
    std::normal_distribution<double> normal;
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) a(i, j) = normal(random);
    }
    const Eigen::MatrixXd q = a.householderQr().householderQ();
    J = q * lambda.asDiagonal() * q.transpose();
    c.resize(n);
    for (int i = 0; i < n; ++i) c[i] = normal(random);
  }

  Eigen::VectorXd operator()(const Eigen::VectorXd& z) const { return J * z + c; }
  Eigen::VectorXd fixedPoint() const {
    return (Eigen::MatrixXd::Identity(J.rows(), J.cols()) - J).partialPivLu().solve(c);
  }
};

// Iterations from z = 0 until |z − z*| <= tolerance·|z*| (the cap + 1 if never), plain or mixed.
int iterationsToFixedPoint(const LinearMap& map, AndersonMixing* mixing, double tolerance, int cap) {
  const Eigen::VectorXd target = map.fixedPoint();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(map.c.size());
  for (int k = 1; k <= cap; ++k) {
    const Eigen::VectorXd g = map(z);
    if (mixing) {
      mixing->record(z.data(), g.data());
      mixing->propose(z.data());
    } else {
      z = g;
    }
    if ((z - target).norm() <= tolerance * target.norm()) return k;
  }
  return cap + 1;
}

TEST(AndersonMixing, ReachesTheFixedPointOfASlowMapInAFractionOfThePlainIterations) {
  const LinearMap map(spread(200, 0.999), 1);
  // The plain iteration's error falls by 0.999 per step at the end: log(1e-8) / log(0.999) ≈ 18,400 steps.
  const int plain = iterationsToFixedPoint(map, nullptr, 1e-8, 40000);
  AndersonMixing mixing(6, 200);
  const int mixed = iterationsToFixedPoint(map, &mixing, 1e-8, 40000);
  EXPECT_GT(plain, 15000);
  EXPECT_LE(mixed * 20, plain) << "plain " << plain << ", mixed " << mixed;
}

TEST(AndersonMixing, WithNothingRememberedProposesTheLatestOutput) {
  const LinearMap map(spread(20, 0.9), 2);
  AndersonMixing mixing(4, 20);
  const Eigen::VectorXd z = Eigen::VectorXd::LinSpaced(20, -1, 1);
  const Eigen::VectorXd g = map(z);
  mixing.record(z.data(), g.data());
  EXPECT_EQ(mixing.size(), 0);
  EXPECT_TRUE(std::isnan(mixing.contractionRate()));
  Eigen::VectorXd next(20);
  mixing.propose(next.data());
  EXPECT_TRUE(next == g);
  mixing.latestOutput(next.data());
  EXPECT_TRUE(next == g);
  EXPECT_DOUBLE_EQ(mixing.latestResidualSquared(), (g - z).squaredNorm());
  EXPECT_DOUBLE_EQ(mixing.residualSquared(z.data(), g.data()), (g - z).squaredNorm());
}

TEST(AndersonMixing, RemembersAtMostItsCapacityAndForgetsOnClear) {
  const LinearMap map(spread(30, 0.9), 3);
  AndersonMixing mixing(3, 30);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(30);
  for (int k = 0; k < 6; ++k) {
    const Eigen::VectorXd g = map(z);
    mixing.record(z.data(), g.data());
    EXPECT_EQ(mixing.size(), std::min(k, 3));
    mixing.propose(z.data());
  }
  mixing.clear();
  EXPECT_EQ(mixing.size(), 0);
  const Eigen::VectorXd g = map(z);
  mixing.record(z.data(), g.data());
  EXPECT_EQ(mixing.size(), 0);  // The first evaluation after clear() has nothing to differ from.
}

// With one slow direction (0.99) far above the rest (at most 0.3), the plain steps soon follow it, and the
// Rayleigh–Ritz values on their span find it.
TEST(AndersonMixing, ItsContractionRateIsTheSlowestEigenvalueTheStepsFollow) {
  const int n = 100;
  Eigen::VectorXd lambda = spread(n, 0.3);
  lambda[0] = 0.99;
  const LinearMap map(lambda, 4);
  AndersonMixing mixing(4, n);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < 30; ++k) {
    const Eigen::VectorXd g = map(z);
    mixing.record(z.data(), g.data());
    z = g;  // Plain steps: the history sees the map, not its own proposals.
  }
  EXPECT_NEAR(mixing.contractionRate(), 0.99, 1e-3);
}

}  // namespace
}  // namespace arap
