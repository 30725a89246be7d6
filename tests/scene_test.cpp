#include "arap/scene.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "arap/errors.h"
#include "arap/mesh_io.h"
#include "test_support.h"

namespace {

using arap::InputError;
using arap::test::fixturePath;
using arap::test::inputErrorOf;

/// writeScene promises that reading back gives the same constraints to this.
constexpr double kRoundTrip = 1e-12;

/// Rebuilding a rotation from axis and degrees costs a few ulps of a unit-sized entry.
constexpr double kRotationRebuild = 1e-14;

std::string sceneFixture(const std::string& name) { return fixturePath("scenes/" + name); }

std::string fileText(const std::filesystem::path& path) {
  std::ifstream stream(path);
  std::stringstream text;
  text << stream.rdbuf();
  return text.str();
}

/// Where `motion` sends `p`, written out from the format's definition rather than through Constraints::targets.
Eigen::Vector3d apply(const arap::HandleMotion& motion, const Eigen::Vector3d& p) {
  const Eigen::Vector3d c = motion.center.value_or(Eigen::Vector3d::Zero());
  return motion.linear * (p - c) + c + motion.translation;
}

TEST(ReadScene, ReadsTheDocumentedExampleIntoConstraintsAndSolverSettings) {
  const auto scene = arap::readScene(sceneFixture("example.json"));
  ASSERT_TRUE(scene.mesh);
  EXPECT_EQ(*scene.mesh, std::filesystem::path(sceneFixture("bar2.off")).lexically_normal());
  EXPECT_EQ(scene.constraints.stable, (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(scene.constraints.handles.size(), 1u);
  const auto& handle = scene.constraints.handles[0];
  EXPECT_EQ(handle.vertices, (std::vector<int>{330, 331, 332}));
  EXPECT_FALSE(scene.selectionLength);
  EXPECT_EQ(scene.solver.value("max_iterations"), "100");
  arap::SolverOptions options;
  scene.solver.applyTo(options);
  EXPECT_EQ(options.maxIterations, 100);
  EXPECT_EQ(options.tolerance, 1e-4);
  EXPECT_EQ(options.backend, arap::Backend::Cholesky);
  EXPECT_EQ(options.weights, arap::Weighting::Cotangent);
  EXPECT_EQ(options.energy, arap::Energy::Spokes);

  // A handle vertex at p: rotate 30° about z around (15, 150, -15), then translate by (75, -90, 0).
  const Eigen::Vector3d p(5, 140, -10), center(15, 150, -15);
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const Eigen::Vector3d d = p - center;  // (-10, -10, 5)
  const Eigen::Vector3d expected =
      Eigen::Vector3d(c * d.x() - s * d.y(), s * d.x() + c * d.y(), d.z()) + center + Eigen::Vector3d(75, -90, 0);
  arap::Positions rest = arap::Positions::Zero(338, 3);
  rest.row(331) = p.transpose();
  const arap::Positions targets = scene.constraints.targets(rest);  // rows for 0, 1, 2, 330, 331, 332
  EXPECT_NEAR((targets.row(4).transpose() - expected).norm(), 0, 1e-12);
  // The stable vertices stay put.
  EXPECT_EQ(targets.row(0).norm(), 0);
}

TEST(ReadScene, ExampleFitsTheBarItNames) {
  ARAP_REQUIRE_SHARED_MESH(bar, "bar2.off");
  const auto scene = arap::readScene(sceneFixture("example.json"));
  const int vertexCount = static_cast<int>(arap::readMesh(bar).mesh.vertexCount());
  EXPECT_EQ(vertexCount, 338);
  EXPECT_NO_THROW(scene.validate(vertexCount, sceneFixture("example.json")));
}

TEST(ReadScene, LeavesOutOptionalKeysAtTheirDefaults) {
  const auto scene = arap::readScene(sceneFixture("minimal.json"));
  EXPECT_FALSE(scene.mesh);
  EXPECT_TRUE(scene.constraints.stable.empty());
  ASSERT_EQ(scene.constraints.handles.size(), 1u);
  const auto& motion = scene.constraints.handles[0].motion;
  EXPECT_TRUE(motion.linear.isIdentity(0));
  EXPECT_FALSE(motion.center);  // the group's rest centroid
  EXPECT_EQ(motion.translation, Eigen::Vector3d(0, 1, 0));
  arap::SolverOptions options;
  options.maxIterations = 7;
  scene.solver.applyTo(options);
  EXPECT_EQ(options.maxIterations, 7);
}

TEST(ReadScene, ReadsAMatrixHandleWithItsCenter) {
  const auto scene = arap::readScene(sceneFixture("matrix_handle.json"));
  const auto& motion = scene.constraints.handles.at(0).motion;
  Eigen::Matrix3d expected;
  expected << 2, 0, 0, 0, 1, 0.5, 0, 0, 1;
  EXPECT_EQ(motion.linear, expected);
  ASSERT_TRUE(motion.center);
  EXPECT_EQ(*motion.center, Eigen::Vector3d(1, 1, 1));
  // (3, 1, 3) - c = (2, 0, 2) -> (4, 1, 2) -> + c + t = (5, 2, 6).
  EXPECT_EQ(apply(motion, Eigen::Vector3d(3, 1, 3)), Eigen::Vector3d(5, 2, 6));
}

TEST(ReadScene, ExpandsSelectionGroupsAndMakesUnnamedGroupsStable) {
  // eight_vertices.dmat is -1 0 0 1 1 2 -1 2; the scene moves group 1 and fixes vertex 6.
  const auto scene = arap::readScene(sceneFixture("selection_groups.json"));
  EXPECT_EQ(scene.selectionLength, 8);
  ASSERT_EQ(scene.constraints.handles.size(), 1u);
  EXPECT_EQ(scene.constraints.handles[0].vertices, (std::vector<int>{3, 4}));
  EXPECT_EQ(scene.constraints.stable, (std::vector<int>{6, 1, 2, 5, 7}));
  EXPECT_EQ(scene.solver.value("weights"), "uniform");
  EXPECT_FALSE(scene.solver.value("backend"));
  EXPECT_NO_THROW(scene.validate(8, sceneFixture("selection_groups.json")));
  const std::string message = inputErrorOf([&] { scene.validate(9, sceneFixture("selection_groups.json")); });
  EXPECT_NE(message.find("selection_groups.json: selection: the selection file has 8 entries, but the mesh has 9"),
            std::string::npos)
      << message;
}

TEST(ReadScene, NamesTheKnightGroupsAsLibiglsTutorial405Does) {
  ARAP_REQUIRE_SHARED_MESH(selection, "decimated-knight-selection.dmat");
  arap::test::TemporaryFolder folder;
  const auto path = folder.path() / "knight.json";
  std::ofstream(path) << "{ \"selection\": \"" << std::filesystem::path(selection).generic_string()
                      << "\", \"handles\": [\n"
                      << "  { \"group\": 0, \"translate\": [0.1, 0, 0] },\n"
                      << "  { \"group\": 2, \"translate\": [0, 0, 1] } ] }";
  const auto scene = arap::readScene(path);
  EXPECT_EQ(scene.selectionLength, 502);
  ASSERT_EQ(scene.constraints.handles.size(), 2u);
  EXPECT_EQ(scene.constraints.handles[0].vertices.size(), 21u);
  EXPECT_EQ(scene.constraints.handles[1].vertices.size(), 25u);
  EXPECT_EQ(scene.constraints.stable.size(), 27u);  // group 1, named by no handle
  EXPECT_NO_THROW(scene.validate(502, path));
}

TEST(ReadScene, RefusesEachBrokenFixtureNamingTheFileAndTheJsonPath) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"unknown_key_rotate.json", ": handles[1].rotate: unknown key \"angle\"; expected axis, degrees, center."},
      {"unknown_top_key.json",
       ": top level: unknown key \"handle\"; expected mesh, selection, fixed, fixed_positions, handles, region, baked, "
       "solver"},
      {"unknown_solver_key.json", ": solver: unknown key \"iterations\"; expected max_iterations, tolerance,"},
      {"malformed.json", ": line 2, column 34: syntax error"},
      {"duplicate_key.json", ": handles[0]: the key \"translate\" is written twice"},
      {"negative_id.json", ": fixed[1]: a vertex id -1 is negative"},
      {"non_integer_id.json", ": handles[0].vertices[1]: expected a vertex id (an integer >= 0), found the number 2.5"},
      {"string_id.json", ": fixed[1]: expected a vertex id (an integer >= 0), found the string \"3\"."},
      {"duplicate_id.json", ": fixed[2]: vertex 1 is listed twice (also at fixed[0])."},
      {"huge_id.json", ": fixed[1]: a vertex id 4294967296 is too large"},
      {"zero_axis.json", ": handles[0].rotate.axis: the rotation axis is the zero vector"},
      {"non_finite.json", ": handles[0].translate[0]: the number 1e999 is too large to be finite."},
      {"translate_wrong_size.json", ": handles[0].translate: expected an array of 3 numbers, found an array of 2"},
      {"negative_iterations.json", ": solver.max_iterations: max_iterations is -5; expected an integer >= 0."},
      {"fractional_iterations.json", ": solver.max_iterations: expected an integer >= 0, found \"2.5\"."},
      {"negative_tolerance.json", ": solver.tolerance: tolerance is -0.001; expected a number >= 0."},
      {"string_tolerance.json", ": solver.tolerance: expected a number, found the string \"small\"."},
      {"unknown_backend.json", ": solver.backend: unknown backend \"qr\"; expected cholesky or lu."},
      {"unknown_weights.json", ": solver.weights: unknown weights \"mean-value\"; expected cotangent, clamped or"},
      {"unknown_energy.json",
       ": solver.energy: unknown energy \"elastic\"; expected spokes-and-rims, spokes, elements or "
       "smoothed-rotations."},
      {"missing_degrees.json", ": handles[0].rotate: the rotation has no \"degrees\""},
      {"rotate_and_matrix.json", ": handles[0]: give either \"rotate\" or \"matrix\", not both."},
      {"matrix_two_rows.json", ": handles[0].matrix: expected 3 rows of 3 numbers"},
      {"center_without_matrix.json", ": handles[0].center: a handle-level \"center\" goes with \"matrix\""},
      {"handle_without_vertices.json", ": handles[0]: a handle needs \"vertices\""},
      {"empty_vertices.json", ": handles[0].vertices: the list is empty"},
      {"vertices_and_group.json", ": handles[0]: give either \"vertices\" or \"group\", not both."},
      {"handles_not_array.json", ": handles: expected an array of handle objects, found an object."},
      {"group_without_selection.json", ": handles[0].group: the scene has no \"selection\" to take group 0 from"},
      {"group_not_in_selection.json", ": handles[0].group: the selection "},
      {"group_twice.json", ": handles[1].group: group 0 is already moved by handles[0]"},
      {"missing_selection.json", ": selection: "},
      {"broken_selection.json", ": selection: "},
      {"not_object.json", ": top level: expected a scene (a JSON object), found an array of 1 element."},
      {"mesh_not_string.json", ": mesh: expected a mesh path (a non-empty string), found the number 42."},
      {"no_such_scene.json", ": cannot open the scene file"},
      {"fixed_positions_wrong_length.json", ": fixed_positions: expected an array of 2 points, one per \"fixed\""},
      {"fixed_positions_with_selection.json", ": fixed_positions: cannot be combined with a \"selection\""},
      {"start_positions_wrong_length.json",
       ": handles[0].start_positions: expected an array of 2 points, one per vertex of the handle, found an array of "
       "1"},
  };
  for (const auto& [name, expected] : cases) {
    SCOPED_TRACE(name);
    const std::string message = inputErrorOf([&] { arap::readScene(sceneFixture(name)); });
    EXPECT_NE(message.find(name + expected), std::string::npos) << message;
  }
}

