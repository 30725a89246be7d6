// The drawn surface shows each corner's own texture coordinate and colour, and nothing else changes: every drawn
// triangle is a mesh triangle.

#include "surface_appearance.h"

#include <gtest/gtest.h>

#include <array>
#include <set>
#include <string>

#include "arap/mesh_io.h"

namespace arap::viewer {
namespace {

std::string fixture(const std::string& name) { return std::string(ARAP_TEST_DATA_DIR) + "/meshes/" + name; }

/// Each drawn triangle shows the mesh triangle of the same place in the material order, corner for corner.
void expectSameTriangles(const MeshDocument& mesh, const SurfaceAppearance& appearance) {
  ASSERT_EQ(appearance.indices.size(), 3 * static_cast<std::size_t>(mesh.triangleCount()));
  int drawn = 0;
  for (const auto& range : appearance.ranges) drawn += range.triangleCount;
  EXPECT_EQ(drawn, mesh.triangleCount());
  std::multiset<std::array<int, 3>> meshTriangles, drawnTriangles;
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    meshTriangles.insert({mesh.triangles(t, 0), mesh.triangles(t, 1), mesh.triangles(t, 2)});
    std::array<int, 3> shown{};
    for (int k = 0; k < 3; ++k) shown[k] = appearance.meshVertex[appearance.indices[3 * t + k]];
    drawnTriangles.insert(shown);
  }
  EXPECT_EQ(drawnTriangles, meshTriangles);
}

TEST(SurfaceAppearance, APlainMeshIsDrawnWithItsOwnVertices) {
  const MeshDocument cube = readMesh(fixture("cube.off")).mesh;
  const SurfaceAppearance appearance = SurfaceAppearance::of(cube);
  EXPECT_TRUE(appearance.sharesMeshVertices());
  EXPECT_FALSE(appearance.hasTexCoords);
  EXPECT_FALSE(appearance.hasColors);
  EXPECT_EQ(appearance.defaultShading(), SurfaceShading::Plain);
  expectSameTriangles(cube, appearance);
}

TEST(SurfaceAppearance, SplitsVerticesAtTextureSeamsAndGroupsTrianglesByMaterial) {
  const MeshDocument cube = readMesh(fixture("round_trip/textured_quads.obj")).mesh;
  const SurfaceAppearance appearance = SurfaceAppearance::of(cube);
  EXPECT_FALSE(appearance.sharesMeshVertices()) << "each face has its own texture coordinates";
  EXPECT_TRUE(appearance.hasTexCoords);
  EXPECT_EQ(appearance.defaultShading(), SurfaceShading::Texture) << "the red material has a texture";
  expectSameTriangles(cube, appearance);
  ASSERT_EQ(appearance.ranges.size(), 2u);
  EXPECT_EQ(appearance.ranges[0].material, 0);
  EXPECT_EQ(appearance.ranges[0].triangleCount, 4);
  EXPECT_EQ(appearance.ranges[1].material, 1);
  // Corner by corner (the first triangle is the first face's fan 0-1-2): the drawn vertex has the corner's uv.
  for (int k = 0; k < 3; ++k) {
    const unsigned drawn = appearance.indices[k];
    const int texCoord = cube.cornerTexCoords[k];
    EXPECT_EQ(appearance.texCoords[2 * drawn], static_cast<float>(cube.texCoords(texCoord, 0)));
    EXPECT_EQ(appearance.texCoords[2 * drawn + 1], static_cast<float>(cube.texCoords(texCoord, 1)));
    // The file has vertex colours: they are the drawn colour.
    EXPECT_EQ(appearance.colors[4 * drawn], cube.vertexColors(cube.cornerVertices[k], 0));
  }
}

TEST(SurfaceAppearance, FaceColoursSplitEveryFaceAndAreItsColour) {
  MeshDocument cube = readMesh(fixture("round_trip/coloured_quads.off")).mesh;
  cube.vertexColors.resize(0, 4);  // Face colours alone.
  const SurfaceAppearance appearance = SurfaceAppearance::of(cube);
  EXPECT_TRUE(appearance.hasColors);
  EXPECT_EQ(appearance.defaultShading(), SurfaceShading::Colors);
  expectSameTriangles(cube, appearance);
  for (int t = 0; t < cube.triangleCount(); ++t) {
    const unsigned drawn = appearance.indices[3 * t];
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(appearance.colors[4 * drawn + k], cube.faceColors(cube.triangleFaces[t], k)) << "triangle " << t;
    }
  }
}

}  // namespace
}  // namespace arap::viewer
