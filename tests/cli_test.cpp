// Runs the `arap` executable as a user would and checks exit codes, messages, output files and reports.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "arap/mesh_io.h"
#include "arap/scene.h"
#include "arap/solver.h"
#include "arap/volume_mesh.h"
#include "cli_support.h"
#include "test_support.h"

namespace arap {
namespace {

namespace fs = std::filesystem;

using test::readText;
using test::RunResult;

// A fresh folder per test, removed afterwards.
class ArapCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() / ("arap_cli_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  RunResult run(const std::string& arguments) const {
    return test::runArap(folder_, arguments);
  }

  fs::path path(const std::string& name) const { return folder_ / name; }

  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }

  fs::path folder_;
};

// Every vertex `constraints` constrain is at its target (of the `rest` pose) in `after`, bit for bit.
void expectConstraintsHeld(const Constraints& constraints, const Positions& rest, const Positions& after) {
  const Positions targets = constraints.targets(rest);
  const auto ids = constraints.constrainedVertices();
  for (std::size_t r = 0; r < ids.size(); ++r) {
    EXPECT_EQ(after.row(ids[r]), targets.row(static_cast<Eigen::Index>(r))) << "constrained vertex " << ids[r];
  }
}

const fs::path kDemoBar = fs::path(ARAP_DATA_DIR) / "bar.off";
const fs::path kDemoBarScene = fs::path(ARAP_DATA_DIR) / "bar.json";

TEST_F(ArapCli, HelpListsTheSubcommandsAndExitsZero) {
  const RunResult result = run("--help");
  EXPECT_EQ(result.exitCode, 0);
  EXPECT_NE(result.out.find("deform"), std::string::npos) << result.out;
  const RunResult deformHelp = run("deform --help");
  EXPECT_EQ(deformHelp.exitCode, 0);
  for (const char* option : {"--scene", "--sel", "--def", "--report", "--quiet", "--force"}) {
    EXPECT_NE(deformHelp.out.find(option), std::string::npos) << option;
  }
  // Every solver setting of the table, with its choices and default.
  for (const SolverSetting& setting : solverSettings()) {
    EXPECT_NE(deformHelp.out.find(setting.flag() + " " + setting.placeholder()), std::string::npos)
        << setting.flag() << "\n" << deformHelp.out;
    EXPECT_NE(deformHelp.out.find("(default " + setting.defaultValue() + ")"), std::string::npos) << setting.flag();
  }
}

TEST_F(ArapCli, DeformsTheDemoBarAndWritesTheResultAndReport) {
  const RunResult result = run("deform " + kDemoBar.string() + " --scene " + kDemoBarScene.string() + " -o " +
                               path("bar_out.off").string() + " --report " + path("report.json").string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const LoadedMesh rest = readMesh(kDemoBar);
  const LoadedMesh deformed = readMesh(path("bar_out.off"));
  ASSERT_EQ(deformed.mesh.vertexCount(), rest.mesh.vertexCount());
  const Scene scene = readScene(kDemoBarScene);
  const Positions before = rest.mesh.positions;
  const Positions after = deformed.mesh.positions;
  for (const int v : scene.constraints.stable) EXPECT_EQ(after.row(v), before.row(v)) << "stable vertex " << v;
  expectConstraintsHeld(scene.constraints, before, after);
  EXPECT_TRUE(after.allFinite());

  const auto report = nlohmann::json::parse(readText(path("report.json")));
  EXPECT_EQ(report["vertices"], rest.mesh.vertexCount());
  EXPECT_EQ(report["faces"], rest.mesh.triangleCount());
  const auto& energy = report["energy"];
  ASSERT_EQ(energy.size(), report["iterations"].get<std::size_t>());
  // Never rising, to round-off (the line search takes "equal to 1e-12" as equal).
  for (std::size_t k = 1; k < energy.size(); ++k) {
    const double previous = energy[k - 1].get<double>();
    EXPECT_LE(energy[k].get<double>(), previous + 1e-12 * std::abs(previous)) << "iteration " << k + 1;
  }
  for (const char* key : {"load", "precompute", "solve"}) EXPECT_GE(report["timings_ms"][key].get<double>(), 0) << key;
  EXPECT_TRUE(report["converged"].is_boolean());
}

// A volume of tetrahedra is deformed as a surface is: its scene's constraints held exactly, the result written in
// the input's format, and converted to another volume format on request.
TEST_F(ArapCli, DeformsAVolumeAndWritesItAsAVolume) {
  const fs::path volume = fs::path(ARAP_DATA_DIR) / "bar_volume.mesh";
  const fs::path scenePath = fs::path(ARAP_DATA_DIR) / "bar_volume.json";
  const RunResult result = run("deform " + volume.string() + " --scene " + scenePath.string() + " -o " +
                               path("bent.mesh").string() + " --report " + path("report.json").string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("Loaded 525 vertices and 1920 tetrahedra"), std::string::npos) << result.err;
  const LoadedVolume rest = readVolumeMesh(volume);
  const LoadedVolume bent = readVolumeMesh(path("bent.mesh"));
  ASSERT_EQ(bent.mesh.tetrahedra, rest.mesh.tetrahedra);
  const Scene scene = readScene(scenePath);
  expectConstraintsHeld(scene.constraints, rest.mesh.positions, bent.mesh.positions);
  EXPECT_GT((bent.mesh.positions - rest.mesh.positions).cwiseAbs().maxCoeff(), 50);
  const auto report = nlohmann::json::parse(readText(path("report.json")));
  EXPECT_EQ(report["tetrahedra"], 1920);
  EXPECT_EQ(report["triangles"], 0);
  EXPECT_TRUE(report["faces"].is_null());
  EXPECT_TRUE(report["converged"].get<bool>());

  const RunResult converted =
      run("deform " + volume.string() + " --scene " + scenePath.string() + " -q -o " + path("bent.msh").string());
  ASSERT_EQ(converted.exitCode, 0) << converted.err;
  EXPECT_EQ(readVolumeMesh(path("bent.msh")).mesh.positions, bent.mesh.positions);
}

// On a volume a "rings" selector grows through the tetrahedra's edges: the vertex at the bar's centre, inside it,
// has the 14 neighbours of a vertex of Kuhn's subdivision (6 along the axes, 6 face diagonals, 1 body diagonal
// each way).
TEST_F(ArapCli, RingsOnAVolumeGrowThroughItsInside) {
  const fs::path volume = fs::path(ARAP_DATA_DIR) / "bar_volume.mesh";
  write("centre.json", R"({"fixed": {"rings": 1, "around": [15, 75, 15]},
    "handles": [{"vertices": {"highest": 0.01}, "translate": [10, 0, 0]}]})");
  const RunResult result = run("deform " + volume.string() + " --scene " + path("centre.json").string() + " -o " +
                               path("out.mesh").string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("with 1 ring around it chose 15 vertices"), std::string::npos) << result.err;
}

