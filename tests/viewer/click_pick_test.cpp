// Picking with a click: only visible vertices, markers where they are drawn.

#include "click_pick.h"

#include <gtest/gtest.h>

#include "arap/primitive_meshes.h"

namespace arap::viewer {
namespace {

constexpr double kSlackFraction = 1e-3;  // × diagonal, as the viewer's.

// The demo bar (data/bar.off) in the viewer's first view: looking down −z, only its front face (z = 30) seen.
class ClickPickTest : public ::testing::Test {
 protected:
  MeshData bar = makeBox({30, 150, 30}, {4, 20, 4});
  pick::Picker picker{bar.positions, bar.triangles};
  Camera camera;
  double diagonal = boundingBoxDiagonal(bar.positions);

  void SetUp() override {
    camera.setViewport(960, 800);
    camera.frame({0, 0, 0}, {30, 150, 30});
  }
  VisibilityTest visible() const { return {picker, camera, kSlackFraction * diagonal}; }
  glm::dvec2 pixelOf(int vertex) const {
    return glm::dvec2(camera.project({bar.positions(vertex, 0), bar.positions(vertex, 1), bar.positions(vertex, 2)}));
  }
  // The front vertex at height y nearest the middle of the edge.
  int frontVertexAt(double y) const {
    int best = -1;
    for (int v = 0; v < bar.positions.rows(); ++v) {
      if (bar.positions(v, 2) != 30 || bar.positions(v, 1) != y) continue;
      if (best < 0 || std::abs(bar.positions(v, 0) - 15) < std::abs(bar.positions(best, 0) - 15)) best = v;
    }
    return best;
  }
  bool front(int v) const { return bar.positions(v, 2) == 30; }
};

// The eye is at x = 15, a grid line of the front face: rays to the back vertices there run along shared edges,
// which a non-watertight intersector lets slip between the triangles.
TEST_F(ClickPickTest, SeesTheFrontFaceAndNothingBehindIt) {
  std::vector<int> all(static_cast<size_t>(bar.positions.rows()));
  for (int v = 0; v < bar.positions.rows(); ++v) all[v] = v;
  const std::vector<int> seen = keepVisible(all, bar.positions, visible());
  ASSERT_FALSE(seen.empty());
  for (const int v : seen) EXPECT_TRUE(front(v)) << "vertex " << v << " is hidden but was kept";
  EXPECT_EQ(seen.size(), 5u * 21u);  // Every front vertex, the silhouette's included.
}

TEST_F(ClickPickTest, AClickOnTheSurfacePicksTheNearestVisibleCorner) {
  const int v = frontVertexAt(75);
  const auto pick = pickVertex(camera, bar.positions, {}, pixelOf(v) + glm::dvec2(1, 1), visible());
  ASSERT_TRUE(pick);
  EXPECT_EQ(pick->vertex, v);
  EXPECT_FALSE(pick->onMarker);
  EXPECT_NEAR(pick->point.z(), 30, 1e-4);
}

TEST_F(ClickPickTest, AMarkerOnTheSilhouetteIsPickedWhereItIsDrawnOffTheSurface) {
  const int low = frontVertexAt(0);
  const glm::dvec2 below = pixelOf(low) + glm::dvec2(0, 3);  // Off the mesh, inside a 4.5-pixel disc.
  EXPECT_FALSE(pickVertex(camera, bar.positions, {}, below, visible())) << "the ray should miss there";
  const auto pick = pickVertex(camera, bar.positions, {{low, 4.5}}, below, visible());
  ASSERT_TRUE(pick);
  EXPECT_EQ(pick->vertex, low);
  EXPECT_TRUE(pick->onMarker);
  EXPECT_EQ(pick->point, Eigen::Vector3d(bar.positions.row(low).transpose()));
  // Outside the disc, nothing; of two discs covering the pixel, the nearer on screen.
  EXPECT_FALSE(pickVertex(camera, bar.positions, {{low, 2.5}}, below, visible()));
  const int next = low + 1 < bar.positions.rows() && front(low + 1) ? low + 1 : low - 1;
  const auto nearer = pickVertex(camera, bar.positions, {{next, 100}, {low, 4.5}}, below, visible());
  ASSERT_TRUE(nearer);
  EXPECT_EQ(nearer->vertex, low);
}

TEST_F(ClickPickTest, AHiddenMarkerIsNotPicked) {
  int behind = -1;  // A back vertex (z = 0) right behind the middle of the front face.
  for (int v = 0; v < bar.positions.rows(); ++v) {
    if (bar.positions(v, 2) == 0 && bar.positions(v, 1) == 75 && bar.positions(v, 0) == 15) behind = v;
  }
  ASSERT_GE(behind, 0);
  const auto pick = pickVertex(camera, bar.positions, {{behind, 50}}, pixelOf(behind), visible());
  ASSERT_TRUE(pick);  // The front face there, not the hidden marker.
  EXPECT_FALSE(pick->onMarker);
  EXPECT_TRUE(front(pick->vertex));
}

TEST_F(ClickPickTest, ABrushAlongTheSilhouetteKeepsOnlyTheFront) {
  // What a large brush grows over from a bottom-edge vertex: both faces at the edge; the bottom one is hidden.
  std::vector<int> nearEdge;
  for (int v = 0; v < bar.positions.rows(); ++v) {
    if (bar.positions(v, 1) == 0 && bar.positions(v, 2) >= 22.5) nearEdge.push_back(v);
  }
  const std::vector<int> kept = keepVisible(nearEdge, bar.positions, visible());
  EXPECT_EQ(kept.size(), 5u);
  for (const int v : kept) EXPECT_TRUE(front(v)) << "vertex " << v;
}

}  // namespace
}  // namespace arap::viewer
