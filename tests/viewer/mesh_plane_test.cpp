// The flatness test and the 2D view's frame: over planes of several orientations, the frame is orthonormal and
// right-handed, lies in the plane, and a mesh off its plane by more than the tolerance is not flat.

#include "mesh_plane.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace arap::viewer {
namespace {

constexpr double kTolerance = 1e-12;  // Double-precision rounding of a unit frame.

// A 5 x 4 grid of side 2 x 1 in the plane through `origin` spanned by the unit, orthogonal `u` and `v`.
Positions gridIn(const Eigen::Vector3d& origin, const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  Positions positions(20, 3);
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 4; ++j) positions.row(4 * i + j) = (origin + 0.5 * i * u + (j / 3.0) * v).transpose();
  }
  return positions;
}

void expectFrame(const MeshPlane& plane) {
  EXPECT_NEAR(plane.normal.norm(), 1, kTolerance);
  EXPECT_NEAR(plane.up.norm(), 1, kTolerance);
  EXPECT_NEAR(plane.right.norm(), 1, kTolerance);
  EXPECT_NEAR(plane.up.dot(plane.normal), 0, kTolerance);
  EXPECT_NEAR(plane.right.dot(plane.normal), 0, kTolerance);
  EXPECT_NEAR(plane.right.dot(plane.up), 0, kTolerance);
  EXPECT_NEAR((plane.right.cross(plane.up) - plane.normal).norm(), 0, kTolerance);
}

TEST(FitMeshPlane, GridInZZeroIsSeenFromPlusZWithYUpExactly) {
  const auto plane = fitMeshPlane(gridIn({3, -1, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()));
  ASSERT_TRUE(plane);
  // Exact, not nearly: a step along right or up must leave z exactly 0.
  EXPECT_EQ(plane->normal, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(plane->up, Eigen::Vector3d::UnitY());
  EXPECT_EQ(plane->right, Eigen::Vector3d::UnitX());
  EXPECT_EQ(plane->inPlane(Eigen::Vector3d(0.3, -0.7, 0.25)).z(), 0.0);
}

TEST(FitMeshPlane, AHorizontalPlaneTakesPlusZAsUp) {
  const auto plane = fitMeshPlane(gridIn({0, 2, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()));
  ASSERT_TRUE(plane);
  EXPECT_EQ(plane->normal, Eigen::Vector3d::UnitY());
  EXPECT_EQ(plane->up, Eigen::Vector3d::UnitZ());
  expectFrame(*plane);
}

TEST(FitMeshPlane, ATiltedPlaneGetsAnInPlaneFrameWithUpNearestPlusY) {
  const Eigen::Matrix3d turn =
      (Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Vector3d u = turn.col(0), v = turn.col(1), n = turn.col(2);
  const Positions positions = gridIn({1, 2, 3}, u, v);
  const auto plane = fitMeshPlane(positions);
  ASSERT_TRUE(plane);
  expectFrame(*plane);
  EXPECT_NEAR(std::abs(plane->normal.dot(n)), 1, kTolerance);
  for (Eigen::Index i = 0; i < positions.rows(); ++i) {
    EXPECT_NEAR((positions.row(i).transpose() - plane->point).dot(plane->normal), 0, kTolerance);
  }
  // Up is +Y projected onto the plane: of all in-plane unit vectors, the one nearest +Y.
  const Eigen::Vector3d projected = Eigen::Vector3d::UnitY() - n.dot(Eigen::Vector3d::UnitY()) * n;
  EXPECT_NEAR((plane->up - projected.normalized()).norm(), 0, kTolerance);
  // The normal's largest component is positive, whichever way the fit found it.
  Eigen::Index largest = 0;
  plane->normal.cwiseAbs().maxCoeff(&largest);
  EXPECT_GT(plane->normal[largest], 0);
}

TEST(FitMeshPlane, AVertexOffThePlaneBeyondTheToleranceIsNotFlat) {
  Positions positions = gridIn({0, 0, 0}, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  const double diagonal = boundingBoxDiagonal(positions);
  positions(7, 2) = 0.1 * kFlatTolerance * diagonal;  // Within: still flat.
  EXPECT_TRUE(fitMeshPlane(positions));
  positions(7, 2) = 10 * kFlatTolerance * diagonal;  // Beyond: not flat.
  EXPECT_FALSE(fitMeshPlane(positions));
}

TEST(FitMeshPlane, ACubeAndAPointAreNotFlat) {
  Positions cube(8, 3);
  for (int i = 0; i < 8; ++i) cube.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
  EXPECT_FALSE(fitMeshPlane(cube));
  EXPECT_FALSE(fitMeshPlane(Positions::Zero(4, 3)));
}

}  // namespace
}  // namespace arap::viewer
