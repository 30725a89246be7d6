#include "arap/fill_volume.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "arap/errors.h"
#include "arap/mesh_io.h"
#include "arap/volume_mesh.h"

extern char** environ;

namespace arap {
namespace {

namespace fs = std::filesystem;

// The surface's edges used by one triangle only: holes, which no solid can fill.
long boundaryEdgeCount(const Triangles& triangles) {
  std::map<std::pair<int, int>, int> uses;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = triangles(f, k), b = triangles(f, (k + 1) % 3);
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  return std::count_if(uses.begin(), uses.end(), [](const auto& edge) { return edge.second == 1; });
}

// A folder of its own under the system's temporary folder, removed with everything in it at the end of its scope.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "arap-fill-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw InputError("Could not make a temporary folder to fill the surface in.");
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Runs `program` (found on the PATH) with `arguments`, its output and errors into `log`: its exit status, or
// nullopt when it could not be started at all (not installed).
std::optional<int> runProgram(const std::string& program, const std::vector<std::string>& arguments,
                              const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  std::vector<std::string> words = {program};
  words.insert(words.end(), arguments.begin(), arguments.end());
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  pid_t child = 0;
  const int started = posix_spawnp(&child, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) return std::nullopt;
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return std::nullopt;  // The shell's "not found".
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The last non-blank line of `log`, for quoting the mesher's own reason.
std::string lastLine(const fs::path& log) {
  std::ifstream stream(log);
  std::string line, last;
  while (std::getline(stream, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last.substr(0, 160);
}

}  // namespace

FilledSurface fillWithTetrahedra(const Positions& positions, const Triangles& triangles, const std::string& name) {
  const long holes = boundaryEdgeCount(triangles);
  if (holes > 0) {
    throw InputError(name + ": the surface has " + std::to_string(holes) + (holes == 1 ? " edge" : " edges") +
                     " on a hole (used by one triangle only); only a closed surface can be filled with tetrahedra.");
  }
  const ScratchFolder folder;
  const fs::path surface = folder.path() / "surface.off";
  writeMesh(surface, positions, triangles);
  const char* chosen = std::getenv("ARAP_TETGEN");
  const std::string program = chosen && *chosen ? chosen : "tetgen";
  const fs::path log = folder.path() / "tetgen.log";
  const auto start = std::chrono::steady_clock::now();
  // -p: a surface to fill; -Y: keep its triangles and vertices as they are; -q: add vertices inside until the
  // tetrahedra are well shaped; -Q: quiet.
  const std::optional<int> status = runProgram(program, {"-pYqQ", surface.string()}, log);
  FilledSurface filled;
  filled.fillMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!status) {
    throw InputError(name + ": filling it with tetrahedra needs TetGen's program " + program +
                     ", which could not be run; install it (sudo apt-get install tetgen) or set ARAP_TETGEN to it.");
  }
  const fs::path nodes = folder.path() / "surface.1.node";
  if (*status != 0 || !fs::exists(nodes)) {
    throw InputError(name + ": tetgen could not fill the surface with tetrahedra (it said: " + lastLine(log) +
                     "); a surface that intersects itself cannot be filled.");
  }
  const LoadedVolume volume = readVolumeMesh(nodes);
  const auto surfaceVertices = static_cast<Eigen::Index>(positions.rows());
  const double tolerance = 1e-9 * boundingBoxDiagonal(positions);
  if (volume.mesh.positions.rows() < surfaceVertices ||
      (volume.mesh.positions.topRows(surfaceVertices) - positions).rowwise().norm().maxCoeff() > tolerance) {
    throw InputError(name +
                     ": tetgen did not keep the surface's vertices where they are, so the surface could not be "
                     "written back after the solve.");
  }
  filled.positions = volume.mesh.positions;
  filled.positions.topRows(surfaceVertices) = positions;  // Exactly, whatever digits tetgen printed.
  filled.tetrahedra = volume.mesh.tetrahedra;
  filled.surfaceVertices = static_cast<int>(surfaceVertices);
  return filled;
}

}  // namespace arap