// --fill deforms a closed surface as a solid (TetGen fills it) and writes the surface back: same vertices, its
// constraints held, the report counting the tetrahedra.
TEST_F(ArapCli, FillsAClosedSurfaceAndWritesTheSurfaceBack) {
  const RunResult result = run("deform " + kDemoBar.string() + " --scene " + kDemoBarScene.string() + " --fill -o " +
                               path("solid.off").string() + " --report " + path("report.json").string());
  if (result.exitCode == 2 && result.err.find("could not be run") != std::string::npos) {
    GTEST_SKIP() << "TetGen's tetgen program is not installed (sudo apt-get install tetgen).";
  }
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("Filled: 354 vertices and 704 faces, filled with "), std::string::npos) << result.err;
  const LoadedMesh rest = readMesh(kDemoBar);
  const LoadedMesh solid = readMesh(path("solid.off"));
  ASSERT_EQ(solid.mesh.vertexCount(), rest.mesh.vertexCount());
  ASSERT_EQ(solid.mesh.triangles, rest.mesh.triangles);
  const Scene scene = readScene(kDemoBarScene);
  expectConstraintsHeld(scene.constraints, rest.mesh.positions, solid.mesh.positions);
  const auto report = nlohmann::json::parse(readText(path("report.json")));
  EXPECT_GT(report["tetrahedra"].get<int>(), 0);
  EXPECT_GT(report["vertices"].get<int>(), rest.mesh.vertexCount());  // The inside's vertices are solved for too.
  EXPECT_EQ(report["faces"], rest.mesh.faceCount());
  // Not the surface's own result: the inside resists.
  const RunResult shell = run("deform " + kDemoBar.string() + " --scene " + kDemoBarScene.string() + " -q -o " +
                              path("shell.off").string());
  ASSERT_EQ(shell.exitCode, 0) << shell.err;
  EXPECT_GT((readMesh(path("shell.off")).mesh.positions - solid.mesh.positions).cwiseAbs().maxCoeff(), 0.1);

  const fs::path volume = fs::path(ARAP_DATA_DIR) / "bar_volume.mesh";
  const RunResult twice =
      run("deform " + volume.string() + " --scene " + (fs::path(ARAP_DATA_DIR) / "bar_volume.json").string() +
          " --fill -o " + path("twice.mesh").string());
  EXPECT_EQ(twice.exitCode, 1);
  EXPECT_NE(twice.err.find("is a volume already; leave --fill out"), std::string::npos) << twice.err;
}

TEST_F(ArapCli, RefusesToWriteAVolumeAsASurfaceAndASurfaceAsAVolume) {
  const fs::path volume = fs::path(ARAP_DATA_DIR) / "bar_volume.mesh";
  const fs::path scenePath = fs::path(ARAP_DATA_DIR) / "bar_volume.json";
  const RunResult asSurface =
      run("deform " + volume.string() + " --scene " + scenePath.string() + " -o " + path("bent.off").string());
  EXPECT_EQ(asSurface.exitCode, 2);
  EXPECT_NE(asSurface.err.find("bent.off: the extension '.off' is not a volume mesh format; a volume is written with "
                               "its tetrahedra"),
            std::string::npos)
      << asSurface.err;
  EXPECT_EQ(asSurface.err.find("Loading"), std::string::npos) << "refused after loading: " << asSurface.err;
  const RunResult asVolume =
      run("deform " + kDemoBar.string() + " --scene " + kDemoBarScene.string() + " -o " + path("bent.mesh").string());
  EXPECT_EQ(asVolume.exitCode, 2);
  EXPECT_NE(asVolume.err.find("bent.mesh: the extension '.mesh' is a volume mesh format; a surface is written as"),
            std::string::npos)
      << asVolume.err;
  EXPECT_FALSE(fs::exists(path("bent.off")));
  EXPECT_FALSE(fs::exists(path("bent.mesh")));
}