TEST(ReadScene, SelectionProblemsNameTheSelectionFileToo) {
  const std::string missing = inputErrorOf([] { arap::readScene(sceneFixture("missing_selection.json")); });
  EXPECT_NE(missing.find("no_such_selection.dmat: cannot open the .dmat file"), std::string::npos) << missing;
  const std::string broken = inputErrorOf([] { arap::readScene(sceneFixture("broken_selection.json")); });
  EXPECT_NE(broken.find("below_minus_one.dmat: line 4: entry 2 is -2"), std::string::npos) << broken;
  const std::string absent = inputErrorOf([] { arap::readScene(sceneFixture("group_not_in_selection.json")); });
  EXPECT_NE(absent.find("eight_vertices.dmat has no vertex in group 5"), std::string::npos) << absent;
}

TEST(SceneValidate, RefusesIdsBeyondTheMeshAndVerticesConstrainedTwice) {
  const auto example = arap::readScene(sceneFixture("example.json"));
  const std::string outOfRange = inputErrorOf([&] { example.validate(300, sceneFixture("example.json")); });
  EXPECT_NE(outOfRange.find("example.json"), std::string::npos) << outOfRange;
  EXPECT_NE(outOfRange.find("vertex 330"), std::string::npos) << outOfRange;
  const auto twice = arap::readScene(sceneFixture("stable_and_handle.json"));
  const std::string both = inputErrorOf([&] { twice.validate(10, sceneFixture("stable_and_handle.json")); });
  EXPECT_NE(both.find("stable_and_handle.json"), std::string::npos) << both;
  EXPECT_NE(both.find("vertex 1"), std::string::npos) << both;
}

