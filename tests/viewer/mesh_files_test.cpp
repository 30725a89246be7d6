// Recent meshes and the file browser's folder listing.

#include "mesh_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace arap::viewer {
namespace {

namespace fs = std::filesystem;

class MeshFilesTest : public ::testing::Test {
 protected:
  fs::path folder = fs::temp_directory_path() / ("arap_mesh_files_" + std::to_string(::getpid()));
  void SetUp() override {
    fs::remove_all(folder);
    fs::create_directories(folder / "sub");
    fs::create_directories(folder / ".hidden");
    for (const char* name : {"b.off", "A.OBJ", "c.ply", "d.stl", "notes.txt", ".e.off"}) std::ofstream(folder / name);
  }
  void TearDown() override { fs::remove_all(folder); }
};

TEST_F(MeshFilesTest, ListsSubFoldersAndMeshFilesByName) {
  const FolderListing listing = listFolder(folder);
  EXPECT_TRUE(listing.error.empty()) << listing.error;
  ASSERT_EQ(listing.folders.size(), 1u);
  EXPECT_EQ(listing.folders[0].filename(), "sub");
  std::vector<std::string> names;
  for (const auto& mesh : listing.meshes) names.push_back(mesh.filename().string());
  EXPECT_EQ(names, (std::vector<std::string>{"A.OBJ", "b.off", "c.ply", "d.stl"}));
  EXPECT_EQ(listFolder("").folder, fs::current_path());
  const FolderListing missing = listFolder(folder / "no_such_folder");
  EXPECT_NE(missing.error.find("Cannot read the folder"), std::string::npos) << missing.error;
  EXPECT_NE(missing.error.find("no_such_folder"), std::string::npos) << missing.error;
}

TEST_F(MeshFilesTest, RecentFilesAreNewestFirstOnceEachAndKeptBetweenSessions) {
  const fs::path store = folder / "config" / "arap" / "recent_meshes.txt";
  {
    RecentFiles recent(store);
    EXPECT_TRUE(recent.files().empty());
    EXPECT_EQ(recent.add(folder / "b.off"), "");
    EXPECT_EQ(recent.add(folder / "c.ply"), "");
    EXPECT_EQ(recent.add(folder / "sub" / ".." / "b.off"), "");  // The same file again: moves to the front.
    ASSERT_EQ(recent.files().size(), 2u);
    EXPECT_EQ(recent.files()[0], folder / "b.off");
  }
  fs::remove(folder / "c.ply");  // Gone since: dropped when read back.
  const RecentFiles again(store);
  ASSERT_EQ(again.files().size(), 1u);
  EXPECT_EQ(again.files()[0], folder / "b.off");

  RecentFiles many(store);
  for (int i = 0; i < 15; ++i) {
    std::ofstream(folder / ("m" + std::to_string(i) + ".off"));
    many.add(folder / ("m" + std::to_string(i) + ".off"));
  }
  EXPECT_EQ(many.files().size(), RecentFiles::kLimit);
  EXPECT_EQ(many.files()[0].filename(), "m14.off");
  // A store that cannot be written says so, and the list still works.
  std::ofstream(folder / "blocker");
  RecentFiles blocked(folder / "blocker" / "recent.txt");
  EXPECT_NE(blocked.add(folder / "b.off").find("not saved"), std::string::npos);
  EXPECT_EQ(blocked.files().size(), 1u);
}

TEST(MeshFiles, KnowsTheFormatsItCanOpen) {
  EXPECT_TRUE(isMeshFile("x/y.Off"));
  EXPECT_TRUE(isMeshFile("spot.obj"));
  EXPECT_TRUE(isMeshFile("bar_volume.mesh"));
  EXPECT_TRUE(isMeshFile("bar.MSH"));
  EXPECT_TRUE(isMeshFile("bar.node"));
  EXPECT_TRUE(isMeshFile("bar.ele"));
  EXPECT_FALSE(isMeshFile("spot.mtl"));
  EXPECT_FALSE(isMeshFile("off"));
}

}  // namespace
}  // namespace arap::viewer
