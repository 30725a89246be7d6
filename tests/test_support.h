#pragma once
/// Paths to test fixtures and to the shared meshes beside the checkout, for the test executables.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <random>
#include <string>

#include "arap/errors.h"

namespace arap::test {

/// Path of a fixture in tests/data.
inline std::string fixturePath(const std::string& name) { return std::string(ARAP_TEST_DATA_DIR) + "/" + name; }

/// Path of a mesh in ../shared/data/meshes (or $ARAP_SHARED_MESHES), or nullopt when it is not there.
inline std::optional<std::string> sharedMeshPath(const std::string& name) {
  const char* overrideDir = std::getenv("ARAP_SHARED_MESHES");
  const std::filesystem::path dir = overrideDir ? overrideDir : ARAP_SHARED_MESHES_DIR;
  const std::filesystem::path path = dir / name;
  if (!std::filesystem::exists(path)) return std::nullopt;
  return path.string();
}

/// A fresh folder under the system's temporary directory, removed with everything in it at the end of the test.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("arap-test-" + std::string(test ? test->name() : "none") + "-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(path_);
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The message of the InputError that `read` throws; fails the test (and returns "") when it throws nothing.
template <typename Read>
std::string inputErrorOf(Read read) {
  try {
    read();
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

}  // namespace arap::test

/// Skips the current test, saying why, when a shared mesh is absent; otherwise binds its path to `var`.
#define ARAP_REQUIRE_SHARED_MESH(var, name)                                                              \
  const auto var##Optional = ::arap::test::sharedMeshPath(name);                                         \
  if (!var##Optional) GTEST_SKIP() << "../shared/data/meshes/" << (name) << " is absent; skipping this test."; \
  const std::string var = *var##Optional
