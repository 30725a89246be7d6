#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "arap/errors.h"
#include "arap/volume_mesh.h"
#include "mesh_io_expectations.h"
#include "test_support.h"

namespace arap {
namespace {

using test::expectMentions;
using test::expectSentence;
using test::TemporaryFolder;

// A unit cube split into six tetrahedra around its diagonal from vertex 0 to vertex 7 (vertex x + 2y + 4z), each
// positively oriented, and its 12 boundary triangles.
const Tetrahedra& cubeTetrahedra() {
  static const Tetrahedra tetrahedra = [] {
    Tetrahedra t(6, 4);
    t << 0, 1, 3, 7, 0, 1, 7, 5, 0, 2, 7, 3, 0, 2, 6, 7, 0, 4, 5, 7, 0, 4, 7, 6;
    return t;
  }();
  return tetrahedra;
}

Positions cubePositions() {
  Positions p(8, 3);
  for (int v = 0; v < 8; ++v) p.row(v) << (v & 1), ((v >> 1) & 1), ((v >> 2) & 1);
  return p;
}

// Lines 6-13 are the vertices; a `#` comment, references, boundary triangles, an edge and corners around them.
const char* const kMeditCube = R"(# A unit cube split into six tetrahedra around its diagonal.
MeshVersionFormatted 2
Dimension 3
Vertices
8
0 0 0 1
1 0 0 1
0 1 0 1
1 1 0 1
0 0 1 2
1 0 1 2
0 1 1 2
1 1 1 2
Tetrahedra
6
1 2 4 8 10
1 2 8 6 10
1 3 8 4 10
1 3 7 8 20
1 5 6 8 20
1 5 8 7 20
Triangles
12
2 4 8 3
1 4 2 3
2 8 6 3
1 2 6 3
3 8 4 3
1 3 4 3
3 7 8 3
1 7 3 3
5 6 8 3
1 6 5 3
5 8 7 3
1 5 7 3
Edges
1
1 2 5
Corners
2
1 8
End
)";

// Nodes tagged 10, 20 … 80 on lines 11-18; a point, a line and a triangle beside the tetrahedra, physical groups
// and node data.
const char* const kGmsh2Cube = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
2
2 1 "skin # outside"
3 2 "solid"
$EndPhysicalNames
$Nodes
8
10 0 0 0
20 1 0 0
30 0 1 0
40 1 1 0
50 0 0 1
60 1 0 1
70 0 1 1
80 1 1 1
$EndNodes
$Elements
9
1 15 2 0 1 10
2 1 2 0 1 10 20
3 2 2 1 1 20 40 80
4 4 2 2 1 10 20 40 80
5 4 2 2 1 10 20 80 60
6 4 2 2 1 10 30 80 40
7 4 2 2 1 10 30 70 80
8 4 2 2 1 10 50 60 80
9 4 2 2 1 10 50 80 70
$EndElements
$NodeData
1
"temperature"
1
0.0
3
0
1
2
10 1.5
80 2.5
$EndNodeData
)";

// Two node blocks with sparse tags, the first parametric on a surface (x y z u v); coordinates on lines 17-20 and
// 26-29; the volume entity 5 is in physical group 7.
const char* const kGmsh4Cube = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
1
3 7 "solid"
$EndPhysicalNames
$Entities
0 0 1 1
1 0 0 0 1 1 0 0 0
5 0 0 0 1 1 1 1 7 1 1
$EndEntities
$Nodes
2 8 3 100
2 1 1 4
3
4
100
8
0 0 0 0 0
1 0 0 1 0
0 1 0 0 1
1 1 0 1 1
3 5 0 4
11
12
13
14
0 0 1
1 0 1
0 1 1
1 1 1
$EndNodes
$Elements
2 8 1 8
2 1 2 2
1 3 4 8
2 3 8 100
3 5 4 6
3 3 4 8 14
4 3 4 14 12
5 3 100 14 8
6 3 100 13 14
7 3 11 12 14
8 3 11 14 13
$EndElements
$Comments
written by hand # for the tests
$EndComments
)";

// Numbered from 0, one attribute and a boundary marker per point (lines 2-9), a region attribute per tetrahedron.
const char* const kTetGenNode = R"(8 3 1 1
0 0 0 0 0.5 1
1 1 0 0 0.5 1
2 0 1 0 0.5 1
3 1 1 0 0.5 1
4 0 0 1 0.5 2
5 1 0 1 0.5 2
6 0 1 1 0.5 2
7 1 1 1 0.5 2
# written by hand
)";
const char* const kTetGenEle = R"(6 4 1
0 0 1 3 7 1
1 0 1 7 5 1
2 0 2 7 3 1
3 0 2 6 7 2
4 0 4 5 7 2
5 0 4 7 6 2
)";
const char* const kTetGenFace = R"(2 1
0 1 3 7 1
1 0 3 1 1
)";

std::filesystem::path writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

/// `text` with every occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