TEST(ReadScene, ReadsARegionAsIdsOrAsASelectionGroupWithTheConstrainedVertices) {
  arap::test::TemporaryFolder folder;
  const auto listed = folder.path() / "listed.json";
  std::ofstream(listed) << R"({ "fixed": [2], "handles": [ { "vertices": [5], "translate": [1, 0, 0] } ],
                                "region": [2, 3, 4, 5] })";
  const auto scene = arap::readScene(listed);
  ASSERT_TRUE(scene.constraints.region);
  EXPECT_EQ(*scene.constraints.region, (std::vector<int>{2, 3, 4, 5}));
  EXPECT_NO_THROW(scene.validate(8, listed));

  // eight_vertices.dmat is -1 0 0 1 1 2 -1 2: group 2 is the region, group 1 the handle, group 0 stays stable.
  const auto grouped = folder.path() / "grouped.json";
  std::ofstream(grouped) << "{ \"selection\": \"" << fixturePath("selections/eight_vertices.dmat")
                         << R"(", "handles": [ { "group": 1, "translate": [1, 0, 0] } ], "region": { "group": 2 } })";
  const auto fromGroup = arap::readScene(grouped);
  ASSERT_TRUE(fromGroup.constraints.region);
  EXPECT_EQ(fromGroup.constraints.stable, (std::vector<int>{1, 2}));
  EXPECT_EQ(*fromGroup.constraints.region, (std::vector<int>{1, 2, 3, 4, 5, 7}));
  EXPECT_NO_THROW(fromGroup.validate(8, grouped));
}

