#pragma once
/// Paths to test fixtures and to the shared meshes beside the checkout, for the test executables.

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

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

}  // namespace arap::test

/// Skips the current test, saying why, when a shared mesh is absent; otherwise binds its path to `var`.
#define ARAP_REQUIRE_SHARED_MESH(var, name)                                                              \
  const auto var##Optional = ::arap::test::sharedMeshPath(name);                                         \
  if (!var##Optional) GTEST_SKIP() << "../shared/data/meshes/" << (name) << " is absent; skipping this test."; \
  const std::string var = *var##Optional
