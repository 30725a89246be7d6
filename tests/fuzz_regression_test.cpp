// Every input a fuzz target (tests/fuzz) found a crash, hang or sanitizer report with, kept as a fixture in
// tests/fuzz/regressions/<target>/ and refused here with an InputError that names the file. .ci/fuzz.sh also replays
// these inputs first, under the sanitizers.

#include <gtest/gtest.h>

#include <string>

#include "arap/errors.h"
#include "arap/mesh_io.h"
#include "test_support.h"

namespace {

using arap::test::inputErrorOf;

/// Path of a saved fuzz finding: tests/fuzz/regressions/<target>/<name>.
std::string findingPath(const std::string& target, const std::string& name) {
  return arap::test::fixturePath("../fuzz/regressions/" + target + "/" + name);
}

TEST(ReadMeshObj, RefusesAFaceIndexOfInt64MinNamingTheFileAndLine) {
  // obj_fuzzer: "f 1 2 -9223372036854775808" negated the index to compare it with the vertex count, a signed
  // overflow (UBSan: negation of -9223372036854775808 cannot be represented in type 'long').
  const std::string path = findingPath("obj_fuzzer", "face_index_int64_min.obj");
  const std::string message = inputErrorOf([&] { arap::readMesh(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("line 4: face 1 refers to vertex -9223372036854775808 (counting back), but only 3 vertices"),
            std::string::npos)
      << message;
}

TEST(ReadMeshPly, RefusesAHeaderWithoutEndHeaderInsteadOfHangingInOpenMesh) {
  // ply_fuzzer: a header of junk lines with no end_header made OpenMesh 9.0 print "Unsupported keyword" for ever.
  const std::string path = findingPath("ply_fuzzer", "header_without_end.ply");
  const std::string message = inputErrorOf([&] { arap::readMesh(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("line 4: the header has 'prop', which is not a PLY header keyword"), std::string::npos)
      << message;
}

TEST(ReadMeshPly, RefusesAHeaderWithoutElementsInsteadOfHangingInOpenMesh) {
  // ply_fuzzer: a binary header with a bad version and no element lines made OpenMesh's can_u_read loop for ever.
  const std::string path = findingPath("ply_fuzzer", "header_without_elements.ply");
  const std::string message = inputErrorOf([&] { arap::readMesh(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("line 2: the format line reads"), std::string::npos) << message;
}

TEST(ReadMeshPly, RefusesAFirstLineOtherThanPlyInsteadOfHangingInOpenMesh) {
  // ply_fuzzer: "PLY" (upper case) and a header of junk made OpenMesh's can_u_read loop for ever.
  const std::string path = findingPath("ply_fuzzer", "uppercase_magic.ply");
  const std::string message = inputErrorOf([&] { arap::readMesh(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("line 1: a PLY file starts with the line 'ply'"), std::string::npos) << message;
}

TEST(ReadMeshStl, RefusesAnOuterLoopThatIsNotAStatement) {
  // stl_fuzzer: a facet with two vertices and no 'endfacet', then junk and more vertices; OpenMesh read the vertices
  // into other facets, so the file written back had other triangles than the one read. Its "0:  outer loop" is
  // where OpenMesh starts reading corners.
  const std::string path = findingPath("stl_fuzzer", "unclosed_facet.stl");
  const std::string message = inputErrorOf([&] { arap::readMesh(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("line 3: '0: outer loop' holds the word 'outer'"), std::string::npos) << message;
}

TEST(ReadMeshStl, RefusesASolidNameHoldingOuter) {
  // stl_fuzzer: "solid testequal vertices0<VT>  outer loop" then three junk lines; OpenMesh read the first line as the
  // start of a triangle and the junk as its corners. The name, written back, began a triangle again, whose corners
  // were then the real facet's 'facet normal' and 'outer loop' lines (a NaN).
  const std::string path = findingPath("stl_fuzzer", "outer_in_solid_name.stl");
  const std::string message = inputErrorOf([&] { arap::readMesh(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("line 1: the solid's name holds the word 'outer'"), std::string::npos) << message;
}

TEST(ReadMeshStl, DropsDegenerateFacetsWithAWarningAndWritesBackWhatItRead) {
  // stl_fuzzer: a binary cube with 8 of its 12 facets made degenerate; OpenMesh dropped them silently and kept their
  // points as vertices no face used, which an STL written back cannot hold. (Its coordinates that were not 0 but
  // below 2^-100, which the reader now refuses, are written as 0 here; the same 8 facets drop.)
  const std::string path = findingPath("stl_fuzzer", "degenerate_facets.stl");
  const arap::LoadedMesh loaded = arap::readMesh(path);
  ASSERT_FALSE(loaded.warnings.empty());
  EXPECT_NE(loaded.warnings[0].find("8 of the 12 facets were dropped"), std::string::npos) << loaded.warnings[0];
  for (const auto& warning : loaded.warnings) EXPECT_EQ(warning.find("not used by any face"), std::string::npos);
  const arap::test::TemporaryFolder folder;
  arap::writeMesh(folder.path() / "copy.stl", loaded.mesh);
  const arap::LoadedMesh again = arap::readMesh(folder.path() / "copy.stl");
  EXPECT_EQ(again.mesh.cornerVertices, loaded.mesh.cornerVertices);
  EXPECT_EQ(again.mesh.positions, loaded.mesh.positions);
}

TEST(ReadMeshStl, RefusesACoordinateTooCloseToZeroForOpenMeshToMergeItsPointsConsistently) {
  // stl_fuzzer: a binary cube with junk in its facets; one corner (1.2e-38, 5.8e-39, 1) stayed apart from (0, 0, 1)
  // when read, but merged with it (OpenMesh merges points closer than FLT_MIN, in an order-dependent way) once the
  // file was written back without the facets OpenMesh had dropped, so the copy read as one triangle fewer.
  const std::string path = findingPath("stl_fuzzer", "tiny_coordinates.stl");
  const std::string message = inputErrorOf([&] { arap::readMesh(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find(": triangle 1, corner 2: the coordinate 1.18e-38 is not 0 but smaller than 7.9e-31"),
            std::string::npos)
      << message;
}

TEST(ReadMeshPly, RefusesAFloatPropertyBeyondTheRangeOfFloat) {
  // ply_fuzzer: "property float x" with the value 2.2e68, read as a double, was written back as float's inf, which
  // the reader then refused: what is read must be writable in its own type.
  const std::string path = findingPath("ply_fuzzer", "float_out_of_range.ply");
  const std::string message = inputErrorOf([&] { arap::readMesh(path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("line 17: vertex 7 has"), std::string::npos) << message;
  EXPECT_NE(message.find("beyond the range of its type, float"), std::string::npos) << message;
}

}  // namespace
