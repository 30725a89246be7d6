// The viewer's smooth-shading normals: unit, outward, weighted by area, and the same whether computed whole or
// around the vertices that moved.

#include "vertex_normals.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../test_meshes.h"

namespace arap::viewer {
namespace {

constexpr double kUnitTolerance = 1e-6;  // A float normal's length is 1 to within a few float roundings.

Eigen::Vector3d normalOf(const VertexNormals& normals, int v) {
  const std::vector<float>& values = normals.values();
  return {values[3 * v], values[3 * v + 1], values[3 * v + 2]};
}

VertexNormals computedOn(const MeshData& mesh) {
  VertexNormals normals(mesh.triangles, static_cast<int>(mesh.positions.rows()));
  normals.computeAll(mesh.positions);
  return normals;
}

TEST(VertexNormals, AreUnitAndPointOutOfEveryConvexClosedMesh) {
  for (const test::NamedMesh& named : test::meshFamily()) {
    if (named.name == "grid") continue;  // Open and flat: the next test's.
    const MeshData& mesh = named.mesh;
    const VertexNormals normals = computedOn(mesh);
    const Eigen::RowVector3d centroid = mesh.positions.colwise().mean();
    for (int v = 0; v < mesh.positions.rows(); ++v) {
      const Eigen::Vector3d n = normalOf(normals, v);
      EXPECT_NEAR(n.norm(), 1.0, kUnitTolerance) << named.name << " vertex " << v;
      // Every triangle of a convex mesh faces away from a point inside it, and so does any sum of their normals.
      EXPECT_GT(n.dot((mesh.positions.row(v) - centroid).transpose()), 0.0) << named.name << " vertex " << v;
    }
  }
}

TEST(VertexNormals, OfAFlatGridAreAllItsPlanesNormal) {
  const MeshData grid = makeGrid(2.0, 10);
  const VertexNormals normals = computedOn(grid);
  for (int v = 0; v < grid.positions.rows(); ++v) EXPECT_EQ(normalOf(normals, v), Eigen::Vector3d(0, 0, 1)) << v;
}

TEST(VertexNormals, WeighEachTriangleByItsArea) {
  // Vertex 0 is on a triangle of area 2 in the plane z = 0 and one of area 1/2 in the plane x = 0.
  MeshData fan;
  fan.positions.resize(5, 3);
  fan.positions << 0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 1, 0, 0, 0, 1;
  fan.triangles.resize(2, 3);
  fan.triangles << 0, 1, 2, 0, 3, 4;
  const VertexNormals normals = computedOn(fan);
  const Eigen::Vector3d expected = Eigen::Vector3d(1, 0, 4).normalized();  // 2·area along each plane's normal.
  EXPECT_LT((normalOf(normals, 0) - expected).norm(), kUnitTolerance);
  EXPECT_EQ(normalOf(normals, 1), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(normalOf(normals, 4), Eigen::Vector3d(1, 0, 0));
}

TEST(VertexNormals, AreZeroOffEveryTriangleAndOnTrianglesOfNoArea) {
  // Vertices 0-2 make a triangle of no area (on one line); vertex 3 is on no triangle.
  MeshData mesh;
  mesh.positions.resize(4, 3);
  mesh.positions << 0, 0, 0, 1, 1, 1, 2, 2, 2, 5, 0, 0;
  mesh.triangles.resize(1, 3);
  mesh.triangles << 0, 1, 2;
  const VertexNormals normals = computedOn(mesh);
  for (int v = 0; v < 4; ++v) EXPECT_EQ(normalOf(normals, v), Eigen::Vector3d::Zero()) << v;
}

TEST(VertexNormals, AroundMovedVerticesAreExactlyTheWholeComputations) {
  for (const test::NamedMesh& named : test::meshFamily()) {
    MeshData mesh = named.mesh;
    const int vertexCount = static_cast<int>(mesh.positions.rows());
    const double scale = 0.05 * boundingBoxDiagonal(mesh.positions);
    VertexNormals updated = computedOn(mesh);
    // Three rounds, each moving a different set: a block of ids and a scattering.
    for (int round = 1; round <= 3; ++round) {
      std::vector<int> moved;
      for (int v = 0; v < vertexCount; ++v) {
        if ((v >= 10 * round && v < 10 * round + 25) || v % (5 + round) == 0) moved.push_back(v);
      }
      const std::vector<float> before = updated.values();
      for (const int v : moved) {
        mesh.positions.row(v) += scale * Eigen::RowVector3d(std::sin(v + round), std::cos(2.0 * v), std::sin(3.0 * v));
      }
      const std::vector<int>& corners = updated.computeAround(mesh.positions, moved);
      const VertexNormals whole = computedOn(mesh);
      ASSERT_EQ(updated.values(), whole.values()) << named.name << " round " << round;
      // The renderer uploads only the corners returned: every normal that changed is among them.
      for (int v = 0; v < vertexCount; ++v) {
        if (normalOf(whole, v) == Eigen::Vector3d(before[3 * v], before[3 * v + 1], before[3 * v + 2])) continue;
        EXPECT_NE(std::find(corners.begin(), corners.end(), v), corners.end()) << named.name << " vertex " << v;
      }
    }
  }
}

}  // namespace
}  // namespace arap::viewer