TEST(ReadScene, RefusesARegionItCannotUse) {
  arap::test::TemporaryFolder folder;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({ "region": 3 })", "region: expected an array of vertex ids, found the number 3."},
      {R"({ "region": [1, 1] })", "region[1]: vertex 1 is listed twice (also at region[0])."},
      {R"({ "region": { "group": 0 } })", "region.group: the scene has no \"selection\" to take group 0 from"},
      {R"({ "region": { "ids": [0] } })", "region: unknown key \"ids\"; expected group."},
  };
  for (const auto& [text, expected] : cases) {
    SCOPED_TRACE(text);
    const auto path = folder.path() / "region.json";
    std::ofstream(path) << text;
    const std::string message = inputErrorOf([&] { arap::readScene(path); });
    EXPECT_NE(message.find("region.json: " + expected), std::string::npos) << message;
  }
  const auto moved = folder.path() / "moved.json";
  std::ofstream(moved) << "{ \"selection\": \"" << fixturePath("selections/eight_vertices.dmat")
                       << R"(", "handles": [ { "group": 1 } ], "region": { "group": 1 } })";
  const std::string message = inputErrorOf([&] { arap::readScene(moved); });
  EXPECT_NE(message.find("moved.json: region.group: group 1 is moved by handles[0]"), std::string::npos) << message;
  // A pin outside the region is the constraints' refusal, naming the scene.
  const auto outside = folder.path() / "outside.json";
  std::ofstream(outside) << R"({ "fixed": [0], "region": [1, 2] })";
  const auto scene = arap::readScene(outside);
  const std::string refused = inputErrorOf([&] { scene.validate(8, outside); });
  EXPECT_NE(refused.find("outside.json: the stable set lists vertex 0, which is outside the region"),
            std::string::npos)
      << refused;
}

