#include "arap/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "arap/errors.h"
#include "test_support.h"

namespace arap {
namespace {

using test::TemporaryFolder;

std::string contents(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Names of the entries of `folder`, so that a leftover temporary file shows up in the failure message.
std::vector<std::string> entries(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

TEST(WriteFileAtomically, ReplacesThePreviousFileAndLeavesNoTemporaryFile) {
  const TemporaryFolder folder;
  const auto target = folder.path() / "result.off";
  writeText(target, "old");
  writeText(target, "new");
  EXPECT_EQ(contents(target), "new");
  EXPECT_EQ(entries(folder.path()), std::vector<std::string>{"result.off"});
}

TEST(WriteFileAtomically, LeavesThePreviousFileIntactWhenTheCallbackThrows) {
  const TemporaryFolder folder;
  const auto target = folder.path() / "result.off";
  writeText(target, "previous");
  EXPECT_THROW(writeFileAtomically(target,
                                   [](std::ostream& out) {
                                     out << "half a fi";
                                     throw std::runtime_error("interrupted");
                                   }),
               std::runtime_error);
  EXPECT_EQ(contents(target), "previous");
  EXPECT_EQ(entries(folder.path()), std::vector<std::string>{"result.off"});
}

TEST(WriteFileAtomically, RefusesADirectoryAsTheTargetAndLeavesItAlone) {
  const TemporaryFolder folder;
  const auto target = folder.path() / "taken.off";
  std::filesystem::create_directory(target);
  writeText(target / "inside.txt", "kept");
  try {
    writeText(target, "new");
    FAIL() << "writing over a directory should have been refused";
  } catch (const OutputError& error) {
    EXPECT_NE(std::string(error.what()).find("taken.off"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("directory"), std::string::npos) << error.what();
  }
  EXPECT_TRUE(std::filesystem::is_directory(target));
  EXPECT_EQ(contents(target / "inside.txt"), "kept");
  EXPECT_EQ(entries(folder.path()), std::vector<std::string>{"taken.off"});
}

TEST(WriteFileAtomically, RefusesAMissingFolderNamingTheTarget) {
  const TemporaryFolder folder;
  const auto target = folder.path() / "missing" / "result.off";
  try {
    writeText(target, "new");
    FAIL() << "writing into a missing folder should have been refused";
  } catch (const OutputError& error) {
    EXPECT_NE(std::string(error.what()).find(target.string()), std::string::npos) << error.what();
  }
  EXPECT_TRUE(entries(folder.path()).empty());
}

TEST(RefuseToOverwriteInput, RefusesTheInputPathUnderAnySpellingUnlessForced) {
  const TemporaryFolder folder;
  std::filesystem::create_directory(folder.path() / "x");
  const auto input = folder.path() / "x.off";
  writeText(input, "OFF");
  const auto sameFile = folder.path() / "x" / ".." / "x.off";
  EXPECT_THROW(refuseToOverwriteInput(input, input, false), OutputError);
  EXPECT_THROW(refuseToOverwriteInput(sameFile, input, false), OutputError);
  EXPECT_NO_THROW(refuseToOverwriteInput(sameFile, input, true));
  EXPECT_NO_THROW(refuseToOverwriteInput(folder.path() / "other.off", input, false));
  try {
    refuseToOverwriteInput(sameFile, input, false);
  } catch (const OutputError& error) {
    EXPECT_NE(std::string(error.what()).find("--force"), std::string::npos) << error.what();
  }
}

TEST(RefuseToOverwriteInput, RefusesARelativeSpellingFromTheWorkingDirectory) {
  const TemporaryFolder folder;
  std::filesystem::create_directory(folder.path() / "x");
  const auto input = folder.path() / "x.off";
  writeText(input, "OFF");
  const auto previous = std::filesystem::current_path();
  std::filesystem::current_path(folder.path());
  EXPECT_THROW(refuseToOverwriteInput("./x/../x.off", input, false), OutputError);
  EXPECT_NO_THROW(refuseToOverwriteInput("./x/../x.off", input, true));
  std::filesystem::current_path(previous);
}

}  // namespace
}  // namespace arap