TEST_F(ArapCli, ReportNamesTheMeshTheSceneNamesAndKeepsItsKeysInOrder) {
  // No INPUT: the scene names the mesh, and the report names the file read.
  const RunResult result = run("deform --scene " + kDemoBarScene.string() + " -o " + path("out.off").string() +
                               " -q --report " + path("report.json").string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto report = nlohmann::ordered_json::parse(readText(path("report.json")));
  EXPECT_EQ(report["input"], readScene(kDemoBarScene).mesh->string());
  EXPECT_EQ(report["output"], path("out.off").string());
  // The keys scripts read, in the order the report has always written them.
  const std::vector<std::string> keys = {"input",
                                         "output",
                                         "vertices",
                                         "faces",
                                         "triangles",
                                         "tetrahedra",
                                         "iterations",
                                         "converged",
                                         "diagonal",
                                         "settled_distance",
                                         "energy",
                                         "max_step",
                                         "settled_distances",
                                         "contraction",
                                         "plain_step",
                                         "threads",
                                         "timings_ms",
                                         "iteration_timings_ms",
                                         "solver",
                                         "warnings",
                                         "free_vertices",
                                         "region_vertices",
                                         "domain_vertices"};
  std::vector<std::string> found;
  for (const auto& item : report.items()) found.push_back(item.key());
  EXPECT_EQ(found, keys);
  EXPECT_TRUE(report["region_vertices"].is_null());
  const double diagonal = boundingBoxDiagonal(readMesh(kDemoBar).mesh.positions);
  EXPECT_EQ(report["diagonal"].get<double>(), diagonal);
  // Converged: within the tolerance, a fraction of the diagonal.
  ASSERT_TRUE(report["converged"].get<bool>());
  EXPECT_LT(report["settled_distance"].get<double>(), SolverOptions{}.tolerance);
  EXPECT_EQ(report["settled_distance"], report["settled_distances"].back());
}

TEST_F(ArapCli, DeformsOnlyTheRegionAndSaysHowLargeItIs) {
  const LoadedMesh rest = readMesh(kDemoBar);
  const Scene demo = readScene(kDemoBarScene);
  const Positions& before = rest.mesh.positions;
  // The region: the upper half of the bar (the demo handle at its top); the lower half holds it.
  const double middle = (before.col(1).minCoeff() + before.col(1).maxCoeff()) / 2;
  nlohmann::json region = nlohmann::json::array();
  std::vector<int> outside;
  for (int v = 0; v < before.rows(); ++v) {
    if (before(v, 1) >= middle) {
      region.push_back(v);
    } else {
      outside.push_back(v);
    }
  }
  nlohmann::json scene = {{"handles", {{{"vertices", demo.constraints.handles[0].vertices},
                                        {"translate", {40, -20, 0}}}}},
                          {"region", region}};
  write("region.json", scene.dump());
  const RunResult result = run("deform " + kDemoBar.string() + " --scene " + path("region.json").string() + " -o " +
                               path("out.off").string() + " --report " + path("report.json").string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("in a region of " + std::to_string(region.size()) + " vertices (the solve works on "),
            std::string::npos)
      << result.err;
  const Positions after = readMesh(path("out.off")).mesh.positions;
  for (const int v : outside) ASSERT_TRUE(after.row(v) == before.row(v)) << "vertex " << v << " is outside the region";
  EXPECT_GT((after - before).rowwise().norm().maxCoeff(), 10.0);
  const auto report = nlohmann::json::parse(readText(path("report.json")));
  EXPECT_EQ(report["region_vertices"], region.size());
  EXPECT_LT(report["domain_vertices"].get<int>(), rest.mesh.vertexCount());
  EXPECT_GT(report["free_vertices"].get<int>(), 0);

  // A handle outside the region is refused, naming the scene, and nothing is written.
  scene["handles"][0]["vertices"].push_back(outside.front());
  write("outside.json", scene.dump());
  const RunResult refused = run("deform " + kDemoBar.string() + " --scene " + path("outside.json").string() +
                                " -o " + path("refused.off").string());
  EXPECT_EQ(refused.exitCode, 2) << refused.err;
  EXPECT_NE(refused.err.find("outside.json: handle group 0 lists vertex " + std::to_string(outside.front()) +
                             ", which is outside the region"),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(path("refused.off")));
}

TEST_F(ArapCli, DeformsASceneWhoseVerticesSelectorsChooseAndSaysWhatEachChose) {
  const Positions before = readMesh(kDemoBar).mesh.positions;
  // The bar is 150 tall in layers 7.5 apart: its lowest 10% (y <= 15) is the 5 x 5 bottom cap and two rings of 16.
  std::vector<int> bottom, top;
  for (int v = 0; v < before.rows(); ++v) {
    if (before(v, 1) <= 15) bottom.push_back(v);
    if (before(v, 1) >= 135) top.push_back(v);
  }
  ASSERT_EQ(bottom.size(), 57u);
  write("ends.json", "{\"mesh\": \"" + kDemoBar.string() + R"(", "fixed": {"lowest": 0.1},
        "handles": [ {"vertices": [{"highest": 0.1}], "translate": [40, 0, 0]} ]})");
  const RunResult result = run("deform --scene " + path("ends.json").string() + " -o " + path("out.off").string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("fixed: the lowest 10% along y chose 57 vertices.\n"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("handles[0].vertices: the highest 10% along y chose 57 vertices.\n"), std::string::npos)
      << result.err;
  const Positions after = readMesh(path("out.off")).mesh.positions;
  for (const int v : bottom) EXPECT_EQ(after.row(v), before.row(v)) << "fixed vertex " << v;
  for (const int v : top) {
    EXPECT_NEAR((after.row(v) - before.row(v) - Eigen::RowVector3d(40, 0, 0)).norm(), 0, 1e-12) << "handle " << v;
  }
  EXPECT_GT((after.row(177) - before.row(177)).norm(), 1.0);  // A free vertex between the ends (y = 105) bends.

  // A selector that chooses nothing is refused, naming the scene and the key, and nothing is written.
  write("none.json", R"({"fixed": {"sphere": {"center": [0, 1000, 0], "radius": 1}}})");
  const RunResult refused =
      run("deform " + kDemoBar.string() + " --scene " + path("none.json").string() + " -o " + path("no.off").string());
  EXPECT_EQ(refused.exitCode, 2) << refused.err;
  EXPECT_NE(refused.err.find("none.json: fixed: the sphere of radius 1 around (0, 1000, 0) chose no vertex"),
            std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(path("no.off")));
}

TEST_F(ArapCli, TheViewerResolvesASceneSelectorsBeforeItOpensItsWindow) {
#ifndef ARAP_WITH_VIEWER
  GTEST_SKIP() << "built without the viewer (-DARAP_BUILD_VIEWER=OFF).";
#endif
  // Without a display the viewer stops at its window (exit 4), after the scene was loaded and resolved.
  std::vector<std::pair<std::string, std::string>> displays;
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"}) {
    if (const char* value = std::getenv(name)) displays.emplace_back(name, value);
    ::unsetenv(name);
  }
  write("ends.json", R"({"fixed": {"lowest": 0.1}, "handles": [ {"vertices": {"highest": 0.1}} ]})");
  const RunResult loaded = run("view " + kDemoBar.string() + " --scene " + path("ends.json").string() + " -o " +
                               path("out.off").string());
  write("none.json", R"({"fixed": {"lowest": 0.1}, "handles": [ {"vertices": {"rings": 0, "around": [0, 0, 0]}},
                          {"vertices": {"box": {"min": [0, 500, 0], "max": [1, 501, 1]}}} ]})");
  const RunResult refused = run("view " + kDemoBar.string() + " --scene " + path("none.json").string() + " -o " +
                                path("out.off").string());
  for (const auto& [name, value] : displays) ::setenv(name.c_str(), value.c_str(), 1);
  EXPECT_EQ(loaded.exitCode, 4) << loaded.err;
  EXPECT_NE(loaded.err.find("cannot open a window"), std::string::npos) << loaded.err;
  EXPECT_EQ(refused.exitCode, 2) << refused.err;
  EXPECT_NE(refused.err.find("none.json: handles[1].vertices: the box from (0, 500, 0) to (1, 501, 1) chose no vertex"),
            std::string::npos)
      << refused.err;
}

