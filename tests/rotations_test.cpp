#include "arap/rotations.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

namespace arap {
namespace {

// A fitted rotation is orthonormal to round-off of 3 by 3 SVD arithmetic.
constexpr double kOrthonormality = 1e-12;

void expectRotation(const Eigen::Matrix3d& R, const std::string& what) {
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), kOrthonormality) << what;
  EXPECT_NEAR(R.determinant(), 1.0, kOrthonormality) << what;
}

Eigen::Matrix3d randomRotation(std::mt19937& random) {
  std::normal_distribution<double> normal;
  const Eigen::Quaterniond q(normal(random), normal(random), normal(random), normal(random));
  return q.normalized().toRotationMatrix();
}

// Covariance Σ w e (R e)ᵀ of `count` random edges (flat ones when `flat`).
Eigen::Matrix3d covarianceOf(const Eigen::Matrix3d& R, int count, bool flat, std::mt19937& random) {
  std::normal_distribution<double> normal;
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d e(normal(random), normal(random), flat ? 0.0 : normal(random));
    S += (0.5 + k % 3) * e * (R * e).transpose();
  }
  return S;
}

TEST(FitRotation, RecoversAKnownRotation) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Matrix3d R = randomRotation(random);
    const Eigen::Matrix3d fitted = fitRotation(covarianceOf(R, 6, false, random));
    EXPECT_LT((fitted - R).norm(), 1e-10) << "trial " << trial;
  }
}

TEST(FitRotation, RecoversARotationFromAFlatOneRing) {
  std::mt19937 random(11);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Matrix3d R = randomRotation(random);
    const Eigen::Matrix3d fitted = fitRotation(covarianceOf(R, 5, true, random));
    expectRotation(fitted, "flat trial " + std::to_string(trial));
    EXPECT_LT((fitted - R).norm(), 1e-8) << "trial " << trial;
  }
}

TEST(FitRotation, NeverReturnsAReflection) {
  std::mt19937 random(3);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix3d S;
    for (int k = 0; k < 9; ++k) S(k / 3, k % 3) = normal(random);
    if (trial % 2 == 0 && S.determinant() > 0) S.col(0) = -S.col(0);  // Half of them reflect.
    expectRotation(fitRotation(S), "trial " + std::to_string(trial));
  }
  expectRotation(fitRotation(Eigen::Matrix3d::Zero()), "a zero covariance");
  expectRotation(fitRotation(Eigen::Vector3d(1, 0, 0) * Eigen::Vector3d(0, 1, 0).transpose()), "rank one");
}

TEST(FitRotation, IsScaleInvariant) {
  std::mt19937 random(5);
  const Eigen::Matrix3d R = randomRotation(random);
  const Eigen::Matrix3d S = covarianceOf(R, 6, false, random);
  for (const double scale : {1e-200, 1e-12, 1e12, 1e200}) {  // Squared, the extremes under- and overflow.
    EXPECT_LT((fitRotation(scale * S) - fitRotation(S)).norm(), 1e-10) << "scale " << scale;
  }
}

// The textbook solution R = V·diag(1, 1, det(V·Uᵀ))·Uᵀ, computed independently of fitRotation.
Eigen::Matrix3d svdRotation(const Eigen::Matrix3d& S) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant();
  return svd.matrixV() * D * svd.matrixU().transpose();
}

TEST(FitRotation, AgreesWithTheSvdSolutionFromWellToBadlyConditionedCovariances) {
  std::mt19937 random(13);
  for (const double smallest : {1.0, 1e-2, 1e-4, 1e-6, 1e-9}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::Matrix3d S = randomRotation(random) * Eigen::Vector3d(2.0, 1.0, smallest).asDiagonal() *
                                randomRotation(random);
      EXPECT_LT((fitRotation(S) - svdRotation(S)).norm(), 1e-9) << "smallest singular value " << smallest;
    }
  }
}

TEST(FitRotation, AgreesWithTheSvdSolutionOnReflectingCovariances) {
  // det S < 0, as negative cotangent weights give on real meshes: the rotation flips the smallest singular
  // direction. From well separated singular values to nearly equal σ2 and σ3, where the rotation is ill-determined.
  std::mt19937 random(19);
  for (const Eigen::Vector3d& sigma : {Eigen::Vector3d(2.0, 1.0, 0.5), Eigen::Vector3d(1.0, 1.0, 1e-3),
                                      Eigen::Vector3d(1.0, 0.3, 0.29), Eigen::Vector3d(1.0, 0.3, 0.2995),
                                      Eigen::Vector3d(1.0, 0.3, 0.3)}) {
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
      mirror(0, 0) = -1;
      const Eigen::Matrix3d S = randomRotation(random) * sigma.asDiagonal() * mirror * randomRotation(random);
      ASSERT_LT(S.determinant(), 0);
      const Eigen::Matrix3d fitted = fitRotation(S);
      expectRotation(fitted, "singular values " + std::to_string(sigma(2)));
      if (sigma(1) - sigma(2) > 1e-6) {  // With σ2 = σ3 the rotation is not unique.
        EXPECT_LT((fitted - svdRotation(S)).norm(), 1e-9) << "singular values " << sigma.transpose();
      }
    }
  }
}

