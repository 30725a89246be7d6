// The shaders embedded at build time, and the ARAP_SHADER_DIR override.

#include "shader_library.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace arap::viewer {
namespace {

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Restores ARAP_SHADER_DIR's absence when a test ends.
struct ShaderDirGuard {
  ~ShaderDirGuard() { unsetenv("ARAP_SHADER_DIR"); }
};

TEST(ShaderLibrary, EmbedsEveryShaderFileVerbatim) {
  unsetenv("ARAP_SHADER_DIR");
  std::set<std::string> onDisk;
  for (const auto& entry : std::filesystem::directory_iterator(ARAP_SHADER_SOURCE_DIR)) {
    const auto extension = entry.path().extension();
    if (extension == ".vert" || extension == ".frag") onDisk.insert(entry.path().filename().string());
  }
  ASSERT_GE(onDisk.size(), 6u);
  std::set<std::string> embedded;
  for (const auto& shader : embeddedShaders()) embedded.insert(shader.name);
  EXPECT_EQ(embedded, onDisk);
  for (const auto& name : onDisk) {
    const std::string source = shaderSource(name);
    EXPECT_EQ(source, readFile(std::filesystem::path(ARAP_SHADER_SOURCE_DIR) / name)) << name;
    EXPECT_EQ(source.rfind("#version 330 core", 0), 0u) << name << " must start with #version 330 core";
  }
  EXPECT_EQ(shaderOrigin(), "embedded");
}

TEST(ShaderLibrary, ReadsFromTheShaderDirWhenItIsSet) {
  const ShaderDirGuard guard;
  const auto dir = std::filesystem::temp_directory_path() / "arap_shader_library_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "surface.frag") << "#version 330 core\n// edited\n";
  setenv("ARAP_SHADER_DIR", dir.c_str(), 1);
  EXPECT_EQ(shaderSource("surface.frag"), "#version 330 core\n// edited\n");
  EXPECT_EQ(shaderOrigin(), dir.string());
  try {
    shaderSource("missing.vert");
    FAIL() << "a missing shader file must be refused";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("missing.vert"), std::string::npos) << error.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(ShaderLibrary, RefusesAnUnknownEmbeddedName) {
  unsetenv("ARAP_SHADER_DIR");
  EXPECT_THROW(shaderSource("nonexistent.frag"), std::runtime_error);
}

}  // namespace
}  // namespace arap::viewer
