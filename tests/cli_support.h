#pragma once
/// Running the `arap` executable from the CLI tests: what a run leaves and how files are read back.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace arap::test {

/// The exit code of a run of `arap` and what it printed.
struct RunResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

/// The bytes of the file at `path` ("" when it cannot be read).
inline std::string readText(const std::filesystem::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::stringstream text;
  text << stream.rdbuf();
  return text.str();
}

}  // namespace arap::test
