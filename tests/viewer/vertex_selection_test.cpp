// Brush and box selection on small meshes.

#include "vertex_selection.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "arap/pick/picker.h"
#include "arap/primitive_meshes.h"

namespace arap::viewer {
namespace {

// Two unit grids side by side in z = 0 with a gap of `gap` between them, as one mesh.
MeshData twoGrids(double gap, int cells) {
  const MeshData grid = makeGrid(1.0, cells);
  MeshData both;
  const Eigen::Index n = grid.positions.rows();
  both.positions.resize(2 * n, 3);
  both.positions << grid.positions, grid.positions;
  both.positions.bottomRows(n).col(0).array() += 1.0 + gap;
  both.triangles.resize(2 * grid.triangles.rows(), 3);
  both.triangles << grid.triangles, grid.triangles.array() + static_cast<int>(n);
  return both;
}

int nearestVertex(const Positions& positions, const Eigen::Vector3d& point) {
  Eigen::Index best = 0;
  (positions.rowwise() - point.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

TEST(BrushSelect, RadiusZeroPicksTheHitVertexAlone) {
  const MeshData grid = makeGrid(1.0, 8);
  const auto adjacency = VertexAdjacency::fromTriangles(grid.triangles, static_cast<int>(grid.positions.rows()));
  const Eigen::Vector3d hit(0.51, 0.49, 0);
  const int vertex = nearestVertex(grid.positions, hit);
  EXPECT_EQ(brushSelect(grid.positions, adjacency, vertex, hit, 0.0), std::vector<int>{vertex});
}

TEST(BrushSelect, SelectsExactlyTheVerticesWithinTheRadiusOnAConnectedPatch) {
  const MeshData grid = makeGrid(1.0, 10);
  const auto adjacency = VertexAdjacency::fromTriangles(grid.triangles, static_cast<int>(grid.positions.rows()));
  for (const double radius : {0.05, 0.15, 0.33}) {
    const Eigen::Vector3d hit(0.42, 0.57, 0);
    const auto selected = brushSelect(grid.positions, adjacency, nearestVertex(grid.positions, hit), hit, radius);
    // On a flat convex patch the disc is connected through the grid, so growth finds every vertex inside it.
    std::vector<int> expected;
    for (int v = 0; v < grid.positions.rows(); ++v) {
      if ((grid.positions.row(v).transpose() - hit).norm() <= radius) expected.push_back(v);
    }
    EXPECT_EQ(selected, expected) << "radius " << radius;
  }
}

TEST(BrushSelect, NeverCrossesAGapToAnotherPart) {
  const MeshData both = twoGrids(0.05, 10);
  const auto adjacency = VertexAdjacency::fromTriangles(both.triangles, static_cast<int>(both.positions.rows()));
  const Eigen::Vector3d hit(1.0, 0.5, 0);  // On the first grid's right edge; the second grid is 0.05 away.
  const auto selected = brushSelect(both.positions, adjacency, nearestVertex(both.positions, hit), hit, 0.3);
  ASSERT_FALSE(selected.empty());
  const int firstGridVertices = static_cast<int>(both.positions.rows() / 2);
  EXPECT_TRUE(std::all_of(selected.begin(), selected.end(), [&](int v) { return v < firstGridVertices; }));
}

// On a grid, k rings around one inner vertex are the vertices within k edges of it: a hexagon of 3k(k + 1) + 1.
TEST(RegionRings, GrowAndShrinkByRingsOfEdges) {
  const MeshData grid = makeGrid(1.0, 12);
  const auto vertexCount = static_cast<int>(grid.positions.rows());
  const VertexAdjacency adjacency = VertexAdjacency::fromTriangles(grid.triangles, vertexCount);
  const int centre = nearestVertex(grid.positions, grid.positions.colwise().mean().transpose());
  for (int k = 0; k <= 3; ++k) {
    EXPECT_EQ(grownByRings({centre}, adjacency, k).size(), static_cast<std::size_t>(3 * k * (k + 1) + 1)) << k;
  }
  const std::vector<int> three = grownByRings({centre}, adjacency, 3);
  EXPECT_TRUE(std::is_sorted(three.begin(), three.end()));
  EXPECT_EQ(shrunkByRings(three, adjacency, 2), (std::vector<int>(grownByRings({centre}, adjacency, 1))));
  EXPECT_EQ(shrunkByRings(three, adjacency, 3), std::vector<int>{centre});
  EXPECT_TRUE(shrunkByRings(three, adjacency, 4).empty());
}

TEST(BoxSelect, SelectsTheVerticesProjectedInsideTheBox) {
  const MeshData grid = makeGrid(1.0, 10);
  Camera camera;
  camera.setViewport(800, 800);
  camera.frame({0, 0, 0}, {1, 1, 0});
  // The left half of the screen holds the grid's x < 0.5 half (looking along −Z, +X is right).
  const auto selected = boxSelect(grid.positions, camera, {{0, 0}, {399, 800}}, [](int) { return true; });
  std::vector<int> expected;
  for (int v = 0; v < grid.positions.rows(); ++v) {
    if (grid.positions(v, 0) < 0.5 - 1e-9) expected.push_back(v);
  }
  EXPECT_EQ(selected, expected);
}

TEST(BoxSelect, LeavesOutVerticesHiddenBehindTheSurface) {
  const MeshData box = makeBox({1, 1, 1}, {3, 3, 3});
  const pick::Picker picker(box.positions, box.triangles);
  Camera camera;
  camera.setViewport(800, 800);
  camera.frame({0, 0, 0}, {1, 1, 1});
  const glm::dvec3 eye = camera.eye();
  const auto visible = [&](int v) {
    return !picker.occluded({eye.x, eye.y, eye.z}, box.positions.row(v).transpose(), 1e-4);
  };
  const auto selected = boxSelect(box.positions, camera, {{0, 0}, {800, 800}}, visible);
  // Looking along −Z from in front of the face z = 1, only that face's vertices are visible.
  std::vector<int> expected;
  for (int v = 0; v < box.positions.rows(); ++v) {
    if (box.positions(v, 2) == 1.0) expected.push_back(v);
  }
  EXPECT_EQ(selected, expected);
  // Without the occlusion test the whole box is inside the screen.
  EXPECT_EQ(boxSelect(box.positions, camera, {{0, 0}, {800, 800}}, [](int) { return true; }).size(),
            static_cast<size_t>(box.positions.rows()));
}

}  // namespace
}  // namespace arap::viewer