TEST(FitRotation, AgreesWithTheSvdSolutionOnFlatOneRingsDeformedOutOfTheirPlane) {
  std::mt19937 random(17);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    // Rest edges in a plane; deformed edges rotated, bent out of the plane and, in every fourth trial, mirrored.
    const Eigen::Matrix3d R = randomRotation(random);
    const Eigen::Vector3d planeNormal = Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (int k = 0; k < 6; ++k) {
      Eigen::Vector3d e(normal(random), normal(random), normal(random));
      e -= e.dot(planeNormal) * planeNormal;
      Eigen::Vector3d deformed = R * e + 0.3 * Eigen::Vector3d(normal(random), normal(random), normal(random));
      if (trial % 4 == 0) deformed.x() = -deformed.x();
      S += (0.5 + k % 3) * e * deformed.transpose();
    }
    const Eigen::Matrix3d fitted = fitRotation(S);
    expectRotation(fitted, "trial " + std::to_string(trial));
    EXPECT_LT((fitted - svdRotation(S)).norm(), 1e-10) << "trial " << trial;
  }
}

TEST(FitRotation, AgreesWithTheSvdSolutionWhereverTheGapBelowTheLargestEigenvalueIs) {
  // The fit's accuracy depends on σ2 + sign(det S)·σ3, which sets the gap between the two largest eigenvalues of
  // Horn's 4 by 4 matrix: sweep it from well separated to nearly degenerate, through every regime of the fit (the
  // eigenvector as computed, polished by a Newton step, or the SVD's), for proper and reflecting covariances. Without
  // the polishing step the error reaches 9e-13 near a gap of 0.01; with it, at most 1.4e-13 was measured.
  std::mt19937 random(23);
  for (double gap = 1.0; gap > 1e-7; gap /= 3) {
    for (const bool reflecting : {false, true}) {
      // Proper: σ = (1, gap, 0), a flat one-ring nearly collapsed to a line. Reflecting: σ2 − σ3 = gap.
      const Eigen::Vector3d sigma = reflecting ? Eigen::Vector3d(1.0, 0.5, 0.5 - gap) : Eigen::Vector3d(1.0, gap, 0.0);
      Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
      if (reflecting) mirror(0, 0) = -1;
      for (int trial = 0; trial < 20; ++trial) {
        const Eigen::Matrix3d S = randomRotation(random) * sigma.asDiagonal() * mirror * randomRotation(random);
        const Eigen::Matrix3d fitted = fitRotation(S);
        expectRotation(fitted, "gap " + std::to_string(gap));
        EXPECT_LT((fitted - svdRotation(S)).norm(), 3e-13)
            << "gap " << gap << (reflecting ? ", reflecting" : ", proper");
      }
    }
  }
}

TEST(FitRotations, GivesExactlyWhatOneFitAtATimeGives) {
  // A batch whose size is not a multiple of anything, mixing every kind of covariance, including ones with nothing
  // to fit (zero, infinite, NaN), which give the identity.
  std::mt19937 random(29);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Matrix3d> covariances;
  for (int k = 0; k < 203; ++k) {
    const Eigen::Matrix3d R = randomRotation(random);
    switch (k % 7) {
      case 0: covariances.push_back(covarianceOf(R, 6, false, random)); break;
      case 1: covariances.push_back(covarianceOf(R, 5, true, random)); break;
      case 2: covariances.push_back(-covarianceOf(R, 6, false, random)); break;
      case 3: covariances.push_back(Eigen::Matrix3d::Zero()); break;
      case 4:  // Rank one.
        covariances.push_back(Eigen::Vector3d(normal(random), 1, 0) * Eigen::Vector3d(0, 1, 2).transpose());
        break;
      case 5: covariances.push_back(Eigen::Matrix3d::Constant(k % 2 ? INFINITY : NAN)); break;
      default: covariances.push_back(1e-200 * covarianceOf(R, 6, false, random)); break;  // Its square underflows.
    }
  }
  std::vector<Eigen::Matrix3d> batch(covariances.size());
  fitRotations(covariances.data(), batch.data(), static_cast<int>(covariances.size()));
  for (std::size_t k = 0; k < covariances.size(); ++k) {
    EXPECT_EQ(batch[k], fitRotation(covariances[k])) << "covariance " << k;
    expectRotation(batch[k], "covariance " + std::to_string(k));
    if (k % 7 == 3 || k % 7 == 5) {
      EXPECT_EQ(batch[k], Eigen::Matrix3d::Identity()) << "covariance " << k;
    }
  }
}

}  // namespace
}  // namespace arap
