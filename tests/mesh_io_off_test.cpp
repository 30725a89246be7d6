#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "arap/errors.h"
#include "arap/mesh_io.h"
#include "mesh_io_expectations.h"

namespace arap {
namespace {

using test::expectMentions;
using test::expectRefused;
using test::meshFixture;

TEST(ReadOff, ReadsTheCubeAsAClosedTriangleMeshInFileOrder) {
  const LoadedMesh loaded = readMesh(meshFixture("cube.off"));
  EXPECT_EQ(loaded.mesh.vertexCount(), 8);
  EXPECT_EQ(loaded.mesh.triangleCount(), 12);
  EXPECT_TRUE(loaded.warnings.empty());
  EXPECT_TRUE(loaded.notices.empty());
  EXPECT_EQ(test::boundaryHalfedgeCount(loaded.mesh), 0);
  // Euler characteristic of a sphere.
  EXPECT_EQ(static_cast<int>(loaded.mesh.vertexCount() - test::edgeCount(loaded.mesh) + loaded.mesh.triangleCount()), 2);
  EXPECT_EQ(loaded.mesh.positions.row(6), Eigen::RowVector3d(1, 1, 1));
  EXPECT_EQ(loaded.mesh.triangles.row(0), Eigen::RowVector3i(0, 3, 2));
}

TEST(ReadOff, ReadsEverySpellingOfTheSameCubeIdentically) {
  const LoadedMesh reference = readMesh(meshFixture("cube.off"));
  for (const std::string name : {"cube_crlf.off", "cube_comments.off", "cube_counts_on_off_line.off",
                                 "cube_trailing_space.off", "cube_no_final_newline.off", "cube_coff.off",
                                 "cube_noff.off", "cube_stcnoff.off"}) {
    SCOPED_TRACE(name);
    const LoadedMesh loaded = readMesh(meshFixture(name));
    EXPECT_EQ(loaded.mesh.positions, reference.mesh.positions);
    EXPECT_EQ(loaded.mesh.triangles, reference.mesh.triangles);
    EXPECT_TRUE(loaded.warnings.empty());
    EXPECT_TRUE(loaded.notices.empty());
  }
}

TEST(ReadOff, ReadsTheExtensionCaseInsensitively) {
  const auto folder = std::filesystem::temp_directory_path() / ("arap_mesh_io_case_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const auto upper = folder / "CUBE.OFF";
  std::filesystem::copy_file(meshFixture("cube.off"), upper, std::filesystem::copy_options::overwrite_existing);
  EXPECT_EQ(readMesh(upper).mesh.triangleCount(), 12);
  std::filesystem::remove_all(folder);
}

TEST(ReadOff, SplitsQuadsIntoTrianglesAndSaysSo) {
  const LoadedMesh quads = readMesh(meshFixture("cube_quads.off"));
  EXPECT_EQ(quads.mesh.triangleCount(), 12);
  EXPECT_EQ(test::boundaryHalfedgeCount(quads.mesh), 0);
  ASSERT_EQ(quads.notices.size(), 1u);
  expectMentions(quads.notices[0], {"cube_quads.off", "6 polygons with more than 3 vertices are split"});
  // The fan of each quad is exactly the triangulation written out in cube.off.
  EXPECT_EQ(quads.mesh.triangles, readMesh(meshFixture("cube.off")).mesh.triangles);
}

TEST(ReadOff, RefusesFilesThatAreMissingEmptyOrNotOff) {
  expectRefused("does_not_exist.off", {"does not exist"});
  expectRefused("empty.off", {"empty"});
  expectRefused("only_comments.off", {"not an OFF file"});
  expectRefused("not_off.off", {"line 1:", "not an OFF file", "'ply'"});
  expectRefused("bad_counts.off", {"line 2:", "counts"});
}

TEST(ReadOff, RefusesADirectory) {
  const auto folder = std::filesystem::temp_directory_path() / ("arap_mesh_io_dir_" + std::to_string(::getpid()));
  const auto directory = folder / "looks_like_a_mesh.off";
  std::filesystem::create_directories(directory);
  const std::string message = test::refusalMessage(directory.string());
  expectMentions(message, {"looks_like_a_mesh.off", "directory"});
  std::filesystem::remove_all(folder);
}

TEST(ReadOff, RefusesAPathThroughARegularFile) {
  // Such a path cannot resolve, whoever runs the test.
  expectMentions(test::refusalMessage(meshFixture("cube.off") + "/inner.off"), {"cube.off/inner.off"});
}

TEST(ReadOff, RefusesAFileWithoutReadPermission) {
  const auto folder = std::filesystem::temp_directory_path() / ("arap_mesh_io_perm_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const auto locked = folder / "locked.off";
  std::filesystem::copy_file(meshFixture("cube.off"), locked, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::permissions(locked, std::filesystem::perms::none);
  const bool readableAnyway = std::ifstream(locked).good();  // root reads files without permission bits
  if (!readableAnyway) expectMentions(test::refusalMessage(locked.string()), {"locked.off", "cannot be opened"});
  std::filesystem::permissions(locked, std::filesystem::perms::owner_all);
  std::filesystem::remove_all(folder);
  if (readableAnyway) GTEST_SKIP() << "running with permission to read any file, so a locked file cannot be tested.";
}

TEST(ReadOff, RefusesUnsupportedVariantsSayingTheyAreNotSupported) {
  expectRefused("binary.off", {"line 1:", "binary OFF is not supported"});
  expectRefused("four_off.off", {"line 1:", "4OFF", "not supported"});
  expectRefused("n_off.off", {"line 1:", "nOFF", "not supported"});
}

TEST(ReadOff, RefusesHeadersWhoseCountsDoNotMatchTheContent) {
  // 6 vertices declared, 8 present: the 7th vertex line is read as a face.
  expectRefused("too_few_vertices_declared.off", {"line 9:", "face 0", "looks like a vertex", "fewer vertices (6)"});
  // 10 declared, 8 present: the first face line is read as a vertex.
  expectRefused("too_many_vertices_declared.off",
                {"line 11:", "vertex 8", "looks like a face", "declares more vertices (10) than the file has (8)"});
  expectRefused("too_few_faces_declared.off", {"line 21:", "declares 8 vertices and 10 faces", "more data"});
  expectRefused("too_many_faces_declared.off", {"line 22:", "declares 8 vertices and 14 faces", "ends after 12 faces"});
  expectRefused("truncated.off", {"line 8:", "ends after 6 vertices", "truncated"});
  expectRefused("two_coordinates.off", {"line 5:", "vertex 2 should be 3 numbers", "'1 1'"});
}

TEST(ReadOff, RefusesAHugeDeclaredCountBeforeAllocatingAnything) {
  // 2e9 vertices would be 48 GB of points; the file holds one, and the reader must find that out without reserving.
  expectRefused("huge_counts.off", {"line 3:", "declares 2000000000 vertices", "ends after 1 vertex", "truncated"});
  expectRefused("huge_counts_beyond_int.off", {"line 2:", "5000000000 vertices", "more than the 2147483647"});
}

TEST(ReadOff, RefusesIndicesOutOfRangeNegativeOrNotWhole) {
  expectRefused("index_out_of_range.off",
                {"line 16:", "face 5 refers to vertex 412, but the file declares 8 vertices"});
  expectRefused("negative_index.off", {"line 14:", "face 3 refers to vertex -1"});
  expectRefused("non_integer_index.off", {"line 14:", "face 3", "'6.5'", "not a whole number"});
}

TEST(ReadOff, RefusesCoordinatesThatAreNotFiniteNumbers) {
  expectRefused("nan_coordinate.off", {"line 5:", "vertex 2", "'nan'", "not a finite number"});
  expectRefused("inf_coordinate.off", {"line 5:", "vertex 2", "'inf'", "not a finite number"});
  expectRefused("overflow_coordinate.off", {"line 5:", "vertex 2", "'1e400'", "not a finite number"});
  expectRefused("garbage_coordinate.off", {"line 5:", "vertex 2", "'1x'", "not a finite number"});
}

TEST(ReadOff, RefusesDegenerateFaceRecords) {
  expectRefused("face_with_two_vertices.off", {"line 15:", "face 4 has 2 vertices", "at least 3"});
  expectRefused("face_lists_too_few_indices.off", {"line 15:", "face 4 declares 4 vertices but lists only 3"});
  expectRefused("repeated_vertex.off", {"line 15:", "face 4 uses vertex 1 more than once"});
  expectRefused("no_faces.off", {"contains no faces"});
}

TEST(ReadOff, RefusesNonManifoldEdgesNamingTheirVerticesAndFaces) {
  expectRefused("nonmanifold_edge.off", {"line 8:", "edge between vertices 0 and 1", "non-manifold", "3 faces",
                                         "face 0 on line 8", "face 1 on line 9", "face 2 on line 10"});
}

TEST(ReadOff, RefusesNonManifoldVerticesNamingThem) {
  expectRefused("nonmanifold_vertex.off", {"line 9:", "vertex 0 is non-manifold", "2 separate fans", "face 0 on line 8",
                                           "face 1 on line 9"});
}

TEST(ReadOff, RefusesInconsistentlyOrientedNeighbours) {
  expectRefused("inconsistent_orientation.off", {"line 8:", "face 0 on line 7 and face 1 on line 8",
                                                 "oriented inconsistently", "from vertex 0 to vertex 1"});
}

TEST(ReadOff, RefusesDuplicateFacesInEitherOrientation) {
  expectRefused("duplicate_faces.off", {"line 23:", "face 12 on line 23 duplicates face 7 on line 18"});
  expectRefused("duplicate_reversed_face.off", {"face 1 on line 7 duplicates face 0 on line 6"});
}

TEST(ReadOff, RefusalsAreWholeSentences) {
  for (const std::string name : {"empty.off", "binary.off", "too_few_faces_declared.off", "nonmanifold_edge.off",
                                 "nonmanifold_vertex.off", "duplicate_faces.off", "nan_coordinate.off"}) {
    SCOPED_TRACE(name);
    test::expectSentence(test::refusalMessage(meshFixture(name)));
  }
}

TEST(ReadOff, WarningsAndNoticesAreWholeSentencesNamingTheFile) {
  for (const std::string name : {"zero_area_face.off", "unreferenced_vertex.off", "two_components.off",
                                 "cube_quads.off"}) {
    SCOPED_TRACE(name);
    const LoadedMesh loaded = readMesh(meshFixture(name));
    EXPECT_EQ(loaded.warnings.size() + loaded.notices.size(), 1u);
    for (const auto& list : {loaded.warnings, loaded.notices}) {
      for (const auto& sentence : list) {
        expectMentions(sentence, {name});
        test::expectSentence(sentence);
      }
    }
  }
}

TEST(ReadOff, WarnsAboutZeroAreaFacesButLoadsThem) {
  const LoadedMesh loaded = readMesh(meshFixture("zero_area_face.off"));
  EXPECT_EQ(loaded.mesh.triangleCount(), 2);
  ASSERT_EQ(loaded.warnings.size(), 1u);
  expectMentions(loaded.warnings[0], {"zero_area_face.off", "1 of 2 triangles have zero area", "face 1 on line 8"});
}

TEST(ReadOff, KeepsUnreferencedVerticesInPlaceWithAWarning) {
  const LoadedMesh loaded = readMesh(meshFixture("unreferenced_vertex.off"));
  ASSERT_EQ(loaded.mesh.vertexCount(), 9u);
  EXPECT_EQ(loaded.mesh.positions.row(8), Eigen::RowVector3d(5, 5, 5));
  EXPECT_EQ(loaded.mesh.triangles, readMesh(meshFixture("cube.off")).mesh.triangles);
  ASSERT_EQ(loaded.warnings.size(), 1u);
  expectMentions(loaded.warnings[0], {"unreferenced_vertex.off", "1 of 9 vertices are not used by any face (vertex 8)"});
}

TEST(ReadOff, WarnsAboutSeveralConnectedComponents) {
  const LoadedMesh loaded = readMesh(meshFixture("two_components.off"));
  EXPECT_EQ(loaded.mesh.triangleCount(), 2);
  ASSERT_EQ(loaded.warnings.size(), 1u);
  expectMentions(loaded.warnings[0], {"two_components.off", "2 connected components", "the largest has 1 face,"});
}

TEST(ReadMesh, RefusesAnUnknownExtensionListingTheSupportedOnes) {
  const std::string message = test::refusalMessage(meshFixture("cube.xyz"));
  expectMentions(message, {"cube.xyz", "'.xyz'", ".off, .obj, .ply or .stl"});
}

}  // namespace
}  // namespace arap
