#include "arap/vertex_selector.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "arap/errors.h"
#include "arap/primitive_meshes.h"
#include "test_support.h"

namespace {

using arap::test::inputErrorOf;
using Ids = std::vector<int>;

/// The flat 4 by 4 grid [0, 4]² at z = 0: vertex j·5 + i sits at (i, j, 0), and each cell is split along its
/// diagonal from (i, j) to (i + 1, j + 1), so (i, j) has the neighbours (i ± 1, j), (i, j ± 1), (i + 1, j + 1) and
/// (i − 1, j − 1). Every answer below is read off that picture.
const arap::MeshData& grid() {
  static const arap::MeshData mesh = arap::makeGrid(4, 4);
  return mesh;
}

int id(int i, int j) { return j * 5 + i; }

Ids choose(const std::string& json, const std::filesystem::path& folder = ".") {
  const auto selector = arap::VertexSelector::parse(json, "selector", folder);
  return selector.resolve(grid().positions, grid().triangles, "selector");
}

/// The ids of the grid's (i, j) with `inside(i, j)`, ascending.
template <typename Inside>
Ids gridWhere(Inside inside) {
  Ids ids;
  for (int j = 0; j <= 4; ++j) {
    for (int i = 0; i <= 4; ++i) {
      if (inside(i, j)) ids.push_back(id(i, j));
    }
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

TEST(VertexSelector, TheGridIsTheMeshTheAnswersAssume) {
  ASSERT_EQ(grid().positions.rows(), 25);
  EXPECT_EQ(grid().positions.row(id(3, 1)), Eigen::RowVector3d(3, 1, 0));
}

TEST(VertexSelector, ABoxChoosesTheVerticesInsideItFacesIncluded) {
  EXPECT_EQ(choose(R"({"box": {"min": [0.5, 0.5, -1], "max": [2.5, 1.5, 1]}})"), (Ids{id(1, 1), id(2, 1)}));
  EXPECT_EQ(choose(R"({"box": {"min": [1, 1, 0], "max": [2, 2, 0]}})"),
            (Ids{id(1, 1), id(2, 1), id(1, 2), id(2, 2)}));
}

TEST(VertexSelector, ABoundWrittenInDecimalsKeepsTheVerticesOnIt) {
  // 0.3 · 1 / 3 is 0.09999999999999999 in doubles: a box from 0.1 must still take that vertex.
  const arap::MeshData fine = arap::makeGrid(0.3, 3);
  ASSERT_LT(fine.positions(1, 0), 0.1);
  const auto box = arap::VertexSelector::parse(R"({"box": {"min": [0.1, 0, 0], "max": [0.2, 0, 0]}})", "box", ".");
  EXPECT_EQ(box.resolve(fine.positions, fine.triangles, "box"), (Ids{1, 2}));
  const auto side = arap::VertexSelector::parse(R"({"highest": 0.3333333333333333, "axis": "x"})", "side", ".");
  EXPECT_EQ(side.resolve(fine.positions, fine.triangles, "side"), (Ids{2, 3, 6, 7, 10, 11, 14, 15}));
}

TEST(VertexSelector, ASphereChoosesTheVerticesWithinItsRadius) {
  // Distance 1 is on the sphere (kept); the diagonal neighbours at sqrt(2) are outside.
  EXPECT_EQ(choose(R"({"sphere": {"center": [2, 2, 0], "radius": 1}})"),
            (Ids{id(2, 1), id(1, 2), id(2, 2), id(3, 2), id(2, 3)}));
  EXPECT_EQ(choose(R"({"sphere": {"center": [2, 2, 0.5], "radius": 0.6}})"), (Ids{id(2, 2)}));
}

TEST(VertexSelector, APlaneChoosesTheSideItsNormalPointsToThePlaneIncluded) {
  EXPECT_EQ(choose(R"({"plane": {"point": [0, 3, 0], "normal": [0, 1, 0]}})"),
            gridWhere([](int, int j) { return j >= 3; }));
  EXPECT_EQ(choose(R"({"plane": {"point": [0, 3, 0], "normal": [0, -5, 0]}})"),
            gridWhere([](int, int j) { return j <= 3; }));
  EXPECT_EQ(choose(R"({"plane": {"point": [2, 2, 0], "normal": [1, 1, 0]}})"),
            gridWhere([](int i, int j) { return i + j >= 4; }));
}

TEST(VertexSelector, LowestAndHighestTakeAFractionOfTheExtentAlongTheirAxis) {
  EXPECT_EQ(choose(R"({"lowest": 0.25})"), gridWhere([](int, int j) { return j <= 1; }));  // y by default
  EXPECT_EQ(choose(R"({"lowest": 0.2, "axis": "y"})"), gridWhere([](int, int j) { return j == 0; }));
  EXPECT_EQ(choose(R"({"highest": 0.5, "axis": "x"})"), gridWhere([](int i, int) { return i >= 2; }));
  EXPECT_EQ(choose(R"({"lowest": 1})").size(), 25u);
  // The grid is flat in z: its whole extent there is its lowest side.
  EXPECT_EQ(choose(R"({"highest": 0.01, "axis": "z"})").size(), 25u);
}

TEST(VertexSelector, RingsFollowTheEdgesFromTheVertexNearestThePoint) {
  EXPECT_EQ(choose(R"({"rings": 0, "around": [2.4, 1.9, 5]})"), (Ids{id(2, 2)}));
  EXPECT_EQ(choose(R"({"rings": 1, "around": [2, 2, 0]})"),
            (Ids{id(1, 1), id(2, 1), id(1, 2), id(2, 2), id(3, 2), id(2, 3), id(3, 3)}));
  // Two edges reach every (i, j) but the six whose offsets from (2, 2) have opposite signs and add up past 2.
  EXPECT_EQ(choose(R"({"rings": 2, "around": [2, 2, 0]})"), gridWhere([](int i, int j) {
              const int di = i - 2, dj = j - 2;
              return di * dj >= 0 || std::abs(di) + std::abs(dj) <= 2;
            }));
  EXPECT_EQ(choose(R"({"rings": 2, "around": [2, 2, 0]})").size(), 19u);
  EXPECT_EQ(choose(R"({"rings": 1000, "around": [0, 0, 0]})").size(), 25u);
  // On a tie the lowest id is the nearest.
  EXPECT_EQ(choose(R"({"rings": 0, "around": [0.5, 0, 0]})"), (Ids{id(0, 0)}));
}

TEST(VertexSelector, FractionUnitsScaleByTheBoundingBoxAndAbsoluteIsTheDefault) {
  // The box of the grid is [0, 4]² × [0, 0]; its diagonal is sqrt(32) ≈ 5.66, so a radius of 0.2 is 1.13.
  const std::string sphere = R"({"sphere": {"center": [0.5, 0.5, 0.5], "radius": 0.2}, "units": "fraction"})";
  EXPECT_EQ(choose(sphere), (Ids{id(2, 1), id(1, 2), id(2, 2), id(3, 2), id(2, 3)}));
  EXPECT_EQ(choose(R"({"sphere": {"center": [2, 2, 0], "radius": 0.2}})"), (Ids{id(2, 2)}));
  EXPECT_EQ(choose(R"({"sphere": {"center": [2, 2, 0], "radius": 0.2}, "units": "absolute"})"), (Ids{id(2, 2)}));
  EXPECT_EQ(choose(R"({"box": {"min": [0, 0, 0], "max": [0.25, 0.25, 1]}, "units": "fraction"})"),
            (Ids{id(0, 0), id(1, 0), id(0, 1), id(1, 1)}));
  EXPECT_EQ(choose(R"({"rings": 0, "around": [0.75, 0.25, 0], "units": "fraction"})"), (Ids{id(3, 1)}));
  // A plane's point is scaled, its normal never.
  EXPECT_EQ(choose(R"({"plane": {"point": [0.75, 0, 0], "normal": [1, 0, 0]}, "units": "fraction"})"),
            gridWhere([](int i, int) { return i >= 3; }));
}

TEST(VertexSelector, AnArrayIsTheUnionInAscendingOrderEachOnce) {
  EXPECT_EQ(choose(R"([{"highest": 0.25}, {"lowest": 0.25}])"), gridWhere([](int, int j) { return j != 2; }));
  EXPECT_EQ(choose(R"([{"box": {"min": [1, 0, 0], "max": [2, 0, 0]}}, {"box": {"min": [2, 0, 0], "max": [3, 0, 0]}}])"),
            (Ids{id(1, 0), id(2, 0), id(3, 0)}));
}

TEST(VertexSelector, AFileGivesItsIdsFromTxtOrDmat) {
  arap::test::TemporaryFolder folder;
  std::ofstream(folder.path() / "feet.txt") << "# the feet\n3 1\n\n2  # two\r\n3\n";
  std::ofstream(folder.path() / "feet.dmat") << "1 3\n4\n0\n2\n";
  EXPECT_EQ(choose(R"({"file": "feet.txt"})", folder.path()), (Ids{1, 2, 3}));
  EXPECT_EQ(choose(R"({"file": "feet.dmat"})", folder.path()), (Ids{0, 2, 4}));
  EXPECT_EQ(choose(R"([{"file": "feet.txt"}, {"file": "feet.dmat"}])", folder.path()), (Ids{0, 1, 2, 3, 4}));
}

TEST(VertexSelector, DescribesWhatItChoosesInOneLine) {
  const auto describe = [](const std::string& json) {
    return arap::VertexSelector::parse(json, "selector", ".").description();
  };
  EXPECT_EQ(describe(R"({"lowest": 0.1})"), "the lowest 10% along y");
  EXPECT_EQ(describe(R"({"highest": 0.125, "axis": "z"})"), "the highest 12.5% along z");
  EXPECT_EQ(describe(R"({"sphere": {"center": [0.5, 0.9, 0.5], "radius": 0.2}})"),
            "the sphere of radius 0.2 around (0.5, 0.9, 0.5)");
  EXPECT_EQ(describe(R"({"sphere": {"center": [0.5, 0.9, 0.5], "radius": 0.2}, "units": "fraction"})"),
            "the sphere of radius 0.2 around (0.5, 0.9, 0.5) (in fractions of the bounding box)");
  EXPECT_EQ(describe(R"({"box": {"min": [0, 0, 0], "max": [30, 15, 30]}})"), "the box from (0, 0, 0) to (30, 15, 30)");
  EXPECT_EQ(describe(R"({"plane": {"point": [0, 140, 0], "normal": [0, 1, 0]}})"),
            "the side of the plane through (0, 140, 0) that (0, 1, 0) points to");
  EXPECT_EQ(describe(R"({"rings": 0, "around": [1, 2, 3]})"), "the vertex nearest (1, 2, 3)");
  EXPECT_EQ(describe(R"({"rings": 2, "around": [1, 2, 3]})"), "the vertex nearest (1, 2, 3) with 2 rings around it");
  EXPECT_EQ(describe(R"([{"lowest": 0.1}, {"highest": 0.1}, {"lowest": 0.2, "axis": "x"}])"),
            "the union of the lowest 10% along y, the highest 10% along y and the lowest 20% along x");
}

TEST(VertexSelector, RefusesASelectorThatChoosesNothingOrAnIdBeyondTheMesh) {
  arap::test::TemporaryFolder folder;
  std::ofstream(folder.path() / "far.txt") << "1\n2\n99\n";
  std::ofstream(folder.path() / "far.dmat") << "1 3\n0\n25\n1\n";
  EXPECT_EQ(inputErrorOf([] { choose(R"({"box": {"min": [10, 10, 10], "max": [11, 11, 11]}})"); }),
            "selector: the box from (10, 10, 10) to (11, 11, 11) chose no vertex; widen it, or check it against the "
            "mesh's bounding box (0, 0, 0) to (4, 4, 0).");
  EXPECT_NE(inputErrorOf([] { choose(R"([{"lowest": 0.1}, {"sphere": {"center": [9, 9, 9], "radius": 1}}])"); })
                .find("selector[1]: the sphere of radius 1 around (9, 9, 9) chose no vertex"),
            std::string::npos);
  const std::string txt = inputErrorOf([&] { choose(R"({"file": "far.txt"})", folder.path()); });
  EXPECT_NE(txt.find("selector.file: "), std::string::npos) << txt;
  EXPECT_NE(txt.find("far.txt: line 3: vertex 99 is out of range; the mesh has 25 vertices (ids 0 to 24)."),
            std::string::npos)
      << txt;
  const std::string dmat = inputErrorOf([&] { choose(R"({"file": "far.dmat"})", folder.path()); });
  EXPECT_NE(dmat.find("far.dmat: entry 1: vertex 25 is out of range"), std::string::npos) << dmat;
}

TEST(VertexSelector, RefusesTextThatIsNotASelector) {
  EXPECT_NE(inputErrorOf([] { choose("{\"lowest\": "); }).find("selector: the selector is not valid JSON"),
            std::string::npos);
  EXPECT_EQ(inputErrorOf([] { choose("[]"); }),
            "selector: expected a selector object or an array of them, found an array of 0 elements.");
  EXPECT_EQ(inputErrorOf([] { choose("0.1"); }),
            "selector: expected a selector object or an array of them, found the number 0.1.");
}

}  // namespace
