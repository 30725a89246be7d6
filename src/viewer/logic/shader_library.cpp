// Shader sources: the embedded copies, or the files of $ARAP_SHADER_DIR for hot reloading.

#include "shader_library.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace arap::viewer {

namespace {
const char* shaderDirectory() {
  const char* dir = std::getenv("ARAP_SHADER_DIR");
  return dir && *dir ? dir : nullptr;
}
}  // namespace

std::string shaderSource(const std::string& name) {
  if (const char* dir = shaderDirectory()) {
    const std::filesystem::path path = std::filesystem::path(dir) / name;
    std::ifstream in(path);
    if (!in) {
      throw std::runtime_error("Cannot read shader " + path.string() +
                               " (ARAP_SHADER_DIR is set); unset it to use the embedded shaders.");
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  for (const auto& shader : embeddedShaders()) {
    if (name == shader.name) return shader.source;
  }
  throw std::runtime_error("No shader named " + name + " was embedded at build time.");
}

std::string shaderOrigin() {
  const char* dir = shaderDirectory();
  return dir ? std::string(dir) : std::string("embedded");
}

}  // namespace arap::viewer