TEST_F(ArapCli, ReplaysABakedSceneAsTheChainOfEditsItRecords) {
  const LoadedMesh rest = readMesh(kDemoBar);
  const Scene demo = readScene(kDemoBarScene);
  // The demo's edit, baked; then its handle moved again from there.
  nlohmann::json stage = {{"fixed", demo.constraints.stable},
                          {"handles", {{{"vertices", demo.constraints.handles[0].vertices},
                                        {"translate", {40, -20, 0}}}}}};
  nlohmann::json scene = {{"baked", {stage}},
                          {"fixed", demo.constraints.stable},
                          {"handles", {{{"vertices", demo.constraints.handles[0].vertices},
                                        {"translate", {0, 0, 30}}}}},
                          {"solver", {{"tolerance", 1e-7}}}};
  write("chain.json", scene.dump());
  const RunResult result = run("deform " + kDemoBar.string() + " --scene " + path("chain.json").string() + " -o " +
                               path("out.off").string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_NE(result.err.find("Replayed and baked the scene's 1 earlier edit in "), std::string::npos) << result.err;
  const Scene read = readScene(path("chain.json"));
  SolverOptions options;
  read.solver.applyTo(options);
  ArapSolver solver(rest.mesh.positions, rest.mesh.triangles, options);
  solver.setConstraints(read.baked[0]);
  solver.solve();
  solver.bake();
  solver.setConstraints(read.constraints);
  solver.solve();
  const Positions out = readMesh(path("out.off")).mesh.positions;
  const double diagonal = boundingBoxDiagonal(rest.mesh.positions);
  EXPECT_LT((out - solver.positions()).rowwise().norm().maxCoeff(), 1e-9 * diagonal);
  EXPECT_GT((out - rest.mesh.positions).rowwise().norm().maxCoeff(), 0.1 * diagonal);
}

TEST_F(ArapCli, QuietPrintsNothingOnSuccess) {
  const RunResult result = run("deform --scene " + kDemoBarScene.string() + " -o " + path("out.obj").string() + " -q");
  EXPECT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.out, "");
  EXPECT_EQ(result.err, "");
  EXPECT_TRUE(fs::exists(path("out.obj")));
}

