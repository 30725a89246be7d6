#include <gtest/gtest.h>

#include <string>

#include "arap/errors.h"
#include "arap/mesh_io.h"
#include "mesh_io_expectations.h"

namespace arap {
namespace {

using test::expectMentions;
using test::expectRefused;
using test::meshFixture;

TEST(ReadObj, ReadsTheSameCubeAsTheOffFile) {
  const LoadedMesh reference = readMesh(meshFixture("cube.off"));
  const LoadedMesh loaded = readMesh(meshFixture("cube.obj"));
  EXPECT_EQ(loaded.mesh.positions, reference.mesh.positions);
  EXPECT_EQ(loaded.mesh.triangles, reference.mesh.triangles);
  EXPECT_TRUE(loaded.warnings.empty());
  EXPECT_TRUE(loaded.notices.empty());
}

TEST(ReadObj, ReadsEveryFaceFormNegativeIndicesAndIgnoredStatementsIdentically) {
  const LoadedMesh reference = readMesh(meshFixture("cube.obj"));
  // cube_slashes.obj mixes a, a/b, a/b/c and a//c, has CRLF endings and mtllib, o, g, s, usemtl, vt, vn, vp, l lines.
  for (const std::string name : {"cube_slashes.obj", "cube_negative_indices.obj", "cube_w.obj"}) {
    SCOPED_TRACE(name);
    const LoadedMesh loaded = readMesh(meshFixture(name));
    EXPECT_EQ(loaded.mesh.positions, reference.mesh.positions);
    EXPECT_EQ(loaded.mesh.triangles, reference.mesh.triangles);
    EXPECT_TRUE(loaded.warnings.empty());
  }
}

TEST(ReadObj, SplitsQuadsIntoTrianglesAndSaysSo) {
  const LoadedMesh quads = readMesh(meshFixture("cube_quads.obj"));
  EXPECT_EQ(quads.mesh.triangles, readMesh(meshFixture("cube.obj")).mesh.triangles);
  ASSERT_EQ(quads.notices.size(), 1u);
  expectMentions(quads.notices[0], {"cube_quads.obj", "6 polygons with more than 3 vertices are split"});
}

TEST(ReadObj, RefusesBadIndicesWithTheirLine) {
  expectRefused("index_out_of_range.obj", {"line 16:", "face 7 refers to vertex 9, but the file defines 8 vertices"});
  expectRefused("zero_index.obj", {"line 16:", "face 7 refers to vertex 0", "start at 1"});
  expectRefused("negative_out_of_range.obj",
                {"line 3:", "face 1 refers to vertex -3", "only 2 vertices are defined before this line"});
  expectRefused("bad_face_vertex.obj", {"line 16:", "face 7", "'1/a'"});
}

TEST(ReadObj, RefusesCoordinatesThatAreNotFiniteNumbers) {
  expectRefused("nan_coordinate.obj", {"line 5:", "vertex 4", "'nan'", "not a finite number"});
  expectRefused("overflow_coordinate.obj", {"line 5:", "vertex 4", "'-1e400'", "not a finite number"});
  expectRefused("short_vertex.obj", {"line 5:", "'v x y z'", "'v 0 1'"});
}

TEST(ReadObj, RefusesDegenerateFacesAndFilesWithoutFaces) {
  expectRefused("face_with_two_vertices.obj", {"line 16:", "face 7 has 2 vertices", "at least 3"});
  expectRefused("repeated_vertex.obj", {"line 16:", "face 7 uses vertex 2 more than once"});
  expectRefused("no_faces.obj", {"contains no faces"});
  expectRefused("not_obj.obj", {"line 1:", "not an OBJ statement", "'OFF'"});
}

TEST(ReadObj, RefusesBrokenTopologyCountingFromOneAsTheFileDoes) {
  expectRefused("nonmanifold_edge.obj", {"line 6:", "edge between vertices 1 and 2", "3 faces", "face 1 on line 6",
                                         "face 2 on line 7", "face 3 on line 8"});
  expectRefused("inconsistent_orientation.obj",
                {"line 6:", "face 1 on line 5 and face 2 on line 6", "oriented inconsistently", "vertex 1 to vertex 2"});
}

TEST(ReadObj, KeepsUnreferencedVerticesWithAWarning) {
  const LoadedMesh loaded = readMesh(meshFixture("unreferenced_vertex.obj"));
  EXPECT_EQ(loaded.mesh.vertexCount(), 9);
  ASSERT_EQ(loaded.warnings.size(), 1u);
  expectMentions(loaded.warnings[0], {"unreferenced_vertex.obj", "1 of 9 vertices are not used by any face (vertex 9)"});
}

}  // namespace
}  // namespace arap
