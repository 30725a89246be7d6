#pragma once
/// Running the `arap` executable from the CLI tests: what a run leaves and how files are read back.

#include <sys/wait.h>

#include <cstdlib>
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

#ifdef ARAP_EXECUTABLE
/// Runs `arap` (ARAP_EXECUTABLE) with `arguments` as a user does in a pipe: no standard input, stdout and stderr into
/// files in `folder`, COLUMNS unset unless `environment` ("COLUMNS=60") sets it for this run.
inline RunResult runArap(const std::filesystem::path& folder, const std::string& arguments,
                         const std::string& environment = "") {
  const auto out = folder / "stdout.txt";
  const auto err = folder / "stderr.txt";
  const std::string command = "env -u COLUMNS " + environment + " " + std::string(ARAP_EXECUTABLE) + " " + arguments +
                              " > \"" + out.string() + "\" 2> \"" + err.string() + "\" < /dev/null";
  const int status = std::system(command.c_str());
  RunResult result;
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = readText(out);
  result.err = readText(err);
  return result;
}
#endif

}  // namespace arap::test