TEST(WriteScene, RoundTripsTheRegion) {
  arap::test::TemporaryFolder folder;
  arap::Scene written;
  written.constraints.stable = {4};
  written.constraints.region = std::vector<int>{9, 4, 6};
  const auto path = folder.path() / "region.json";
  arap::writeScene(path, written);
  const arap::Scene read = arap::readScene(path);
  ASSERT_TRUE(read.constraints.region);
  EXPECT_EQ(*read.constraints.region, *written.constraints.region);
  arap::writeScene(path, arap::Scene{});
  EXPECT_FALSE(arap::readScene(path).constraints.region);
}

TEST(SolverOverrides, CopiesOnlyTheSettingsThatAreGiven) {
  arap::SolverOverrides overrides;
  overrides.values = {{"tolerance", "0"}, {"energy", "spokes"}};
  arap::SolverOptions options;
  options.maxIterations = 12;
  overrides.applyTo(options);
  EXPECT_EQ(options.maxIterations, 12);
  EXPECT_EQ(options.tolerance, 0.0);
  EXPECT_EQ(options.backend, arap::SolverOptions{}.backend);
  EXPECT_EQ(options.energy, arap::Energy::Spokes);
}

TEST(SolverOverrides, AllOfGivesBackEverySettingThroughTheTable) {
  arap::SolverOptions options;
  options.maxIterations = 7;
  options.tolerance = 1.0 / 3;
  options.acceleration = arap::Acceleration::None;
  options.energy = arap::Energy::Spokes;
  options.weights = arap::Weighting::Uniform;
  options.backend = arap::Backend::LU;
  const arap::SolverOverrides all = arap::SolverOverrides::allOf(options);
  EXPECT_EQ(all.values.size(), arap::solverSettings().size());
  arap::SolverOptions copy;
  all.applyTo(copy);
  EXPECT_EQ(copy.maxIterations, 7);
  EXPECT_EQ(copy.tolerance, 1.0 / 3);  // the shortest text that reads back exactly
  EXPECT_EQ(copy.acceleration, arap::Acceleration::None);
  EXPECT_EQ(copy.energy, arap::Energy::Spokes);
  EXPECT_EQ(copy.weights, arap::Weighting::Uniform);
  EXPECT_EQ(copy.backend, arap::Backend::LU);
}

/// A scene with every kind of motion writeScene distinguishes.
arap::Scene sceneWithEveryKindOfMotion(const std::filesystem::path& meshPath) {
  arap::Scene scene;
  scene.mesh = meshPath;
  scene.constraints.stable = {0, 1, 2, 9};
  auto addHandle = [&scene](std::vector<int> vertices, const arap::HandleMotion& motion) {
    scene.constraints.handles.push_back({std::move(vertices), motion, {}});
  };
  arap::HandleMotion rotationAboutCenter;
  rotationAboutCenter.linear = arap::HandleMotion::rotationAboutAxis({0.3, -1, 2}, 123.456);
  rotationAboutCenter.center = Eigen::Vector3d(15, 150, -15);
  rotationAboutCenter.translation = Eigen::Vector3d(75, -90, 1.0 / 3.0);
  addHandle({3, 4}, rotationAboutCenter);
  arap::HandleMotion rotationAboutCentroid;
  rotationAboutCentroid.linear = arap::HandleMotion::rotationAboutAxis({1, 1, 0}, -179.9);
  addHandle({5}, rotationAboutCentroid);
  arap::HandleMotion halfTurn;  // AngleAxis is least accurate near 180°
  halfTurn.linear = arap::HandleMotion::rotationAboutAxis({0, 0, 1}, 180);
  halfTurn.center = Eigen::Vector3d::Zero();
  addHandle({6}, halfTurn);
  arap::HandleMotion shear;
  shear.linear << 2, 0.5, 0, 0, 1, 0, 0.1, 0, 0.75;
  shear.center = Eigen::Vector3d(1, 2, 3);
  shear.translation = Eigen::Vector3d(0, 0, -4);
  addHandle({7}, shear);
  arap::HandleMotion surveyTwist;  // the survey bar's .def: a rotation printed to 6 digits, so not quite one
  surveyTwist.linear << -0.707107, -0.707107, 0, 0.707107, -0.707107, 0, 0, 0, 1;
  addHandle({8}, surveyTwist);
  arap::HandleMotion centredTranslation;  // identity with a centre: the centre must survive
  centredTranslation.center = Eigen::Vector3d(-1, 0, 1e-300);
  centredTranslation.translation = Eigen::Vector3d(1e-9, 0, 0);
  addHandle({10, 11, 12}, centredTranslation);
  scene.solver.values = {{"max_iterations", "0"}, {"tolerance", "1e-07"}, {"weights", "clamped"}, {"backend", "lu"}};
  return scene;
}