TEST_F(ArapCli, UsageErrorsExitWithOne) {
  EXPECT_EQ(run("deform " + kDemoBar.string() + " --scene " + kDemoBarScene.string()).exitCode, 1);  // No -o.
  EXPECT_EQ(run("deform " + kDemoBar.string() + " -o " + path("x.off").string()).exitCode, 1);  // No constraints.
  const RunResult badBackend = run("deform --scene " + kDemoBarScene.string() + " -o " + path("x.off").string() +
                                   " --backend qr");
  EXPECT_EQ(badBackend.exitCode, 1);
  EXPECT_NE(badBackend.err.find("unknown backend \"qr\"; expected cholesky or lu"), std::string::npos)
      << badBackend.err;
  const RunResult badCap = run("deform --scene " + kDemoBarScene.string() + " -o " + path("x.off").string() +
                               " --max-iterations 2.5");
  EXPECT_EQ(badCap.exitCode, 1);
  EXPECT_NE(badCap.err.find("expected an integer >= 0"), std::string::npos) << badCap.err;
  EXPECT_EQ(run("frobnicate").exitCode, 1);
  EXPECT_FALSE(fs::exists(path("x.off")));
}

TEST_F(ArapCli, ABadMeshExitsWithTwoNamingTheFileAndCreatesNoOutput) {
  write("broken.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  const RunResult result = run("deform " + path("broken.off").string() + " --scene " + kDemoBarScene.string() +
                               " -o " + path("out.off").string());
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("broken.off"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("line 6"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(path("out.off")));
}

TEST_F(ArapCli, ABadSceneExitsWithTwoAndLeavesAnExistingOutputUntouched) {
  write("scene.json", R"({ "fixed": [0, 1], "handles": [ { "vertices": [100000], "translate": [1, 0, 0] } ] })");
  write("out.off", "previous result");
  const RunResult result = run("deform " + kDemoBar.string() + " --scene " + path("scene.json").string() + " -o " +
                               path("out.off").string());
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("scene.json"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("100000"), std::string::npos) << result.err;
  EXPECT_EQ(readText(path("out.off")), "previous result");
}

TEST_F(ArapCli, RefusesToOverwriteTheInputUnlessForced) {
  fs::copy_file(kDemoBar, path("bar.off"));
  const std::string original = readText(path("bar.off"));
  const std::string arguments =
      "deform " + path("bar.off").string() + " --scene " + kDemoBarScene.string() + " -o " + path("bar.off").string();
  const RunResult refused = run(arguments);
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_EQ(readText(path("bar.off")), original);
  EXPECT_EQ(run(arguments + " --force -q").exitCode, 0);
  EXPECT_NE(readText(path("bar.off")), original);
}

// The viewer refuses before it opens a window (so without a display too): saving would replace the input.
TEST_F(ArapCli, TheViewerRefusesToSaveOverItsInputUnlessForced) {
#ifndef ARAP_WITH_VIEWER
  GTEST_SKIP() << "built without the viewer (-DARAP_BUILD_VIEWER=OFF).";
#endif
  fs::copy_file(kDemoBar, path("bar.off"));
  const std::string original = readText(path("bar.off"));
  const RunResult refused = run("view " + path("bar.off").string() + " -o " + path("./bar.off").string());
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_NE(refused.err.find("it is the input file"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_EQ(readText(path("bar.off")), original);
}

TEST_F(ArapCli, AnUnwritableOutputExitsWithTwo) {
  const RunResult result = run("deform --scene " + kDemoBarScene.string() + " -o " +
                               path("no/such/folder/out.off").string() + " -q");
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("out.off"), std::string::npos) << result.err;
}

// A full disk, as the process sees it: files may grow to 4 KiB only (RLIMIT_FSIZE, with SIGXFSZ ignored so the
// write fails with EFBIG instead of killing the process). The bar's result needs about 20 KB.
TEST_F(ArapCli, AWriteThatRunsOutOfSpaceKeepsThePreviousFileAndLeavesNoTemporaryFile) {
  const std::string previous = "the previous result\n";
  write("out.off", previous);
  const RunResult result = run("deform --scene " + kDemoBarScene.string() + " -o " + path("out.off").string() +
                               " -q");
  ASSERT_EQ(result.exitCode, 0) << "without the limit the same command succeeds: " << result.err;
  write("out.off", previous);
  const std::string limited = "sh -c 'trap \"\" XFSZ; ulimit -f 4; exec " + std::string(ARAP_EXECUTABLE) +
                              " deform --scene " + kDemoBarScene.string() + " -o " + path("out.off").string() +
                              " -q' > " + path("stdout.txt").string() + " 2> " + path("stderr.txt").string();
  const int status = std::system(limited.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string err = readText(path("stderr.txt"));
  EXPECT_NE(err.find("out.off"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "one sentence: " << err;
  EXPECT_EQ(readText(path("out.off")), previous);
  for (const auto& entry : fs::directory_iterator(folder_)) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name == "out.off" || name == "stdout.txt" || name == "stderr.txt") << "left behind: " << name;
  }
}

TEST_F(ArapCli, AnObjComesBackWholeWithItsTextureCoordinatesMaterialsAndQuads) {
  // The top of the textured cube of quads lifted: the output, in another folder, is the input with its vertices
  // moved, every vt, f, g, s and usemtl statement in its place and the material library still found.
  const fs::path input = fs::path(ARAP_TEST_DATA_DIR) / "meshes" / "round_trip" / "textured_quads.obj";
  write("lift.json", "{\"fixed\": [0, 1, 2, 3], \"handles\": [{\"vertices\": [4, 5, 6, 7], \"translate\": [0, 0, 0.5]}]}");
  fs::create_directories(path("out"));
  const RunResult result =
      run("deform " + input.string() + " --scene " + path("lift.json").string() + " -o " + path("out/cube.obj").string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.err.find("warning"), std::string::npos) << result.err;
  const LoadedMesh before = readMesh(input), after = readMesh(path("out/cube.obj"));
  EXPECT_TRUE(after.warnings.empty()) << after.warnings.front();
  EXPECT_EQ(after.mesh.faceStarts, before.mesh.faceStarts);
  EXPECT_EQ(after.mesh.cornerTexCoords, before.mesh.cornerTexCoords);
  EXPECT_EQ(after.mesh.texCoords, before.mesh.texCoords);
  EXPECT_EQ(after.mesh.faceMaterials, before.mesh.faceMaterials);
  EXPECT_EQ(after.mesh.materials.size(), 2u);
  for (int v = 4; v < 8; ++v) {
    EXPECT_DOUBLE_EQ(after.mesh.positions(v, 2), before.mesh.positions(v, 2) + 0.5) << "handle vertex " << v;
  }

  const RunResult converted =
      run("deform " + input.string() + " --scene " + path("lift.json").string() + " -o " + path("cube.off").string());
  ASSERT_EQ(converted.exitCode, 0) << converted.err;
  EXPECT_NE(converted.err.find("warning: " + path("cube.off").string() + ": the .off output drops 4 texture coordinates"),
            std::string::npos)
      << converted.err;
}

TEST_F(ArapCli, ATexturedSpotWrittenToAnotherFolderCarriesItsLibraryAndTextureBesideIt) {
  // MeshLab resolves a texture against the OBJ's folder and trimesh follows no '..': the output names a library of
  // its own, beside it, and the texture is copied there; a PLY names the same texture in its header.
  ARAP_REQUIRE_SHARED_MESH(spot, "spot_textured.obj");
  const fs::path shared = fs::path(spot).parent_path();
  write("lift.json", "{\"fixed\": [0, 1, 2], \"handles\": [{\"vertices\": [100, 101], \"translate\": [0, 0.02, 0]}]}");
  fs::create_directories(path("out"));
  for (const char* name : {"spot_def.obj", "spot_def.ply"}) {
    const RunResult result = run("deform " + spot + " --scene " + path("lift.json").string() + " -o " +
                                 (path("out") / name).string());
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(result.err.find("does not exist"), std::string::npos) << "no missing texture: " << result.err;
  }
  std::istringstream obj(readText(path("out/spot_def.obj")));
  std::string line;
  while (std::getline(obj, line) && line.rfind("mtllib", 0) != 0) {
  }
  EXPECT_EQ(line, "mtllib spot_def.mtl");
  EXPECT_EQ(readText(path("out/spot_def.mtl")), readText(shared / "spot.mtl"));
  EXPECT_EQ(readText(path("out/spot_texture.png")), readText(shared / "spot_texture.png"));
  const std::string ply = readText(path("out/spot_def.ply"));
  EXPECT_NE(ply.substr(0, ply.find("end_header")).find("\ncomment TextureFile spot_texture.png\n"), std::string::npos);
  const LoadedMesh reread = readMesh(path("out/spot_def.obj")), converted = readMesh(path("out/spot_def.ply"));
  EXPECT_TRUE(reread.warnings.empty()) << reread.warnings.front();
  ASSERT_EQ(reread.mesh.materials.size(), 1u);
  EXPECT_TRUE(fs::equivalent(reread.mesh.materials[0].diffuseTexture, path("out/spot_texture.png")));
  EXPECT_EQ(converted.mesh.cornerTexCoords.size(), reread.mesh.cornerTexCoords.size());
}

TEST_F(ArapCli, AnOutputFormatItCannotWriteIsRefusedBeforeAnyWork) {
  const RunResult result = run("deform --scene " + kDemoBarScene.string() + " -o " + path("out.xyz").string());
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("out.xyz"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find(".off, .obj, .ply or .stl"), std::string::npos) << result.err;
  EXPECT_EQ(result.err.find("Loading"), std::string::npos) << "the mesh was loaded before the output was checked";
}

TEST_F(ArapCli, ADirectoryAsInputIsNamedAsADirectory) {
  const RunResult result = run("deform " + folder_.string() + " --scene " + kDemoBarScene.string() + " -o " +
                               path("out.off").string());
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.err.find("directory"), std::string::npos) << result.err;
}

TEST_F(ArapCli, SaysHowFarFromSettledItStoppedOrThatItDoesNotKnowYet) {
  // Five accelerated iterations give the solver no estimate yet; thirty do; one plain iteration does.
  const std::string deform = "deform --scene " + kDemoBarScene.string() + " -o " + path("out.off").string();
  const RunResult early = run(deform + " --max-iterations 5");
  ASSERT_EQ(early.exitCode, 0) << early.err;
  EXPECT_NE(early.err.find("stopped at the cap of 5 iterations, not yet known how far from the settled shape "
                           "(asked for 0.0001)"),
            std::string::npos)
      << early.err;
  const RunResult later = run(deform + " --max-iterations 30");
  ASSERT_EQ(later.exitCode, 0) << later.err;
  EXPECT_NE(later.err.find("stopped at the cap of 30 iterations, about "), std::string::npos) << later.err;
  EXPECT_NE(later.err.find(" of the diagonal from the settled shape (asked for 0.0001)"), std::string::npos)
      << later.err;
  const RunResult one = run(deform + " --max-iterations 1 --tolerance 0 --acceleration none");
  ASSERT_EQ(one.exitCode, 0) << one.err;
  EXPECT_NE(one.err.find("Ran the one iteration asked for in "), std::string::npos) << one.err;
  for (const RunResult* result : {&early, &later, &one}) {
    EXPECT_EQ(result->err.find("about unknown"), std::string::npos) << result->err;
  }
}

TEST_F(ArapCli, OptionsOverrideTheSceneSolverSettings) {
  const RunResult result = run("deform --scene " + kDemoBarScene.string() + " -o " + path("out.off").string() +
                               " --max-iterations 3 --tolerance 0 --backend lu --weights uniform --energy spokes "
                               "--acceleration none -q --report " + path("report.json").string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto report = nlohmann::json::parse(readText(path("report.json")));
  EXPECT_EQ(report["iterations"], 3);
  EXPECT_EQ(report["solver"]["max_iterations"], 3);
  EXPECT_EQ(report["solver"]["tolerance"], 0);
  EXPECT_EQ(report["solver"]["backend"], "lu");
  EXPECT_EQ(report["solver"]["weights"], "uniform");
  EXPECT_EQ(report["solver"]["energy"], "spokes");
  EXPECT_EQ(report["solver"]["acceleration"], "none");
}

// The elements energy keeps a flat mesh moved in its plane flat, and says that it leaves folds free once the mesh
// leaves its plane.
TEST_F(ArapCli, TheElementsEnergyWarnsOnlyWhenTheMeshLeavesItsPlane) {
  const std::string grid = (fs::path(ARAP_DATA_DIR) / "grid.off").string();
  const nlohmann::json demo = nlohmann::json::parse(readText(fs::path(ARAP_DATA_DIR) / "grid.json"));
  nlohmann::json inPlane = demo;
  inPlane["mesh"] = grid;
  inPlane["handles"][0]["translate"] = {3.0, 1.0, 0.0};
  inPlane["handles"][0]["rotate"] = {{"axis", {0.0, 0.0, 1.0}}, {"degrees", 30.0}};
  write("in_plane.json", inPlane.dump());
  const RunResult flat = run("deform --scene " + path("in_plane.json").string() + " --energy elements -o " +
                             path("flat.off").string());
  ASSERT_EQ(flat.exitCode, 0) << flat.err;
  EXPECT_EQ(flat.err.find("elements energy"), std::string::npos) << flat.err;
  const LoadedMesh result = readMesh(path("flat.off"));
  EXPECT_LT(result.mesh.positions.col(2).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((result.mesh.positions - readMesh(grid).mesh.positions).cwiseAbs().maxCoeff(), 1.0);

  const RunResult lifted = run("deform --scene " + (fs::path(ARAP_DATA_DIR) / "grid.json").string() +
                               " --energy elements -o " + path("lifted.off").string());
  ASSERT_EQ(lifted.exitCode, 0) << lifted.err;
  EXPECT_NE(lifted.err.find("The elements energy fits each triangle on its own"), std::string::npos) << lifted.err;
}

// The survey's cactus with the smoothed rotations, as CGAL's example bends it: the plain iteration stops at the cap
// of 1,000 far from settled (and says so); the default acceleration settles it well within the cap, silently.
TEST_F(ArapCli, SettlesTheSmoothedRotationsOnTheSurveysCactusWithTheDefaults) {
  ARAP_REQUIRE_SHARED_MESH(cactus, "survey_cactus.off");
  const std::string base = cactus.substr(0, cactus.size() - 4);
  const std::string problem =
      "deform " + cactus + " --sel " + base + ".sel --def " + base + ".def --energy smoothed-rotations";
  const RunResult accelerated =
      run(problem + " -o " + path("accelerated.off").string() + " --report " + path("accelerated.json").string());
  ASSERT_EQ(accelerated.exitCode, 0) << accelerated.err;
  EXPECT_EQ(accelerated.err.find("warning"), std::string::npos) << accelerated.err;
  EXPECT_NE(accelerated.err.find("Settled to"), std::string::npos) << accelerated.err;
  const auto report = nlohmann::json::parse(readText(path("accelerated.json")));
  EXPECT_TRUE(report["converged"].get<bool>());
  EXPECT_LT(report["iterations"].get<int>(), 500);
  int mixed = 0;
  for (const auto& plain : report["plain_step"]) mixed += plain.get<bool>() ? 0 : 1;
  EXPECT_GT(mixed, report["iterations"].get<int>() / 2);

  const RunResult plain = run(problem + " --acceleration none -o " + path("plain.off").string());
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  EXPECT_NE(plain.err.find("stopped at the cap of 1000 iterations"), std::string::npos) << plain.err;
}

TEST_F(ArapCli, BendsThePapersBarWithEnergyNeverRisingAndHandlesLandingExactly) {
  ARAP_REQUIRE_SHARED_MESH(bar, "bar2.off");
  const Positions rest = readMesh(bar).mesh.positions;
  Scene scene;
  HandleGroup handle;
  for (int v = 0; v < rest.rows(); ++v) {
    if (rest(v, 1) < 8) scene.constraints.stable.push_back(v);
    if (rest(v, 1) > 140) handle.vertices.push_back(v);
  }
  handle.motion.translation = Eigen::Vector3d(75, -90, 0);
  scene.constraints.handles.push_back(handle);
  writeScene(path("bar2.json"), scene);
  const RunResult result = run("deform " + bar + " --scene " + path("bar2.json").string() + " -o " +
                               path("out.off").string() + " --tolerance 0 --max-iterations 50 -q --report " +
                               path("report.json").string());
  ASSERT_EQ(result.exitCode, 0) << result.err;
  const auto report = nlohmann::json::parse(readText(path("report.json")));
  const auto& energy = report["energy"];
  ASSERT_EQ(energy.size(), 50u);
  // Never rising, to round-off (the line search takes "equal to 1e-12" as equal).
  for (std::size_t k = 1; k < energy.size(); ++k) {
    const double previous = energy[k - 1].get<double>();
    EXPECT_LE(energy[k].get<double>(), previous + 1e-12 * std::abs(previous)) << "iteration " << k + 1;
  }
  const Positions after = readMesh(path("out.off")).mesh.positions;
  for (const int v : handle.vertices) {
    EXPECT_EQ(after.row(v), rest.row(v) + Eigen::RowVector3d(75, -90, 0)) << "handle vertex " << v;
  }
  for (const int v : scene.constraints.stable) EXPECT_EQ(after.row(v), rest.row(v)) << "stable vertex " << v;
}

TEST_F(ArapCli, SolvesTheFourSurveyBenchmarksWithNoNaN) {
  for (const std::string name : {"bar", "cactus", "cylinder", "plane"}) {
    ARAP_REQUIRE_SHARED_MESH(mesh, "survey_" + name + ".off");
    const std::string base = mesh.substr(0, mesh.size() - 4);
    const RunResult result = run("deform " + mesh + " --sel " + base + ".sel --def " + base + ".def -o " +
                                 path(name + ".off").string() + " -q --tolerance 1e-3 --report " +
                                 path(name + ".json").string());
    ASSERT_EQ(result.exitCode, 0) << name << ": " << result.err;
    const auto report = nlohmann::json::parse(readText(path(name + ".json")));
    EXPECT_TRUE(report["converged"].get<bool>()) << name;
    for (const auto& e : report["energy"]) EXPECT_TRUE(std::isfinite(e.get<double>())) << name;
    EXPECT_TRUE(readMesh(path(name + ".off")).mesh.positions.allFinite()) << name;
  }
}

// The manual page: written from the program's own options (each --help line's option is there, escaped as roff
// wants), with the viewer's keys, hidden from --help, and read by groff without a warning.
TEST_F(ArapCli, ManPageDocumentsEveryOptionAndRendersCleanly) {
  const RunResult page = run("--man");
  ASSERT_EQ(page.exitCode, 0) << page.err;
  EXPECT_EQ(page.out.rfind(".TH ARAP 1 ", 0), 0u);
  for (const std::string section : {"NAME", "SYNOPSIS", "DESCRIPTION", "COMMANDS", "SCENE FILES", "EXIT STATUS",
                                    "ENVIRONMENT", "EXAMPLES"}) {
    EXPECT_NE(page.out.find("\n.SH " + section + "\n"), std::string::npos) << section;
  }
  std::vector<std::string> commands = {"deform"};
#ifdef ARAP_WITH_VIEWER
  commands.push_back("view");
  EXPECT_NE(page.out.find(".B Ctrl+Shift+S\nsave the scene (JSON)"), std::string::npos);
#endif
  for (const std::string& command : commands) {
    const RunResult help = run(command + " --help");
    std::istringstream lines(help.out);
    int options = 0;
    for (std::string line; std::getline(lines, line);) {
      const auto at = line.find("--");
      if (line.rfind("  -", 0) != 0 || at == std::string::npos) continue;
      const std::string name = line.substr(at, line.find_first_of(" ,", at) - at);
      std::string roff;  // As roff writes an option: every hyphen a minus sign.
      for (const char c : name) roff += c == '-' ? std::string("\\-") : std::string(1, c);
      EXPECT_NE(page.out.find("\\fB" + roff + "\\fR"), std::string::npos) << command << " " << name;
      ++options;
    }
    EXPECT_GE(options, 4) << command;
  }
  EXPECT_EQ(run("--help").out.find("--man"), std::string::npos);
  write("arap.1", page.out);
  if (std::system("command -v groff > /dev/null") != 0) GTEST_SKIP() << "groff is not installed: not rendered.";
  const std::string groff = "groff -k -man -Tutf8 -ww -z \"" + path("arap.1").string() + "\" 2> \"" +
                            path("groff.txt").string() + "\"";
  EXPECT_EQ(std::system(groff.c_str()), 0);
  EXPECT_EQ(readText(path("groff.txt")), "") << "groff's warnings";
}

// docs/cli.md's table of solver settings (ARAP_README_PATH) is the settings table itself: its row for each setting,
// as this test writes it, must be there word for word (copy the rows from a failure's message after changing a
// setting).
TEST(Readme, ListsEverySolverSettingAsTheProgramDefinesIt) {
  const std::string readme = readText(ARAP_README_PATH);
  for (const SolverSetting& setting : solverSettings()) {
    std::string placeholder = setting.placeholder();
    for (std::size_t at = placeholder.find('|'); at != std::string::npos; at = placeholder.find('|', at + 2)) {
      placeholder.replace(at, 1, "\\|");  // A bar inside a markdown table cell.
    }
    const std::string row = "| `" + setting.flag() + " " + placeholder + "` | " + std::string(setting.summary) +
                            " | " + setting.defaultValue() + " |";
    EXPECT_NE(readme.find(row + "\n"), std::string::npos) << ARAP_README_PATH << " lacks this row:\n" << row;
  }
}

}  // namespace
}  // namespace arap