/// Six times the signed volume of tetrahedron t.
double signedVolume(const VolumeDocument& mesh, int t) {
  const auto p = [&](int k) -> Eigen::Vector3d { return mesh.positions.row(mesh.tetrahedra(t, k)).transpose(); };
  return (p(1) - p(0)).cross(p(2) - p(0)).dot(p(3) - p(0));
}

void expectPositivelyOriented(const VolumeDocument& mesh) {
  for (int t = 0; t < mesh.tetrahedronCount(); ++t) EXPECT_GT(signedVolume(mesh, t), 0) << "tetrahedron " << t;
}

/// Positions no decimal shortcut writes back exactly unless it writes every digit it needs.
Positions moved(const Positions& positions) {
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Positions result = (positions * turn.transpose()) / 3.0;
  result.array() += 0.1;
  return result;
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> wordsOf(const std::string& line) {
  std::istringstream stream(line);
  std::vector<std::string> words;
  for (std::string word; stream >> word;) words.push_back(word);
  return words;
}

/// Expects `written` to be `original` line for line, except on `coordinateLines` (1-based), whose words may differ
/// only at [first, first + 3): the x, y and z of a vertex.
void expectSameOutsideCoordinates(const std::string& original, const std::string& written,
                                  const std::set<int>& coordinateLines, std::size_t first) {
  const auto before = linesOf(original), after = linesOf(written);
  ASSERT_EQ(before.size(), after.size());
  for (std::size_t k = 0; k < before.size(); ++k) {
    const int line = static_cast<int>(k) + 1;
    if (!coordinateLines.count(line)) {
      EXPECT_EQ(before[k], after[k]) << "line " << line;
      continue;
    }
    auto a = wordsOf(before[k]), b = wordsOf(after[k]);
    ASSERT_EQ(a.size(), b.size()) << "line " << line;
    EXPECT_NE(a, b) << "line " << line << " should hold moved coordinates";
    for (std::size_t j = 0; j < a.size(); ++j) {
      if (j < first || j >= first + 3) {
        EXPECT_EQ(a[j], b[j]) << "line " << line << ", word " << j;
      }
    }
  }
}

std::set<int> lineRange(int first, int last) {
  std::set<int> lines;
  for (int line = first; line <= last; ++line) lines.insert(line);
  return lines;
}

/// The InputError message of reading `path`, which must name `name` and every one of `parts`.
void expectRefused(const std::filesystem::path& path, std::initializer_list<std::string> parts) {
  SCOPED_TRACE(path.filename().string());
  const std::string message = test::inputErrorOf([&] { readVolumeMesh(path); });
  expectMentions(message, {path.filename().string()});
  expectMentions(message, parts);
  expectSentence(message);
}

/// Reads what `write` wrote at `path` back, expecting the same positions, bit for bit, and the same tetrahedra.
LoadedVolume expectReadsBack(const std::filesystem::path& path, const Positions& positions,
                             const Tetrahedra& tetrahedra) {
  LoadedVolume again = readVolumeMesh(path);
  EXPECT_EQ(again.mesh.positions, positions);
  EXPECT_EQ(again.mesh.tetrahedra, tetrahedra);
  return again;
}

// --- MEDIT -------------------------------------------------------------------------------------------------------

TEST(ReadVolumeMedit, ReadsTheCubesPositionsTetrahedraAndReferences) {
  const TemporaryFolder folder;
  const LoadedVolume loaded = readVolumeMesh(writeText(folder.path() / "cube.mesh", kMeditCube));
  EXPECT_EQ(loaded.mesh.format, VolumeFormat::Medit);
  EXPECT_EQ(loaded.mesh.positions, cubePositions());
  EXPECT_EQ(loaded.mesh.tetrahedra, cubeTetrahedra());
  expectPositivelyOriented(loaded.mesh);
  EXPECT_EQ(loaded.mesh.vertexLabels, (std::vector<int>{1, 1, 1, 1, 2, 2, 2, 2}));
  EXPECT_EQ(loaded.mesh.tetrahedronLabels, (std::vector<int>{10, 10, 10, 20, 20, 20}));
  EXPECT_TRUE(loaded.warnings.empty());
  EXPECT_TRUE(loaded.notices.empty());
}

TEST(ReadVolumeMedit, ReadsASingleTetrahedronWithoutEndOrReferencesOtherThanZero) {
  const TemporaryFolder folder;
  const auto path = writeText(folder.path() / "one.mesh",
                              "MeshVersionFormatted 1\nDimension\n3\nVertices 4\n0 0 0 0 1 0 0 0 0 1 0 0 0 0 1 0\n"
                              "Tetrahedra 1\n1 2 3 4 0\n");
  const LoadedVolume loaded = readVolumeMesh(path);
  EXPECT_EQ(loaded.mesh.tetrahedra, (Tetrahedra(1, 4) << 0, 1, 2, 3).finished());
  EXPECT_TRUE(loaded.mesh.vertexLabels.empty());
  EXPECT_TRUE(loaded.mesh.tetrahedronLabels.empty());
}

TEST(WriteVolumeMedit, WritesTheSameFileBackWithOnlyTheCoordinatesChanged) {
  const TemporaryFolder folder;
  const LoadedVolume loaded = readVolumeMesh(writeText(folder.path() / "cube.mesh", kMeditCube));
  // Unchanged, the file comes back byte for byte (its coordinates were already the shortest digits).
  EXPECT_TRUE(writeVolumeMesh(folder.path() / "same.mesh", loaded.mesh).empty());
  EXPECT_EQ(readText(folder.path() / "same.mesh"), kMeditCube);

  const Positions positions = moved(loaded.mesh.positions);
  const auto out = folder.path() / "moved.mesh";
  EXPECT_TRUE(writeVolumeMesh(out, loaded.mesh.withPositions(positions)).empty());
  const LoadedVolume again = expectReadsBack(out, positions, cubeTetrahedra());
  EXPECT_EQ(again.mesh.tetrahedronLabels, loaded.mesh.tetrahedronLabels);
  expectSameOutsideCoordinates(kMeditCube, readText(out), lineRange(6, 13), 0);
}

TEST(ReadVolumeMedit, TurnsANegativelyOrientedFileAroundAndWritesItBackAsItWas) {
  const TemporaryFolder folder;
  // Corners 3 and 4 of every tetrahedron swapped: each is negatively oriented.
  std::string text = kMeditCube;
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{{"1 2 4 8 10", "1 2 8 4 10"},
                                                                                 {"1 2 8 6 10", "1 2 6 8 10"},
                                                                                 {"1 3 8 4 10", "1 3 4 8 10"},
                                                                                 {"1 3 7 8 20", "1 3 8 7 20"},
                                                                                 {"1 5 6 8 20", "1 5 8 6 20"},
                                                                                 {"1 5 8 7 20", "1 5 7 8 20"}}) {
    text = replaced(text, from, to);
  }
  const LoadedVolume loaded = readVolumeMesh(writeText(folder.path() / "negative.mesh", text));
  expectPositivelyOriented(loaded.mesh);
  ASSERT_EQ(loaded.notices.size(), 1u);
  expectMentions(loaded.notices[0], {"negative.mesh", "negatively oriented"});
  writeVolumeMesh(folder.path() / "same.mesh", loaded.mesh);
  EXPECT_EQ(readText(folder.path() / "same.mesh"), text);
  // A new MEDIT file (the tetrahedra changed order) keeps the file's convention too.
  VolumeDocument reordered = loaded.mesh;
  reordered.tetrahedra = loaded.mesh.tetrahedra.colwise().reverse();
  reordered.tetrahedronLabels.assign(6, 0);
  writeVolumeMesh(folder.path() / "reordered.mesh", reordered);
  const LoadedVolume again = readVolumeMesh(folder.path() / "reordered.mesh");
  EXPECT_EQ(again.mesh.tetrahedra, reordered.tetrahedra);
  EXPECT_EQ(again.notices.size(), 1u);
}

