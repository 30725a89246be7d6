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

TEST(ReadPly, ReadsTheSameCubeAsTheOffFile) {
  const LoadedMesh reference = readMesh(meshFixture("cube.off"));
  for (const std::string name : {"cube.ply", "cube_quads.ply"}) {
    SCOPED_TRACE(name);
    const LoadedMesh loaded = readMesh(meshFixture(name));
    EXPECT_EQ(vertexPositions(loaded.mesh), vertexPositions(reference.mesh));
    EXPECT_EQ(loaded.mesh.n_faces(), 12u);
    EXPECT_EQ(test::boundaryHalfedgeCount(loaded.mesh), 0);
    EXPECT_TRUE(loaded.warnings.empty());
  }
}

TEST(ReadPly, SaysWhenOpenMeshSplitPolygons) {
  EXPECT_TRUE(readMesh(meshFixture("cube.ply")).notices.empty());
  const LoadedMesh quads = readMesh(meshFixture("cube_quads.ply"));
  ASSERT_EQ(quads.notices.size(), 1u);
  expectMentions(quads.notices[0], {"cube_quads.ply", "split into triangles", "6 faces became 12 triangles"});
}

TEST(ReadPly, RefusesWhatOpenMeshWouldRepairSilently) {
  // OpenMesh 9.0 reads these with read_mesh() == true and nothing on omerr, duplicating vertices; the importer's
  // non-manifold marks let the common checks name the edge and faces, numbered as in the file.
  expectRefused("nonmanifold_edge.ply", {"edge between vertices 0 and 1", "non-manifold", "face 0, face 1 and face 2"});
  expectRefused("inconsistent_orientation.ply",
                {"face 0 and face 1 are oriented inconsistently", "from vertex 0 to vertex 1"});
  expectRefused("nonmanifold_vertex.ply", {"vertex 0 is non-manifold", "2 separate fans"});
  expectRefused("index_out_of_range.ply", {"refers to a vertex that does not exist"});
}

TEST(ReadPly, RefusesFilesOpenMeshCannotRead) {
  expectRefused("no_faces.ply", {"contains no faces"});
  expectRefused("truncated.ply", {"OpenMesh could not read"});
  expectRefused("not_ply.ply", {"OpenMesh could not read"});
  expectRefused("missing.ply", {"does not exist"});
}

TEST(ReadStl, ReadsTheCubeWithMergedVertices) {
  const LoadedMesh loaded = readMesh(meshFixture("cube.stl"));
  EXPECT_EQ(loaded.mesh.n_vertices(), 8u);
  EXPECT_EQ(loaded.mesh.n_faces(), 12u);
  EXPECT_EQ(test::boundaryHalfedgeCount(loaded.mesh), 0);
  EXPECT_TRUE(loaded.warnings.empty());
}

TEST(ReadStl, RefusesANonManifoldEdge) {
  expectRefused("nonmanifold_edge.stl", {"edge between vertices 0 and 1", "non-manifold", "3 faces"});
}

}  // namespace
}  // namespace arap
