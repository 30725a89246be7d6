// Scenes that choose their vertices by selectors: read and checked with the scene, resolved against the mesh.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "arap/errors.h"
#include "arap/primitive_meshes.h"
#include "arap/scene.h"
#include "test_support.h"

namespace {

using arap::test::fixturePath;
using arap::test::inputErrorOf;
using Ids = std::vector<int>;

/// The flat 4 by 4 grid [0, 4]² at z = 0, vertex j·5 + i at (i, j, 0) (see vertex_selector_test.cpp).
const arap::MeshData& grid() {
  static const arap::MeshData mesh = arap::makeGrid(4, 4);
  return mesh;
}

Ids range(int first, int last) {
  Ids ids;
  for (int v = first; v <= last; ++v) ids.push_back(v);
  return ids;
}

class SceneSelectors : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text, const std::string& name = "s.json") const {
    const auto path = folder_.path() / name;
    std::ofstream(path) << text;
    return path;
  }
  arap::test::TemporaryFolder folder_;
};

TEST_F(SceneSelectors, StayUnresolvedUntilTheMeshIsKnownThenFillEveryList) {
  std::ofstream(folder_.path() / "top.txt") << "23 24\n";
  const auto path = write(R"({
    "fixed": {"lowest": 0.25},
    "handles": [ {"vertices": {"highest": 0.25}, "translate": [0, 1, 0]}, {"vertices": [12]} ],
    "region": {"plane": {"point": [0, 0, 0], "normal": [0, 1, 0]}},
    "baked": [ {"fixed": [{"rings": 0, "around": [0, 0, 0]}], "handles": [ {"vertices": {"file": "top.txt"}} ]} ] })");
  arap::Scene scene = arap::readScene(path);
  ASSERT_EQ(scene.selectors.size(), 5u);
  EXPECT_TRUE(scene.constraints.stable.empty());
  EXPECT_TRUE(scene.constraints.handles[0].vertices.empty());
  EXPECT_EQ(scene.constraints.handles[1].vertices, (Ids{12}));
  EXPECT_EQ(inputErrorOf([&] { scene.validate(25, path); }),
            path.string() + ": fixed: the lowest 25% along y is a selector not yet resolved against the mesh; "
                            "resolve the scene's selectors (Scene::resolveSelectors) before using its constraints.");

  const std::vector<std::string> lines = scene.resolveSelectors(grid().positions, grid().triangles);
  EXPECT_EQ(lines, (std::vector<std::string>{
                       "fixed: the lowest 25% along y chose 10 vertices.",
                       "handles[0].vertices: the highest 25% along y chose 10 vertices.",
                       "region: the side of the plane through (0, 0, 0) that (0, 1, 0) points to chose 25 vertices.",
                       "baked[0].fixed: the vertex nearest (0, 0, 0) chose 1 vertex.",
                       "baked[0].handles[0].vertices: the ids in top.txt chose 2 vertices.",
                   }));
  EXPECT_TRUE(scene.selectors.empty());
  EXPECT_EQ(scene.constraints.stable, range(0, 9));
  EXPECT_EQ(scene.constraints.handles[0].vertices, range(15, 24));
  EXPECT_EQ(scene.constraints.handles[1].vertices, (Ids{12}));
  EXPECT_EQ(scene.constraints.region, range(0, 24));
  ASSERT_EQ(scene.baked.size(), 1u);
  EXPECT_EQ(scene.baked[0].stable, (Ids{0}));
  EXPECT_EQ(scene.baked[0].handles[0].vertices, (Ids{23, 24}));
  EXPECT_NO_THROW(scene.validate(25, path));
  // A scene of ids has nothing to resolve.
  arap::Scene plain = arap::readScene(write(R"({"fixed": [0, 1]})", "plain.json"));
  EXPECT_TRUE(plain.resolveSelectors(grid().positions, grid().triangles).empty());
  EXPECT_EQ(plain.constraints.stable, (Ids{0, 1}));
}