TEST(WriteScene, RoundTripsEveryKindOfMotionTo1e12) {
  arap::test::TemporaryFolder folder;
  std::filesystem::create_directories(folder.path() / "meshes");
  const auto meshPath = folder.path() / "meshes" / "bar.off";
  const auto scenePath = folder.path() / "scenes" / "bar.json";
  std::filesystem::create_directories(scenePath.parent_path());
  const arap::Scene written = sceneWithEveryKindOfMotion(meshPath);
  arap::writeScene(scenePath, written);
  const arap::Scene read = arap::readScene(scenePath);

  ASSERT_TRUE(read.mesh);
  EXPECT_EQ(std::filesystem::absolute(*read.mesh).lexically_normal(), meshPath.lexically_normal());
  EXPECT_NE(fileText(scenePath).find("\"mesh\": \"../meshes/bar.off\""), std::string::npos) << fileText(scenePath);
  EXPECT_EQ(read.constraints.stable, written.constraints.stable);
  ASSERT_EQ(read.constraints.handles.size(), written.constraints.handles.size());
  for (std::size_t k = 0; k < written.constraints.handles.size(); ++k) {
    SCOPED_TRACE("handle " + std::to_string(k));
    const auto& expected = written.constraints.handles[k];
    const auto& actual = read.constraints.handles[k];
    EXPECT_EQ(actual.vertices, expected.vertices);
    EXPECT_LE((actual.motion.linear - expected.motion.linear).cwiseAbs().maxCoeff(), kRoundTrip);
    EXPECT_LE((actual.motion.translation - expected.motion.translation).cwiseAbs().maxCoeff(), kRoundTrip);
    ASSERT_EQ(actual.motion.center.has_value(), expected.motion.center.has_value());
    if (expected.motion.center) {
      EXPECT_EQ(*actual.motion.center, *expected.motion.center);
    }
  }
  EXPECT_EQ(read.solver.values, written.solver.values);
  EXPECT_FALSE(read.solver.value("energy"));
}

TEST(WriteScene, RoundTripsFixedPositionsExactly) {
  arap::test::TemporaryFolder folder;
  arap::Scene written;
  written.constraints.stable = {4, 1};
  written.constraints.stablePositions = {Eigen::Vector3d(0.1, -2.5e-7, 3e8), Eigen::Vector3d(1.0 / 3, 0, -0.0)};
  const auto path = folder.path() / "pinned.json";
  arap::writeScene(path, written);
  const arap::Scene read = arap::readScene(path);
  EXPECT_EQ(read.constraints.stable, written.constraints.stable);
  EXPECT_EQ(read.constraints.stablePositions, written.constraints.stablePositions);
}

TEST(WriteScene, RoundTripsHandleStartPositionsExactly) {
  arap::test::TemporaryFolder folder;
  arap::Scene written;
  written.constraints.handles.push_back({{7, 3}, {}, {Eigen::Vector3d(0.1, -2.5e-7, 3e8), Eigen::Vector3d(1.0 / 3, 0, 2)}});
  written.constraints.handles.push_back({{5}, {}, {}});  // From rest: no "start_positions".
  const auto path = folder.path() / "grabbed.json";
  arap::writeScene(path, written);
  const arap::Scene read = arap::readScene(path);
  ASSERT_EQ(read.constraints.handles.size(), 2u);
  EXPECT_EQ(read.constraints.handles[0].vertices, written.constraints.handles[0].vertices);
  EXPECT_EQ(read.constraints.handles[0].startPositions, written.constraints.handles[0].startPositions);
  EXPECT_TRUE(read.constraints.handles[1].startPositions.empty());
  EXPECT_EQ(fileText(path).find("start_positions"), fileText(path).rfind("start_positions"));
}

