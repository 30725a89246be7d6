#include "arap/cotan_weights.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>

#include "test_meshes.h"

namespace arap {
namespace {

// Sums of O(10) weights of order 1 in double precision.
constexpr double kRoundOff = 1e-12;

TEST(Laplacian, IsSymmetricAndAnnihilatesConstantsOnEveryMesh) {
  for (const auto& [name, mesh] : test::meshFamily()) {
    for (const Weighting weighting : {Weighting::Cotangent, Weighting::Clamped, Weighting::Uniform}) {
      const auto corner = cornerWeights(mesh.positions, mesh.triangles, weighting);
      const Eigen::SparseMatrix<double> L =
          laplacian(mesh.triangles, corner, static_cast<int>(mesh.positions.rows()));
      const Eigen::SparseMatrix<double> asymmetry = L - Eigen::SparseMatrix<double>(L.transpose());
      EXPECT_LT(asymmetry.norm(), kRoundOff) << name << " " << toString(weighting);
      const Eigen::VectorXd ones = Eigen::VectorXd::Ones(L.cols());
      EXPECT_LT((L * ones).cwiseAbs().maxCoeff(), kRoundOff) << name << " " << toString(weighting);
    }
  }
}

TEST(Laplacian, IsPositiveSemidefinite) {
  for (const auto& [name, mesh] : test::meshFamily()) {
    const auto corner = cornerWeights(mesh.positions, mesh.triangles, Weighting::Cotangent);
    const Eigen::SparseMatrix<double> L = laplacian(mesh.triangles, corner, static_cast<int>(mesh.positions.rows()));
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd x = Eigen::VectorXd::Random(L.cols());
      EXPECT_GE(x.dot(L * x), -kRoundOff) << name;
    }
  }
}

TEST(Laplacian, ReproducesLinearFunctionsOnAFlatMesh) {
  // The cotangent Laplacian of a linear function vanishes at interior vertices of a planar mesh.
  const MeshData grid = makeGrid(1.0, 8);
  const auto corner = cornerWeights(grid.positions, grid.triangles, Weighting::Cotangent);
  const Eigen::SparseMatrix<double> L = laplacian(grid.triangles, corner, static_cast<int>(grid.positions.rows()));
  const Eigen::VectorXd f = 2.0 * grid.positions.col(0) - 3.0 * grid.positions.col(1);
  const Eigen::VectorXd Lf = L * f;
  for (int j = 1; j < 8; ++j) {
    for (int i = 1; i < 8; ++i) EXPECT_NEAR(Lf(j * 9 + i), 0.0, kRoundOff) << "vertex " << j * 9 + i;
  }
}

TEST(CornerWeights, AreHalfCotangentsOfTheOppositeAngles) {
  Positions p(3, 3);
  p << 0, 0, 0, 1, 0, 0, 0.5, std::sqrt(3.0) / 2, 0;  // Equilateral: every angle 60°.
  Triangles t(1, 3);
  t << 0, 1, 2;
  const auto corner = cornerWeights(p, t, Weighting::Cotangent);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(corner(0, k), 0.5 / std::sqrt(3.0), kRoundOff);

  p.row(2) << 0, 1, 0;  // Right angle at corner 0, 45° at the others.
  const auto right = cornerWeights(p, t, Weighting::Cotangent);
  EXPECT_NEAR(right(0, 0), 0.0, kRoundOff);
  EXPECT_NEAR(right(0, 1), 0.5, kRoundOff);
  EXPECT_NEAR(right(0, 2), 0.5, kRoundOff);
}

TEST(CornerWeights, ClampedAreNonNegativeAndUniformSumToOnePerEdge) {
  Positions p(4, 3);
  p << 0, 0, 0, 4, 0, 0, 2, 0.2, 0, 2, -3, 0;  // An obtuse triangle next to an acute one.
  Triangles t(2, 3);
  t << 0, 1, 2, 1, 0, 3;
  const auto cot = cornerWeights(p, t, Weighting::Cotangent);
  EXPECT_LT(cot(0, 2), 0.0) << "the obtuse corner must give a negative weight";
  const auto clamped = cornerWeights(p, t, Weighting::Clamped);
  EXPECT_GE(clamped.minCoeff(), 0.0);
  EXPECT_EQ(clamped(0, 2), 0.0);
  EXPECT_EQ(clamped(0, 0), cot(0, 0));
  const auto uniform = cornerWeights(p, t, Weighting::Uniform);
  const Eigen::SparseMatrix<double> L = laplacian(t, uniform, 4);
  EXPECT_DOUBLE_EQ(L.coeff(0, 1), -1.0);  // The shared edge: two faces, ½ each.
  EXPECT_DOUBLE_EQ(L.coeff(1, 2), -1.0);  // A boundary edge: one face.
}

TEST(CornerWeights, StayFiniteOnDegenerateTriangles) {
  Positions p(4, 3);
  p << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 0, 0;  // Collinear corners, and a corner repeated at vertex 3.
  Triangles t(2, 3);
  t << 0, 1, 2, 0, 1, 3;
  for (const Weighting weighting : {Weighting::Cotangent, Weighting::Clamped, Weighting::Uniform}) {
    const auto corner = cornerWeights(p, t, weighting);
    EXPECT_TRUE(corner.allFinite()) << toString(weighting);
    EXPECT_LE(corner.cwiseAbs().maxCoeff(), 0.5 * kMaxCotangent);
  }
}

TEST(CornerWeights, KeepTheLaplacianOfFlatAndNeedleTrianglesPositiveSemidefinite) {
  // One triangle each: flat (zero area, a 180° corner), nearly flat, and a needle, all past the cap.
  for (const double height : {0.0, 1e-9, 1e-7}) {
    for (const double apex : {0.5, 1e-3}) {  // Where along the base the third corner sits.
      Positions p(3, 3);
      p << 0, 0, 0, 1, 0, 0, apex, height, 0;
      Triangles t(1, 3);
      t << 0, 1, 2;
      const auto corner = cornerWeights(p, t, Weighting::Cotangent);
      ASSERT_TRUE(corner.allFinite());
      EXPECT_LE(corner.cwiseAbs().maxCoeff(), 0.5 * kMaxCotangent * (1 + 1e-12));
      const Eigen::MatrixXd L(laplacian(t, corner, 3));
      const double lowest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(L).eigenvalues().minCoeff();
      EXPECT_GE(lowest, -1e-9 * L.cwiseAbs().maxCoeff()) << "height " << height << ", apex " << apex;
    }
  }
}

TEST(CornerWeights, DoNotChangeWhenTheMeshIsScaled) {
  const MeshData sphere = makeIcosphere(2);
  const auto reference = cornerWeights(sphere.positions, sphere.triangles, Weighting::Cotangent);
  for (const double scale : {1e-6, 1e6}) {
    const Positions scaled = sphere.positions * scale;
    const auto corner = cornerWeights(scaled, sphere.triangles, Weighting::Cotangent);
    EXPECT_LT((corner - reference).cwiseAbs().maxCoeff(), 1e-9) << "scale " << scale;
  }
}

}  // namespace
}  // namespace arap