TEST_F(SceneSelectors, ASelectorThatChoosesNothingIsRefusedAndLeavesTheSceneAsItWas) {
  const auto path = write(R"({"fixed": {"lowest": 0.1}, "handles": [
                              {"vertices": [{"highest": 0.1}, {"box": {"min": [9, 9, 9], "max": [10, 10, 10]}}]} ]})");
  arap::Scene scene = arap::readScene(path);
  EXPECT_EQ(inputErrorOf([&] { scene.resolveSelectors(grid().positions, grid().triangles); }),
            path.string() + ": handles[0].vertices[1]: the box from (9, 9, 9) to (10, 10, 10) chose no vertex; widen "
                            "it, or check it against the mesh's bounding box (0, 0, 0) to (4, 4, 0).");
  EXPECT_EQ(scene.selectors.size(), 2u);
  EXPECT_TRUE(scene.constraints.stable.empty());

  const auto single = write(R"({"fixed": {"box": {"min": [9, 9, 9], "max": [10, 10, 10]}}})", "single.json");
  arap::Scene alone = arap::readScene(single);
  EXPECT_NE(inputErrorOf([&] { alone.resolveSelectors(grid().positions, grid().triangles); })
                .find("single.json: fixed: the box from (9, 9, 9) to (10, 10, 10) chose no vertex"),
            std::string::npos);
}

TEST_F(SceneSelectors, AnIdOutOfRangeInAFileNamesTheSceneKeyTheFileAndTheLine) {
  std::ofstream(folder_.path() / "ids.txt") << "1\n# a comment\n25\n";
  arap::Scene scene = arap::readScene(write(R"({"fixed": {"file": "ids.txt"}})"));
  const std::string message = inputErrorOf([&] { scene.resolveSelectors(grid().positions, grid().triangles); });
  EXPECT_NE(message.find("s.json: fixed.file: "), std::string::npos) << message;
  EXPECT_NE(message.find("ids.txt: line 3: vertex 25 is out of range; the mesh has 25 vertices"), std::string::npos)
      << message;
}

TEST_F(SceneSelectors, ChosenFixedVerticesComeBeforeTheSelectionsStableGroupsAndJoinItsRegionGroup) {
  // eight_vertices.dmat is -1 0 0 1 1 2 -1 2: group 1 is the handle, group 2 the region, group 0 stays stable.
  std::ofstream(folder_.path() / "six.txt") << "6\n";
  const auto path = write("{ \"selection\": \"" + fixturePath("selections/eight_vertices.dmat") +
                          R"(", "fixed": {"file": "six.txt"}, "handles": [ { "group": 1, "translate": [1, 0, 0] } ],
                                "region": { "group": 2 } })");
  arap::Scene scene = arap::readScene(path);
  const arap::MeshData cube = arap::makeBox(Eigen::Vector3d::Ones(), Eigen::Vector3i::Ones());
  ASSERT_EQ(cube.positions.rows(), 8);
  scene.resolveSelectors(cube.positions, cube.triangles);
  EXPECT_EQ(scene.constraints.stable, (Ids{6, 1, 2}));
  EXPECT_EQ(scene.constraints.handles[0].vertices, (Ids{3, 4}));
  EXPECT_EQ(scene.constraints.region, (Ids{1, 2, 3, 4, 5, 6, 7}));
  EXPECT_NO_THROW(scene.validate(8, path));
}

TEST_F(SceneSelectors, WriteSceneWritesTheResolvedIdsAndRefusesAnUnresolvedScene) {
  const auto path = write(R"({"fixed": {"lowest": 0.25}, "handles": [ {"vertices": {"highest": 0.25}} ]})");
  arap::Scene scene = arap::readScene(path);
  const auto written = folder_.path() / "written.json";
  EXPECT_THROW(arap::writeScene(written, scene), arap::OutputError);
  EXPECT_FALSE(std::filesystem::exists(written));
  scene.resolveSelectors(grid().positions, grid().triangles);
  arap::writeScene(written, scene);
  const arap::Scene read = arap::readScene(written);
  EXPECT_TRUE(read.selectors.empty());
  EXPECT_EQ(read.constraints.stable, range(0, 9));
  EXPECT_EQ(read.constraints.handles[0].vertices, range(15, 24));
}