TEST(ReadVolumeMedit, WarnsOnceAboutVerticesNoTetrahedronUses) {
  const TemporaryFolder folder;
  const auto path = writeText(folder.path() / "spare.mesh",
                              "MeshVersionFormatted 2\nDimension 3\nVertices\n6\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
                              "5 5 5 0\n6 6 6 0\nTetrahedra\n1\n1 2 3 4 0\nEnd\n");
  const LoadedVolume loaded = readVolumeMesh(path);
  ASSERT_EQ(loaded.warnings.size(), 1u);
  expectMentions(loaded.warnings[0], {"spare.mesh", "2 vertices are used by no tetrahedron"});
  expectSentence(loaded.warnings[0]);
}

/// kMeditCube with its tetrahedra section replaced by `tetrahedra` (a count line and records).
std::string meditCubeWith(const std::string& tetrahedra) {
  std::string text = kMeditCube;
  const auto begin = text.find("Tetrahedra\n"), end = text.find("Triangles\n");
  return text.replace(begin, end - begin, "Tetrahedra\n" + tetrahedra);
}

TEST(ReadVolumeMedit, RefusesBrokenFilesNamingTheFileTheLineAndTheProblem) {
  const TemporaryFolder folder;
  const auto file = [&](const std::string& name, const std::string& text) {
    return writeText(folder.path() / name, text);
  };
  const std::string head = "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n";
  expectRefused(file("binary.mesh", std::string("\x01\0\0\0\x02\0\0\0", 8)), {"binary", ".meshb"});
  expectRefused(file("not_medit.mesh", "OFF\n"), {"line 1:", "MeshVersionFormatted"});
  expectRefused(file("version.mesh", "MeshVersionFormatted 3\nDimension 3\n"), {"line 1:", "version", "'3'"});
  expectRefused(file("flat.mesh", "MeshVersionFormatted 2\nDimension 2\nVertices\n0\n"),
                {"line 2:", "dimension is '2'", "Dimension 3"});
  expectRefused(file("hexahedra.mesh", head + "Hexahedra\n1\n1 2 3 4 1 2 3 4 0\nEnd\n"),
                {"line 9:", "Hexahedra", "tetrahedra only"});
  expectRefused(file("prisms.mesh", head + "Prisms\n0\nEnd\n"), {"line 9:", "Prisms"});
  expectRefused(file("surface.mesh", head + "Triangles\n1\n1 2 3 0\nEnd\n"), {"no Tetrahedra section"});
  expectRefused(file("truncated.mesh", head + "Tetrahedra\n2\n1 2 3 4 0\n"),
                {"line 11:", "Tetrahedra section (line 9) declares 2 records", "ends after 1"});
  expectRefused(file("too_few.mesh",
                     "MeshVersionFormatted 2\nDimension 3\nVertices\n3\n0 0 0 0\n1 0 0 0\n0 1 0 "
                     "0\n0 0 1 0\nTetrahedra\n1\n1 2 3 4 0\nEnd\n"),
                {"line 8:", "a section keyword was expected", "more records than its count"});
  expectRefused(file("too_many.mesh", head + "Tetrahedra\n2\n1 2 3 4 0\nEnd\n"),
                {"line 12:", "declares 2 records", "holds 'End'"});
  expectRefused(file("negative_count.mesh", head + "Tetrahedra\n-1\n"), {"line 10:", "count", "'-1'"});
  expectRefused(file("range.mesh", head + "Tetrahedra\n1\n1 2 3 5 0\nEnd\n"),
                {"line 11:", "tetrahedron 1 refers to vertex 5", "4 vertices"});
  expectRefused(file("nan.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 nan 0 0\n"),
                {"line 5:", "'nan'"});
  expectRefused(file("twice.mesh", head + "Tetrahedra\n1\n1 2 3 3 0\nEnd\n"),
                {"line 11:", "tetrahedron 1 uses vertex 3 more than once"});
  expectRefused(file("coplanar.mesh",
                     "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n1 1 0 0\n"
                     "Tetrahedra\n1\n1 2 3 4 0\nEnd\n"),
                {"line 11:", "tetrahedron 1 (vertices 1, 2, 3 and 4) has zero volume"});
  expectRefused(file("mixed.mesh", meditCubeWith("6\n1 2 4 8 0\n1 2 8 6 0\n1 3 4 8 0\n1 3 7 8 0\n1 5 6 8 0\n"
                                                 "1 5 8 7 0\n")),
                {"line 18:", "tetrahedron 3 is negatively oriented", "from tetrahedron 1 (line 16) on"});
  expectRefused(file("duplicate.mesh", meditCubeWith("3\n1 2 4 8 0\n1 2 8 6 0\n4 8 1 2 0\n")),
                {"line 18:", "tetrahedron 3 has the same corners as tetrahedron 1 (line 16)"});
  // Three tetrahedra on the face (1, 2, 8): 1 and 2 from opposite sides, then a third.
  expectRefused(file("three.mesh", meditCubeWith("3\n1 2 4 8 0\n1 2 8 6 0\n1 8 2 3 0\n")),
                {"line 18:", "the face with vertices 1, 2 and 8 belongs to tetrahedron 1 (line 16), tetrahedron 2",
                 "at most two tetrahedra"});
  // Tetrahedra 1 and 2 both above the face (1, 2, 8).
  expectRefused(
      file("overlap.mesh", meditCubeWith("2\n1 2 4 8 0\n1 8 2 3 0\n")),
      {"line 17:", "tetrahedron 2 lies on the same side of its face with vertices 1, 2 and 8 as tetrahedron 1",
       "overlap"});
  expectRefused(file("empty_tetrahedra.mesh", head + "Tetrahedra\n0\nEnd\n"), {"no tetrahedra"});
}

