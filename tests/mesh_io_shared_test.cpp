#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "arap/mesh_io.h"
#include "mesh_io_expectations.h"

namespace arap {
namespace {

/// A shared mesh and its vertex and face counts as given in ../shared/data/meshes/SOURCES.md.
struct SharedMesh {
  const char* name;
  int vertices;
  int faces;
};

void PrintTo(const SharedMesh& mesh, std::ostream* out) { *out << mesh.name; }

const SharedMesh kSharedMeshes[] = {
    {"bar3.off", 120, 216},          {"bar2.off", 338, 672},
    {"square_21.off", 441, 800},     {"square_21_spikes.off", 441, 800},
    {"cylinder_small.off", 600, 1160}, {"cactus_small.off", 620, 1236},
    {"bar1.off", 722, 1440},         {"armadillo_1k.off", 864, 1724},
    {"cactus_highres.off", 1856, 3708}, {"dino.off", 14070, 28136},
    {"survey_cylinder.off", 4802, 9600}, {"survey_cylinder_laplacian.off", 4802, 9600},
    {"survey_cactus.off", 5261, 10518}, {"survey_cactus_laplacian.off", 5261, 10518},
    {"survey_bar.off", 6084, 12106}, {"survey_bar_laplacian.off", 6084, 12106},
    {"survey_plane.off", 40401, 80000}, {"survey_plane_laplacian.off", 40401, 80000},
    {"decimated-knight.off", 502, 1000}, {"bunny_3k.off", 3485, 6966},
    {"fertility_4k.off", 4494, 9000}, {"decimated-max.obj", 5272, 10540},
    {"cheburashka_7k.off", 6669, 13334}, {"camelhead_11k.off", 11381, 22704},
    {"beetle_20k.off", 19887, 38656}, {"armadillo_43k.obj", 43243, 86482},
    {"spot.obj", 2930, 5856},        {"bunny_36k.obj", 35947, 69451},
    {"igea_134k.off", 134345, 268686}, {"armadillo_15k.obj", 14587, 29170},
    {"koala_50k.obj", 49999, 99994}, {"bob.obj", 5344, 10688},
};

class SharedMeshTest : public testing::TestWithParam<SharedMesh> {};

TEST_P(SharedMeshTest, LoadsWithTheCountsOfSourcesMdAndNoZeroAreaOrNonManifoldComplaint) {
  ARAP_REQUIRE_SHARED_MESH(path, GetParam().name);
  const LoadedMesh loaded = readMesh(path);
  EXPECT_EQ(static_cast<int>(loaded.mesh.vertexCount()), GetParam().vertices);
  EXPECT_EQ(static_cast<int>(loaded.mesh.triangleCount()), GetParam().faces);
  // SOURCES.md: every file is all triangles with 0 zero-area triangles.
  EXPECT_TRUE(loaded.notices.empty());
  for (const auto& warning : loaded.warnings) {
    EXPECT_EQ(warning.find("zero area"), std::string::npos) << warning;
    EXPECT_NE(warning.find(GetParam().name), std::string::npos) << warning;
  }
  // Only bunny_36k has unreferenced vertices.
  const bool warnsUnreferenced = std::any_of(loaded.warnings.begin(), loaded.warnings.end(), [](const std::string& w) {
    return w.find("not used by any face") != std::string::npos;
  });
  EXPECT_EQ(warnsUnreferenced, std::string(GetParam().name) == "bunny_36k.obj");
}

INSTANTIATE_TEST_SUITE_P(ReadMesh, SharedMeshTest, testing::ValuesIn(kSharedMeshes),
                         [](const testing::TestParamInfo<SharedMesh>& param) {
                           std::string name = param.param.name;
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

TEST(ReadMesh, WarnsAbout1113UnreferencedVerticesOfTheStanfordBunnyAndStillLoadsIt) {
  ARAP_REQUIRE_SHARED_MESH(path, "bunny_36k.obj");
  const LoadedMesh loaded = readMesh(path);
  const bool warned = std::any_of(loaded.warnings.begin(), loaded.warnings.end(), [](const std::string& warning) {
    return warning.find("1113 of 35947 vertices are not used by any face") != std::string::npos;
  });
  EXPECT_TRUE(warned);
}

TEST(ReadMesh, ReadsTheCrlfCamelheadExactlyAsItsLfSpelling) {
  ARAP_REQUIRE_SHARED_MESH(path, "camelhead_11k.off");
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_NE(text.find("\r\n"), std::string::npos) << "camelhead_11k.off was expected to have CRLF endings";
  text.erase(std::remove(text.begin(), text.end(), '\r'), text.end());
  const auto lfPath = std::filesystem::temp_directory_path() / ("arap_camelhead_lf_" + std::to_string(::getpid()) + ".off");
  std::ofstream(lfPath, std::ios::binary) << text;
  const LoadedMesh crlf = readMesh(path);
  const LoadedMesh lf = readMesh(lfPath);
  std::filesystem::remove(lfPath);
  EXPECT_EQ(crlf.mesh.positions, lf.mesh.positions);
  EXPECT_EQ(crlf.mesh.triangles, lf.mesh.triangles);
  // The first vertex line is "-0.105873 0.121359 0.0271172 \r": the CR must not leak into the last coordinate.
  EXPECT_EQ(crlf.mesh.positions.row(0), Eigen::RowVector3d(-0.105873, 0.121359, 0.0271172));
  // SOURCES.md: one boundary loop of 56 edges.
  EXPECT_EQ(test::boundaryHalfedgeCount(crlf.mesh), 56);
}

}  // namespace
}  // namespace arap
