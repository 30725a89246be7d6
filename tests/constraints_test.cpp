#include "arap/constraints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "arap/errors.h"

namespace arap {
namespace {

// Rotation matrices from AngleAxis are exact to a few ulps.
constexpr double kRoundOff = 1e-12;

std::string refusal(const Constraints& constraints, int vertexCount) {
  try {
    constraints.validate(vertexCount, "scene.json");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(Constraints, RefuseIdsOutOfRangeNamingTheSourceAndTheId) {
  Constraints c;
  c.stable = {0, 12};
  const std::string message = refusal(c, 10);
  EXPECT_NE(message.find("scene.json"), std::string::npos) << message;
  EXPECT_NE(message.find("12"), std::string::npos) << message;
  EXPECT_NE(message.find("10 vertices"), std::string::npos) << message;
  c.stable = {-1};
  EXPECT_NE(refusal(c, 10).find("-1"), std::string::npos);
}

TEST(Constraints, RefuseAVertexThatIsBothStableAndHandle) {
  Constraints c;
  c.stable = {1, 2};
  c.handles.push_back({{3, 2}, {}, {}});
  const std::string message = refusal(c, 10);
  EXPECT_NE(message.find("vertex 2"), std::string::npos) << message;
  EXPECT_NE(message.find("stable"), std::string::npos) << message;
  EXPECT_NE(message.find("handle group 0"), std::string::npos) << message;
}

TEST(Constraints, RefuseAVertexInTwoHandleGroups) {
  Constraints c;
  c.handles.push_back({{1, 2}, {}, {}});
  c.handles.push_back({{4, 1}, {}, {}});
  const std::string message = refusal(c, 10);
  EXPECT_NE(message.find("handle group 0"), std::string::npos) << message;
  EXPECT_NE(message.find("handle group 1"), std::string::npos) << message;
}

TEST(Constraints, RefuseAnEmptyGroupAndANonFiniteMotion) {
  Constraints c;
  c.handles.push_back({{}, {}, {}});
  EXPECT_NE(refusal(c, 10).find("handle group 0 has no vertices"), std::string::npos);
  c.handles[0].vertices = {1};
  c.handles[0].motion.translation.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(refusal(c, 10).find("not finite"), std::string::npos);
  c.handles[0].motion.translation.x() = 0;
  c.handles[0].motion.center = Eigen::Vector3d(0, std::numeric_limits<double>::infinity(), 0);
  EXPECT_NE(refusal(c, 10).find("not finite"), std::string::npos);
}

TEST(Constraints, AcceptAVertexRepeatedWithinOneList) {
  Constraints c;
  c.stable = {1, 1};
  c.handles.push_back({{2, 2, 3}, {}, {}});
  EXPECT_EQ(refusal(c, 10), "");
  EXPECT_EQ(c.constrainedVertices(), (std::vector<int>{1, 2, 3}));
}

TEST(Constraints, HoldStableVerticesAtTheirGivenPositions) {
  Positions rest(3, 3);
  rest << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  Constraints c;
  c.stable = {2, 0};
  c.stablePositions = {Eigen::Vector3d(5, 5, 5), Eigen::Vector3d(-1, 0, 0)};
  EXPECT_EQ(refusal(c, 3), "");
  const Positions targets = c.targets(rest);  // Rows for vertices 0 and 2.
  EXPECT_EQ(targets.row(0), Eigen::RowVector3d(-1, 0, 0));
  EXPECT_EQ(targets.row(1), Eigen::RowVector3d(5, 5, 5));
  c.stablePositions.pop_back();
  EXPECT_NE(refusal(c, 3).find("1 positions are given for the 2 stable vertices"), std::string::npos) << refusal(c, 3);
  c.stablePositions = {Eigen::Vector3d(5, 5, 5), Eigen::Vector3d(0, std::nan(""), 0)};
  EXPECT_NE(refusal(c, 3).find("stable vertex 0"), std::string::npos) << refusal(c, 3);
}

TEST(HandleMotion, RotationAboutAxisIsCounterClockwiseAndRefusesAZeroAxis) {
  const Eigen::Matrix3d R = HandleMotion::rotationAboutAxis({0, 0, 2}, 90);
  EXPECT_LT((R * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), kRoundOff);
  EXPECT_THROW(HandleMotion::rotationAboutAxis({0, 0, 0}, 30), InputError);
  EXPECT_THROW(HandleMotion::rotationAboutAxis({0, 0, 1}, std::nan("")), InputError);
}

TEST(Constraints, TargetsRotateAboutTheCentroidThenTranslate) {
  Positions rest(4, 3);
  rest << 0, 0, 0, 2, 0, 0, 0, 2, 0, 5, 5, 5;
  Constraints c;
  c.stable = {3};
  HandleGroup group{{0, 1}, {}, {}};
  group.motion.linear = HandleMotion::rotationAboutAxis({0, 0, 1}, 90);
  group.motion.translation = Eigen::Vector3d(0, 0, 1);
  c.handles.push_back(group);
  const Positions targets = c.targets(rest);  // Rows for vertices 0, 1, 3.
  ASSERT_EQ(targets.rows(), 3);
  // Centroid (1, 0, 0): vertex 0 at (-1, 0, 0) from it turns to (0, -1, 0), then moves up by 1.
  EXPECT_LT((targets.row(0) - Eigen::RowVector3d(1, -1, 1)).norm(), kRoundOff);
  EXPECT_LT((targets.row(1) - Eigen::RowVector3d(1, 1, 1)).norm(), kRoundOff);
  EXPECT_EQ(targets.row(2), rest.row(3));

  c.handles[0].motion.center = Eigen::Vector3d(0, 0, 0);  // An explicit centre.
  const Positions about = c.targets(rest);
  EXPECT_LT((about.row(1) - Eigen::RowVector3d(0, 2, 1)).norm(), kRoundOff);
}

TEST(Constraints, MoveHandlesFromTheirStartPositions) {
  Positions rest(3, 3);
  rest << 0, 0, 0, 2, 0, 0, 9, 9, 9;
  Constraints c;
  HandleGroup group{{0, 1}, {}, {}};
  group.startPositions = {Eigen::Vector3d(0, 4, 0), Eigen::Vector3d(2, 4, 0)};  // Where a deformation left them.
  group.motion.linear = HandleMotion::rotationAboutAxis({0, 0, 1}, 90);
  c.handles.push_back(group);
  EXPECT_EQ(refusal(c, 3), "");
  EXPECT_EQ(startCentroid(c.handles[0], rest), Eigen::Vector3d(1, 4, 0));
  // About the start centroid (1, 4, 0): vertex 0 at (-1, 0, 0) from it turns to (0, -1, 0).
  const Positions targets = c.targets(rest);
  EXPECT_LT((targets.row(0) - Eigen::RowVector3d(1, 3, 0)).norm(), kRoundOff);
  EXPECT_LT((targets.row(1) - Eigen::RowVector3d(1, 5, 0)).norm(), kRoundOff);

  c.handles[0].startPositions.pop_back();
  EXPECT_NE(refusal(c, 3).find("1 positions are given for the 2 vertices of handle group 0"), std::string::npos)
      << refusal(c, 3);
  c.handles[0].startPositions = {Eigen::Vector3d(0, 4, 0), Eigen::Vector3d(INFINITY, 4, 0)};
  EXPECT_NE(refusal(c, 3).find("start position in handle group 0 of vertex 1"), std::string::npos) << refusal(c, 3);
}

}  // namespace
}  // namespace arap