TEST(ReadVolumeMedit, RefusesAHugeCountInATinyFileWithoutReservingForIt) {
  const TemporaryFolder folder;
  const auto path =
      writeText(folder.path() / "huge.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n2000000000\n0 0 0 0\n");
  expectRefused(path, {"line 5:", "declares 2000000000 records", "ends after 1"});
}

// --- gmsh --------------------------------------------------------------------------------------------------------

TEST(ReadVolumeGmsh, ReadsVersion2WithSparseTagsAndPhysicalGroups) {
  const TemporaryFolder folder;
  const LoadedVolume loaded = readVolumeMesh(writeText(folder.path() / "cube.msh", kGmsh2Cube));
  EXPECT_EQ(loaded.mesh.format, VolumeFormat::Gmsh);
  EXPECT_EQ(loaded.mesh.positions, cubePositions());
  EXPECT_EQ(loaded.mesh.tetrahedra, cubeTetrahedra());
  EXPECT_EQ(loaded.mesh.tetrahedronLabels, std::vector<int>(6, 2));
  EXPECT_TRUE(loaded.mesh.vertexLabels.empty());
  EXPECT_TRUE(loaded.warnings.empty());
}

TEST(ReadVolumeGmsh, ReadsVersion4WithEntityBlocksAndParametricNodes) {
  const TemporaryFolder folder;
  const LoadedVolume loaded = readVolumeMesh(writeText(folder.path() / "cube.msh", kGmsh4Cube));
  EXPECT_EQ(loaded.mesh.positions, cubePositions());
  EXPECT_EQ(loaded.mesh.tetrahedra, cubeTetrahedra());
  EXPECT_EQ(loaded.mesh.tetrahedronLabels, std::vector<int>(6, 7));
  EXPECT_TRUE(loaded.warnings.empty());
}

