#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "arap/errors.h"
#include "arap/mesh_io.h"
#include "mesh_io_expectations.h"
#include "test_support.h"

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
    EXPECT_EQ(loaded.mesh.positions, reference.mesh.positions);
    EXPECT_EQ(loaded.mesh.triangleCount(), 12);
    EXPECT_EQ(test::boundaryHalfedgeCount(loaded.mesh), 0);
    EXPECT_TRUE(loaded.warnings.empty());
  }
}

TEST(ReadPly, KeepsPolygonsAndSaysTheSolverSplitsThem) {
  EXPECT_TRUE(readMesh(meshFixture("cube.ply")).notices.empty());
  const LoadedMesh quads = readMesh(meshFixture("cube_quads.ply"));
  ASSERT_EQ(quads.notices.size(), 1u);
  expectMentions(quads.notices[0], {"cube_quads.ply", "6 polygons", "split into triangles for the solver"});
  EXPECT_EQ(quads.mesh.faceCount(), 6);
  EXPECT_EQ(quads.mesh.faceSize(0), 4);
}

TEST(ReadPly, RefusesWhatOpenMeshWouldRepairSilently) {
  // OpenMesh 9.0 reads these with read_mesh() == true and nothing on omerr, duplicating vertices; the common checks
  // name the edge and the faces, numbered as in the file, with their lines.
  expectRefused("nonmanifold_edge.ply", {"edge between vertices 0 and 1", "non-manifold",
                                         "face 0 on line 15, face 1 on line 16 and face 2 on line 17"});
  expectRefused("inconsistent_orientation.ply",
                {"face 0 on line 14 and face 1 on line 15 are oriented inconsistently", "from vertex 0 to vertex 1"});
  expectRefused("nonmanifold_vertex.ply", {"vertex 0 is non-manifold", "2 separate fans"});
  expectRefused("index_out_of_range.ply", {"line 23:", "face 5 refers to vertex 412", "declares 8 vertices"});
}

TEST(ReadPly, RefusesFilesOpenMeshCannotRead) {
  expectRefused("no_faces.ply", {"contains no faces"});
  expectRefused("truncated.ply", {"line 17:", "ends after 7 of the 8 vertex elements", "truncated"});
  expectRefused("not_ply.ply", {"line 1:", "starts with the line 'ply'", "not a PLY file"});
  expectRefused("missing.ply", {"does not exist"});
}

TEST(ReadPly, RefusesCountsThatLieAndValuesThatAreNotNumbersBeforeOpenMeshReadsThem) {
  // OpenMesh 9.0 reserves 2e9 vertices (std::bad_alloc), ignores faces beyond the count and reads "nan" as garbage.
  expectRefused("huge_counts.ply", {"line 10:", "ends after 1 of the 2000000000 vertex elements"});
  expectRefused("too_few_faces_declared.ply", {"line 28:", "more data after the 8 vertex and 10 face elements"});
  expectRefused("nan_coordinate.ply", {"line 12:", "vertex 2 has 'nan' for y", "not a finite number"});
  expectRefused("negative_index.ply", {"line 21:", "face 3 refers to vertex -1"});
}

TEST(ReadStl, ReadsTheCubeWithMergedVertices) {
  const LoadedMesh loaded = readMesh(meshFixture("cube.stl"));
  EXPECT_EQ(loaded.mesh.vertexCount(), 8);
  EXPECT_EQ(loaded.mesh.triangleCount(), 12);
  EXPECT_EQ(test::boundaryHalfedgeCount(loaded.mesh), 0);
  EXPECT_TRUE(loaded.warnings.empty());
}

TEST(ReadStl, RefusesWhatOpenMeshWouldReadSilently) {
  // OpenMesh 9.0 drops a cut ASCII facet and reads "nan" or "1x" as some number.
  expectRefused("truncated.stl", {"line 46:", "'vertex 1'"});
  expectRefused("nan_coordinate.stl", {"line 11:", "'vertex 1 nan 0'", "3 finite numbers"});
  expectRefused("garbage_coordinate.stl", {"line 11:", "'vertex 1 1x 0'"});
  expectRefused("truncated_binary.stl", {"declares 12 triangles, which take 684 bytes", "334 bytes"});
}

TEST(ReadStl, RefusesLinesOpenMeshWouldReadAsOtherCorners) {
  // OpenMesh 9.0 takes the 3 lines after any line holding "outer" as a triangle's corners, whatever they say.
  const test::TemporaryFolder folder;
  const auto refusal = [&](const std::string& text) {
    const auto path = folder.path() / "cube.stl";
    std::ofstream(path) << text;
    return test::inputErrorOf([&] { readMesh(path); });
  };
  const std::string facet = " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n"
                            "  endloop\n endfacet\n";
  std::ofstream(folder.path() / "ok.stl") << "solid ok\n" + facet + "endsolid ok\n";
  EXPECT_EQ(readMesh(folder.path() / "ok.stl").mesh.triangleCount(), 1);
  expectMentions(refusal("solid ok\n facet normal 0 0 1\n  outer loop\n\n   vertex 0 0 0\n   vertex 1 0 0\n"
                         "   vertex 0 1 0\n  endloop\n endfacet\nendsolid ok\n"),
                 {"line 4:", "the 3 lines after 'outer loop'"});
  expectMentions(refusal("solid outer shell\n" + facet + "endsolid outer shell\n"),
                 {"line 1:", "the solid's name holds the word 'outer'"});
  expectMentions(refusal("solid ok\n facet normal 0 0 1\n  Outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
                         "   vertex 0 1 0\n  endloop\n endfacet\nendsolid ok\n"),
                 {"line 3:", "only in lower or upper case"});
}

TEST(ReadStl, RefusesACoordinateTooCloseToZeroButKeepsZeroAndSmallOnes) {
  // OpenMesh merges points whose coordinates differ by at most FLT_MIN; below 2^-100 that is not transitive.
  const test::TemporaryFolder folder;
  const auto facetWith = [](const std::string& x) {
    return "solid s\n facet normal 0 0 1\n  outer loop\n   vertex " + x + " 0 0\n   vertex 1 0 0\n"
           "   vertex 0 1 0\n  endloop\n endfacet\nendsolid s\n";
  };
  const auto path = folder.path() / "tiny.stl";
  std::ofstream(path) << facetWith("1e-35");
  expectMentions(test::inputErrorOf([&] { readMesh(path); }),
                 {"line 4:", "the coordinate 1e-35 is not 0 but smaller than 7.9e-31", "write it as 0"});
  for (const std::string kept : {"0", "-0", "1e-29", "-3.5e-20"}) {
    std::ofstream(path) << facetWith(kept);
    EXPECT_EQ(readMesh(path).mesh.triangleCount(), 1) << kept;
  }
}

TEST(ReadStl, RefusesANonManifoldEdge) {
  expectRefused("nonmanifold_edge.stl", {"edge between vertices 0 and 1", "non-manifold", "3 faces"});
}

}  // namespace
}  // namespace arap