TEST(WriteScene, WritesRotationsAsAxisAndDegreesAndOtherLinearPartsAsMatrices) {
  arap::test::TemporaryFolder folder;
  const auto scenePath = folder.path() / "motions.json";
  arap::writeScene(scenePath, sceneWithEveryKindOfMotion(folder.path() / "bar.off"));
  const std::string text = fileText(scenePath);
  // Handles 0-2 and 5 rotate (5 by 0 degrees about its centre); the shear and the 6-digit twist need "matrix".
  std::size_t rotations = 0, matrices = 0;
  for (auto at = text.find("\"rotate\""); at != std::string::npos; at = text.find("\"rotate\"", at + 1)) ++rotations;
  for (auto at = text.find("\"matrix\""); at != std::string::npos; at = text.find("\"matrix\"", at + 1)) ++matrices;
  EXPECT_EQ(rotations, 4u) << text;
  EXPECT_EQ(matrices, 2u) << text;
  // The rotation is written as the angle a reader of the file expects, in degrees, without 1e-14 noise.
  EXPECT_NE(text.find("\"degrees\": 123.456,"), std::string::npos) << text;
  const auto read = arap::readScene(scenePath);
  const auto& halfTurn = read.constraints.handles.at(2).motion.linear;
  EXPECT_LE((halfTurn - arap::HandleMotion::rotationAboutAxis({0, 0, 1}, 180)).cwiseAbs().maxCoeff(), kRotationRebuild);
}

TEST(WriteScene, WritesAFarMeshAbsoluteAndNoSolverOrRotationKeysWhenNoneAreSet) {
  arap::test::TemporaryFolder folder;
  arap::Scene scene;
  scene.mesh = "/nonexistent-root-for-test/mesh.off";
  scene.constraints.handles.push_back({{0}, {}, {}});
  const auto scenePath = folder.path() / "plain.json";
  arap::writeScene(scenePath, scene);
  const auto read = arap::readScene(scenePath);
  EXPECT_EQ(std::filesystem::absolute(*read.mesh).lexically_normal(), scene.mesh->lexically_normal());
  // The scene's folder and the mesh share no folder below the root, so the path is written absolute.
  EXPECT_NE(fileText(scenePath).find("\"mesh\": \"/nonexistent-root-for-test/mesh.off\""), std::string::npos)
      << fileText(scenePath);
  EXPECT_EQ(fileText(scenePath).find("solver"), std::string::npos);
  EXPECT_EQ(fileText(scenePath).find("rotate"), std::string::npos);
  EXPECT_TRUE(read.constraints.handles.at(0).motion.linear.isIdentity(0));
  EXPECT_FALSE(read.constraints.handles.at(0).motion.center);
}

TEST(WriteScene, WrapsLongVertexListsAndReadsThemBack) {
  arap::test::TemporaryFolder folder;
  arap::Scene scene;
  for (int v = 0; v < 2000; ++v) scene.constraints.stable.push_back(v);
  scene.constraints.handles.push_back({{2000, 2001}, {}, {}});
  const auto scenePath = folder.path() / "long.json";
  arap::writeScene(scenePath, scene);
  std::istringstream lines(fileText(scenePath));
  std::size_t longest = 0;
  for (std::string line; std::getline(lines, line);) longest = std::max(longest, line.size());
  EXPECT_LE(longest, 120u);
  EXPECT_EQ(arap::readScene(scenePath).constraints.stable, scene.constraints.stable);
}

TEST(WriteScene, RefusesANonFiniteMotionAndLeavesThePreviousFile) {
  arap::test::TemporaryFolder folder;
  const auto scenePath = folder.path() / "kept.json";
  std::ofstream(scenePath) << "{}";
  arap::Scene scene;
  arap::HandleMotion motion;
  motion.translation.x() = std::nan("");
  scene.constraints.handles.push_back({{0}, motion, {}});
  EXPECT_THROW(arap::writeScene(scenePath, scene), arap::OutputError);
  EXPECT_EQ(fileText(scenePath), "{}");
  EXPECT_THROW(arap::writeScene(folder.path() / "missing-folder" / "scene.json", arap::Scene{}), arap::OutputError);
}

}  // namespace