TEST_F(SceneSelectors, EveryBadSelectorIsRefusedWithASentenceNamingTheSceneKey) {
  std::ofstream(folder_.path() / "bad.txt") << "1 2\n3 x\n";
  std::ofstream(folder_.path() / "empty.txt") << "# nothing but a comment\n";
  std::ofstream(folder_.path() / "negative.dmat") << "1 2\n0\n-1\n";
  std::ofstream(folder_.path() / "ids.csv") << "1,2\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"handles": [ {"vertices": {"sphere": {"center": [0, 0, 0], "radius": "big"}}} ]})",
       "handles[0].vertices.sphere.radius: expected a number > 0, found the string \"big\"."},
      {R"({"fixed": {"sphere": {"center": [0, 0, 0], "radius": 0}}})",
       "fixed.sphere.radius: expected a number > 0, found the number 0."},
      {R"({"fixed": {"sphere": {"center": [0, 0], "radius": 1}}})",
       "fixed.sphere.center: expected an array of 3 numbers, found an array of 2 elements."},
      {R"({"fixed": {"sphere": {"center": [0, 0, 0]}}})", "fixed.sphere: the key \"radius\" is missing."},
      {R"({"fixed": {"box": {"min": [0, 0, "a"], "max": [1, 1, 1]}}})",
       "fixed.box.min[2]: expected a number, found the string \"a\"."},
      {R"({"fixed": {"box": [0, 0, 0]}})", "fixed.box: expected an object ({\"min\": [x, y, z], \"max\": [x, y, z]})"},
      {R"({"fixed": {"box": {"min": [0, 3, 0], "max": [1, 1, 1]}}})",
       "fixed.box: min[1] = 3 is above max[1] = 1; give the lowest corner as min."},
      {R"({"fixed": {"box": {"min": [0, 0, 0], "max": [1, 1, 1], "mid": 1}}})",
       "fixed.box: unknown key \"mid\"; expected min, max."},
      {R"({"fixed": {"sphere": {"center": [0, 0, 0], "radius": 1, "units": "fraction"}}})",
       "fixed.sphere.units: \"units\" goes beside \"sphere\", in the selector object, not inside it."},
      {R"({"fixed": {"box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "units": "percent"}})",
       "fixed.units: expected \"absolute\" or \"fraction\", found the string \"percent\"."},
      {R"({"fixed": {"lowest": 0.1, "units": "fraction"}})", "fixed: unknown key \"units\"; expected lowest, axis."},
      {R"({"fixed": {"lowest": 0.1, "radius": 2}})", "fixed: unknown key \"radius\"; expected lowest, axis."},
      {R"({"fixed": {"lowest": 0.1, "axis": "w"}})",
       "fixed.axis: expected \"x\", \"y\" or \"z\", found the string \"w\"."},
      {R"({"fixed": {"lowest": 0.1, "axis": 1}})", "fixed.axis: expected \"x\", \"y\" or \"z\", found the number 1."},
      {R"({"fixed": {"box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "sphere": {"center": [0, 0, 0], "radius": 1}}})",
       "fixed: a selector has one kind, found \"box\" and \"sphere\"; for their union write an array of selectors."},
      {R"({"fixed": {"radius": 1}})",
       "fixed: a selector needs one of the keys box, sphere, plane, lowest, highest, rings, file, found \"radius\"."},
      {R"({"fixed": {}})",
       "fixed: a selector needs one of the keys box, sphere, plane, lowest, highest, rings, file, found an empty "
       "object."},
      {R"({"fixed": {"lowest": 0}})", "fixed.lowest: expected a fraction f with 0 < f <= 1, found the number 0."},
      {R"({"fixed": {"highest": 1.5}})", "fixed.highest: expected a fraction f with 0 < f <= 1, found the number 1.5."},
      {R"({"fixed": {"lowest": "10%"}})",
       "fixed.lowest: expected a fraction f with 0 < f <= 1, found the string \"10%\"."},
      {R"({"fixed": {"rings": -1, "around": [0, 0, 0]}})",
       "fixed.rings: the number -1 is negative; expected an integer k >= 0."},
      {R"({"fixed": {"rings": 1.5, "around": [0, 0, 0]}})",
       "fixed.rings: expected an integer k >= 0, found the number 1.5."},
      {R"({"fixed": {"rings": 1}})", "fixed: the key \"around\" is missing."},
      {R"({"fixed": {"plane": {"point": [0, 0, 0], "normal": [0, 0, 0]}}})",
       "fixed.plane.normal: the normal is the zero vector; give the direction of the side to choose."},
      {R"({"fixed": {"file": "missing.txt"}})", "fixed.file: |missing.txt: cannot open the vertex id file"},
      {R"({"fixed": {"file": 3}})",
       "fixed.file: expected the path of a .txt or .dmat file of vertex ids (a non-empty string), found the number 3."},
      {R"({"fixed": {"file": "bad.txt"}})", "fixed.file: |bad.txt: line 2: 'x' is not a vertex id (an integer >= 0)."},
      {R"({"fixed": {"file": "empty.txt"}})",
       "fixed.file: |empty.txt holds no vertex id; the selector would choose nothing."},
      {R"({"fixed": {"file": "negative.dmat"}})",
       "fixed.file: |negative.dmat: entry 1 is -1; a file of vertex ids holds integers"},
      {R"({"fixed": {"file": "ids.csv"}})",
       "fixed.file: |ids.csv: expected a .txt or .dmat file of vertex ids, found the extension"},
      {R"({"fixed": [1, {"lowest": 0.1}]})",
       "fixed[0]: expected a selector object, found the number 1; an array is either vertex ids or selectors, not "
       "both."},
      {R"({"fixed": [{"lowest": 0.1}, {"lowest": 2}]})",
       "fixed[1].lowest: expected a fraction f with 0 < f <= 1, found the number 2."},
      {R"({"fixed": {"lowest": 0.1}, "fixed_positions": [[0, 0, 0]]})",
       "fixed_positions: cannot be combined with a selector in \"fixed\"; fixed positions go one per listed id, so "
       "list the ids instead."},
      {R"({"handles": [ {"vertices": {"highest": 0.1}, "start_positions": [[0, 0, 0]]} ]})",
       "handles[0].start_positions: cannot be combined with a selector in \"vertices\"; start positions go one per "
       "listed id, so list the ids instead."},
      {R"({"region": {"sphere": {"center": [0, 0, 0], "radius": -1}}})",
       "region.sphere.radius: expected a number > 0, found the number -1."},
      {R"({"baked": [ {"fixed": {"lowest": 0.1, "axis": "q"}} ]})",
       "baked[0].fixed.axis: expected \"x\", \"y\" or \"z\", found the string \"q\"."},
      {R"({"baked": [ {"fixed": {"lowest": 0.1}, "fixed_positions": [[0, 0, 0]]} ]})",
       "baked[0].fixed_positions: cannot be combined with a selector in \"fixed\""},
  };
  // Each message starts with the scene and the key; a file's problem names the file (its full path) after the key,
  // so those cases give the key and the rest apart ("key: |rest").
  for (const auto& [text, expected] : cases) {
    SCOPED_TRACE(text);
    const auto path = write(text);
    const std::string message = inputErrorOf([&] { arap::readScene(path); });
    const auto bar = expected.find('|');
    const std::string key = bar == std::string::npos ? expected : expected.substr(0, bar);
    const std::string rest = bar == std::string::npos ? "" : expected.substr(bar + 1);
    EXPECT_EQ(message.rfind(path.string() + ": " + key, 0), 0u) << message;
    EXPECT_NE(message.find(rest), std::string::npos) << message;
  }
}

}  // namespace