TEST(WriteVolumeGmsh, WritesBothVersionsBackWithOnlyTheCoordinatesChanged) {
  for (const auto& [text, lines, first] :
       {std::tuple<std::string, std::set<int>, std::size_t>{kGmsh2Cube, lineRange(11, 18), 1},
        std::tuple<std::string, std::set<int>, std::size_t>{kGmsh4Cube,
                                                            [] {
                                                              auto both = lineRange(20, 23);
                                                              for (int l : lineRange(29, 32)) both.insert(l);
                                                              return both;
                                                            }(),
                                                            0}}) {
    SCOPED_TRACE(text.substr(0, 30));
    const TemporaryFolder folder;
    const LoadedVolume loaded = readVolumeMesh(writeText(folder.path() / "cube.msh", text));
    EXPECT_TRUE(writeVolumeMesh(folder.path() / "same.msh", loaded.mesh).empty());
    EXPECT_EQ(readText(folder.path() / "same.msh"), text);
    const Positions positions = moved(loaded.mesh.positions);
    const auto out = folder.path() / "moved.msh";
    EXPECT_TRUE(writeVolumeMesh(out, loaded.mesh.withPositions(positions)).empty());
    const LoadedVolume again = expectReadsBack(out, positions, cubeTetrahedra());
    EXPECT_EQ(again.mesh.tetrahedronLabels, loaded.mesh.tetrahedronLabels);
    expectSameOutsideCoordinates(text, readText(out), lines, first);
  }
}

TEST(ReadVolumeGmsh, RefusesBrokenFilesNamingTheFileTheLineAndTheProblem) {
  const TemporaryFolder folder;
  const auto file = [&](const std::string& name, const std::string& text) {
    return writeText(folder.path() / name, text);
  };
  const std::string nodes =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n";
  expectRefused(file("binary.msh", "$MeshFormat\n4.1 1 8\n\x01\0\0\0\n$EndMeshFormat\n"),
                {"line 2:", "binary gmsh file", "ASCII"});
  expectRefused(file("v40.msh", "$MeshFormat\n4 0 8\n$EndMeshFormat\n"), {"line 2:", "MSH version '4'", "4.1 or 2.2"});
  expectRefused(file("v3.msh", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n"), {"line 2:", "MSH version '3.0'"});
  expectRefused(file("not_gmsh.msh", "solid\n"), {"line 1:", "$MeshFormat"});
  expectRefused(file("p2.msh", nodes + "$Elements\n1\n1 11 0 1 2 3 4 1 2 3 4 1 2\n$EndElements\n"),
                {"line 13:", "element 1 is a 10-node second-order tetrahedron (type 11)", "only 4-node tetrahedra"});
  expectRefused(file("hex.msh", nodes + "$Elements\n1\n1 5 0 1 2 3 4 1 2 3 4\n$EndElements\n"),
                {"line 13:", "8-node hexahedron (type 5)"});
  expectRefused(file("quad.msh", nodes + "$Elements\n1\n1 3 0 1 2 3 4\n$EndElements\n"),
                {"line 13:", "4-node quadrangle (type 3)"});
  expectRefused(file("prism.msh", nodes + "$Elements\n1\n1 6 0 1 2 3 4 1 2\n$EndElements\n"), {"6-node prism"});
  expectRefused(file("pyramid.msh", nodes + "$Elements\n1\n1 7 0 1 2 3 4 1\n$EndElements\n"), {"5-node pyramid"});
  expectRefused(file("missing_node.msh", nodes + "$Elements\n1\n1 4 0 1 2 3 9\n$EndElements\n"),
                {"line 13:", "element 1 refers to node '9'", "does not define"});
  expectRefused(file("short_nodes.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n5\n1 0 0 0\n$EndNodes\n"),
                {"line 7:", "a node (its tag, x, y and z) should be 4 values"});
  expectRefused(file("no_end.msh", nodes + "$Elements\n1\n1 4 0 1 2 3 4\n"),
                {"line 13:", "ends inside the $Elements section (line 11)"});
  expectRefused(file("extra.msh", nodes + "$Elements\n1\n1 4 0 1 2 3 4\n1 4 0 1 2 4 3\n$EndElements\n"),
                {"line 14:", "should end with $EndElements here", "count does not match"});
  expectRefused(file("no_elements.msh", nodes), {"no $Elements section"});
  expectRefused(file("duplicate_node.msh",
                     "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n1 1 0 0\n"
                     "$EndNodes\n"),
                {"line 7:", "node 1 is defined a second time"});
  expectRefused(file("only_triangles.msh", nodes + "$Elements\n1\n1 2 0 1 2 3\n$EndElements\n"), {"no tetrahedra"});
  expectRefused(file("flat.msh",
                     "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n"
                     "4 1 1 0\n$EndNodes\n$Elements\n1\n7 4 0 1 2 3 4\n$EndElements\n"),
                {"line 13:", "element 7 (vertices 1, 2, 3 and 4) has zero volume"});
  std::string v4 = kGmsh4Cube;
  expectRefused(file("v4_block.msh", replaced(v4, "2 8 3 100", "2 7 3 100")),
                {"line 24:", "hold more nodes than the 7"});
}

// --- TetGen ------------------------------------------------------------------------------------------------------

TEST(ReadVolumeTetGen, ReadsTheNodeAndEleFilesByEitherName) {
  const TemporaryFolder folder;
  writeText(folder.path() / "cube.node", kTetGenNode);
  writeText(folder.path() / "cube.ele", kTetGenEle);
  for (const std::string name : {"cube.node", "cube.ele"}) {
    SCOPED_TRACE(name);
    const LoadedVolume loaded = readVolumeMesh(folder.path() / name);
    EXPECT_EQ(loaded.mesh.format, VolumeFormat::TetGen);
    EXPECT_EQ(loaded.mesh.positions, cubePositions());
    EXPECT_EQ(loaded.mesh.tetrahedra, cubeTetrahedra());
    EXPECT_EQ(loaded.mesh.vertexLabels, (std::vector<int>{1, 1, 1, 1, 2, 2, 2, 2}));
    EXPECT_EQ(loaded.mesh.tetrahedronLabels, (std::vector<int>{1, 1, 1, 2, 2, 2}));
  }
}

TEST(ReadVolumeTetGen, TakesTheIndexBaseFromTheFirstPoint) {
  const TemporaryFolder folder;
  writeText(folder.path() / "one.node", "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n");
  writeText(folder.path() / "one.ele", "1 4 0\n1 1 2 3 4\n");
  const LoadedVolume loaded = readVolumeMesh(folder.path() / "one.ele");
  EXPECT_EQ(loaded.mesh.tetrahedra, (Tetrahedra(1, 4) << 0, 1, 2, 3).finished());
}

TEST(WriteVolumeTetGen, WritesTheNodeEleAndFaceFilesBackWithOnlyTheCoordinatesChanged) {
  const TemporaryFolder folder;
  writeText(folder.path() / "cube.node", kTetGenNode);
  writeText(folder.path() / "cube.ele", kTetGenEle);
  writeText(folder.path() / "cube.face", kTetGenFace);
  const LoadedVolume loaded = readVolumeMesh(folder.path() / "cube.node");
  EXPECT_TRUE(writeVolumeMesh(folder.path() / "same.ele", loaded.mesh).empty());
  EXPECT_EQ(readText(folder.path() / "same.node"), kTetGenNode);
  EXPECT_EQ(readText(folder.path() / "same.ele"), kTetGenEle);
  EXPECT_EQ(readText(folder.path() / "same.face"), kTetGenFace);

  const Positions positions = moved(loaded.mesh.positions);
  EXPECT_TRUE(writeVolumeMesh(folder.path() / "moved.node", loaded.mesh.withPositions(positions)).empty());
  expectReadsBack(folder.path() / "moved.ele", positions, cubeTetrahedra());
  expectSameOutsideCoordinates(kTetGenNode, readText(folder.path() / "moved.node"), lineRange(2, 9), 1);
  EXPECT_EQ(readText(folder.path() / "moved.ele"), kTetGenEle);
}

TEST(WriteVolumeTetGen, RemovesTheNodeFileItCreatedWhenTheEleFileFails) {
  const TemporaryFolder folder;
  writeText(folder.path() / "cube.node", kTetGenNode);
  writeText(folder.path() / "cube.ele", kTetGenEle);
  const LoadedVolume loaded = readVolumeMesh(folder.path() / "cube.node");
  std::filesystem::create_directories(folder.path() / "out.ele");  // A folder in the way of the .ele.
  EXPECT_THROW(writeVolumeMesh(folder.path() / "out.node", loaded.mesh), OutputError);
  EXPECT_FALSE(std::filesystem::exists(folder.path() / "out.node"));
}

TEST(ReadVolumeTetGen, RefusesBrokenFilesNamingTheFileTheLineAndTheProblem) {
  const TemporaryFolder folder;
  const auto pair = [&](const std::string& stem, const std::string& node, const std::string& ele) {
    writeText(folder.path() / (stem + ".node"), node);
    return writeText(folder.path() / (stem + ".ele"), ele);
  };
  const std::string node = "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n";
  writeText(folder.path() / "alone.node", node);
  expectRefused(folder.path() / "alone.node", {"alone.ele is missing"});
  expectRefused(pair("p2", node, "1 10 0\n0 0 1 2 3 0 1 2 3 0 1\n"),
                {"line 1:", "10 nodes (second order)", "4-node tetrahedra only"});
  expectRefused(pair("flat", "4 2 0 0\n0 0 0\n1 1 0\n2 0 1\n3 1 1\n", "1 4 0\n0 0 1 2 3\n").replace_extension(".node"),
                {"flat.node", "line 1:", "dimension 2"});
  expectRefused(
      pair("gap", "4 3 0 0\n0 0 0 0\n1 1 0 0\n3 0 1 0\n4 0 0 1\n", "1 4 0\n0 0 1 2 3\n").replace_extension(".node"),
      {"gap.node", "line 4:", "point 2 was expected", "numbered 3"});
  expectRefused(
      pair("base", "4 3 0 0\n2 0 0 0\n3 1 0 0\n4 0 1 0\n5 0 0 1\n", "1 4 0\n0 0 1 2 3\n").replace_extension(".node"),
      {"line 2:", "numbered 2", "from 0 or 1"});
  expectRefused(pair("range", node, "1 4 0\n0 0 1 2 4\n"),
                {"range.ele", "line 2:", "tetrahedron 0 refers to point '4'", "points 0 to 3"});
  expectRefused(pair("short", node, "2 4 0\n0 0 1 2 3\n"), {"short.ele", "declares 2 tetrahedra", "ends after 1"});
  expectRefused(
      pair("values", "4 3 0 1\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n", "1 4 0\n0 0 1 2 3\n").replace_extension(".node"),
      {"values.node", "line 2:", "should be 5 values"});
  expectRefused(pair("twice", node, "1 4 0\n0 0 1 1 3\n"), {"twice.ele", "line 2:", "tetrahedron 0 uses vertex 1"});
}

// --- conversions ---------------------------------------------------------------------------------------------------

TEST(WriteVolumeMesh, ConvertsBetweenTheThreeFormatsKeepingTetrahedraAndLabels) {
  const TemporaryFolder folder;
  const LoadedVolume medit = readVolumeMesh(writeText(folder.path() / "cube.mesh", kMeditCube));
  const Positions positions = moved(medit.mesh.positions);
  const VolumeDocument document = medit.mesh.withPositions(positions);

  const auto msh = folder.path() / "cube.msh";
  const auto gmshWarnings = writeVolumeMesh(msh, document);
  ASSERT_EQ(gmshWarnings.size(), 1u);
  expectMentions(gmshWarnings[0], {"cube.msh",
                                   "the .msh output drops 12 triangles, 1 edge, the Corners section and 8 "
                                   "vertex labels that the .mesh input holds"});
  expectSentence(gmshWarnings[0]);
  const LoadedVolume gmsh = expectReadsBack(msh, positions, cubeTetrahedra());
  EXPECT_EQ(gmsh.mesh.tetrahedronLabels, medit.mesh.tetrahedronLabels);

  // TetGen holds the vertex labels as boundary markers; from gmsh there are none.
  const auto node = folder.path() / "cube.node";
  ASSERT_EQ(writeVolumeMesh(node, document).size(), 1u);
  const LoadedVolume tetgen = expectReadsBack(folder.path() / "cube.ele", positions, cubeTetrahedra());
  EXPECT_EQ(tetgen.mesh.vertexLabels, medit.mesh.vertexLabels);
  EXPECT_EQ(tetgen.mesh.tetrahedronLabels, medit.mesh.tetrahedronLabels);

  const auto back = folder.path() / "back.mesh";
  EXPECT_TRUE(writeVolumeMesh(back, tetgen.mesh).empty());
  const LoadedVolume again = expectReadsBack(back, positions, cubeTetrahedra());
  EXPECT_EQ(again.mesh.vertexLabels, medit.mesh.vertexLabels);
  EXPECT_EQ(again.mesh.tetrahedronLabels, medit.mesh.tetrahedronLabels);

  // From gmsh v4: its physical names, triangles and comments are what MEDIT cannot hold.
  const LoadedVolume gmsh4 = readVolumeMesh(writeText(folder.path() / "four.msh", kGmsh4Cube));
  const auto warnings = writeVolumeMesh(folder.path() / "four.mesh", gmsh4.mesh);
  ASSERT_EQ(warnings.size(), 1u);
  expectMentions(warnings[0], {"1 physical name", "the $Comments section", "2 triangles"});
}

TEST(WriteVolumeMesh, WritesADocumentBuiltInMemory) {
  const TemporaryFolder folder;
  VolumeDocument document;
  document.positions = cubePositions();
  document.tetrahedra = cubeTetrahedra();
  for (const std::string name : {"a.mesh", "a.msh", "a.node"}) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(writeVolumeMesh(folder.path() / name, document).empty());
    const LoadedVolume loaded = expectReadsBack(folder.path() / name, document.positions, document.tetrahedra);
    EXPECT_TRUE(loaded.mesh.vertexLabels.empty());
    EXPECT_TRUE(loaded.mesh.tetrahedronLabels.empty());
  }
}

TEST(WriteVolumeMesh, RefusesUnknownExtensionsAndMissingFolders) {
  const TemporaryFolder folder;
  EXPECT_THROW(checkVolumeOutputPath(folder.path() / "out.off"), OutputError);
  EXPECT_THROW(checkVolumeOutputPath(folder.path() / "missing" / "out.mesh"), OutputError);
  EXPECT_NO_THROW(checkVolumeOutputPath(folder.path() / "out.MESH"));
  VolumeDocument document;
  document.positions = cubePositions();
  document.tetrahedra = cubeTetrahedra();
  EXPECT_THROW(writeVolumeMesh(folder.path() / "out.obj", document), OutputError);
  document.tetrahedra(0, 0) = 8;
  EXPECT_THROW(writeVolumeMesh(folder.path() / "out.mesh", document), OutputError);
  EXPECT_FALSE(std::filesystem::exists(folder.path() / "out.mesh"));
}

TEST(VolumeMeshPath, RecognizesTheVolumeExtensionsInAnyCase) {
  for (const char* path : {"a.mesh", "b.MSH", "c.node", "d.Ele"}) EXPECT_TRUE(isVolumeMeshPath(path)) << path;
  for (const char* path : {"a.off", "b.meshb", "c", "d.face"}) EXPECT_FALSE(isVolumeMeshPath(path)) << path;
  EXPECT_EQ(volumeFormatExtension(VolumeFormat::Gmsh), ".msh");
}

TEST(ReadVolumeMesh, RefusesMissingFilesAndOtherExtensions) {
  const TemporaryFolder folder;
  expectRefused(folder.path() / "absent.mesh", {"does not exist"});
  expectRefused(writeText(folder.path() / "cube.off", "OFF\n"), {"not a volume mesh format"});
}

// --- boundary triangles ------------------------------------------------------------------------------------------

/// Expects `boundary` to be a closed surface of outward triangles around the centroid of `positions`: every edge
/// used once in each direction, every normal pointing away from the centroid.
void expectClosedOutwardSurface(const Positions& positions, const Triangles& boundary) {
  std::map<std::pair<int, int>, int> directed;
  for (Eigen::Index f = 0; f < boundary.rows(); ++f) {
    for (int k = 0; k < 3; ++k) ++directed[{boundary(f, k), boundary(f, (k + 1) % 3)}];
  }
  for (const auto& [edge, uses] : directed) {
    EXPECT_EQ(uses, 1) << edge.first << "-" << edge.second;
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << edge.first << "-" << edge.second;
  }
  const Eigen::RowVector3d centroid = positions.colwise().mean();
  for (Eigen::Index f = 0; f < boundary.rows(); ++f) {
    const Eigen::RowVector3d a = positions.row(boundary(f, 0)), b = positions.row(boundary(f, 1)),
                             c = positions.row(boundary(f, 2));
    const Eigen::RowVector3d normal = (b - a).cross(c - a);
    EXPECT_GT(normal.dot((a + b + c) / 3 - centroid), 0) << "triangle " << f;
  }
}

TEST(BoundaryTriangles, OfTheSplitCubeAreItsTwelveOutwardTriangles) {
  const Triangles boundary = boundaryTriangles(cubeTetrahedra());
  ASSERT_EQ(boundary.rows(), 12);
  expectClosedOutwardSurface(cubePositions(), boundary);
  // By tetrahedron, then face: tetrahedron 0's faces opposite corners 0 and 1 are on the cube's boundary.
  EXPECT_EQ(boundary.row(0), Eigen::RowVector3i(1, 3, 7));
  EXPECT_EQ(boundary.row(1), Eigen::RowVector3i(0, 3, 1));
  // The same from a file's reading.
  const TemporaryFolder folder;
  const LoadedVolume loaded = readVolumeMesh(writeText(folder.path() / "cube.msh", kGmsh4Cube));
  EXPECT_EQ(boundaryTriangles(loaded.mesh.tetrahedra), boundary);
}

TEST(BoundaryTriangles, OfOneTetrahedronAreItsFourFaces) {
  Positions positions(4, 3);
  positions << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  const Triangles boundary = boundaryTriangles((Tetrahedra(1, 4) << 0, 1, 2, 3).finished());
  ASSERT_EQ(boundary.rows(), 4);
  expectClosedOutwardSurface(positions, boundary);
  EXPECT_EQ(boundary.row(0), Eigen::RowVector3i(1, 2, 3));
}

}  // namespace
}  // namespace arap
