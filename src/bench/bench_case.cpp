#include "bench_case.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include "arap/errors.h"
#include "arap/mesh_io.h"
#include "arap/primitive_meshes.h"
#include "arap/scene.h"
#include "arap/selection_io.h"
#include "measure.h"

namespace arap::bench {
namespace {

// "10k", "202k", "1.0m": the vertex count in thousands (rounded down) or millions, as the issue writes it.
std::string roundedCount(Eigen::Index count) {
  if (count >= 950000) {
    char text[16];
    std::snprintf(text, sizeof text, "%.1fm", static_cast<double>(count) / 1e6);
    return text;
  }
  return std::to_string(static_cast<long>(count / 1000)) + "k";
}

// The bar of the surface and solid cases: [0,1] × [0,5] × [0,1].
const Eigen::Vector3d kBarSize(1, 5, 1);

// The bar's cells along x, y and z for `cells` across: cubes of side 1 / cells.
Eigen::Vector3i barCells(const std::string& spec, int cells) {
  if (cells < 1)
    throw InputError("Bench case '" + spec + "': the bar needs at least 1 cell; found " + std::to_string(cells) + ".");
  return {cells, 5 * cells, cells};
}

// "makeBox({1, 5, 1}, {22, 110, 22})": how the case's mesh was made.
std::string callText(const char* function, const Eigen::Vector3i& cells) {
  return std::string(function) + "({1, 5, 1}, {" + std::to_string(cells.x()) + ", " + std::to_string(cells.y()) + ", " +
         std::to_string(cells.z()) + "})";
}

// The bar's constraints, for its surface and its volume alike: the bottom cap (y = 0) fixed, the top cap (y = 5)
// turned 45° about the bar's axis and shifted by 1.5 along x.
Constraints barConstraints(const Positions& rest) {
  // Cap vertices lie exactly on the planes y = 0 and y = 5 (lattice points), so a tiny margin suffices.
  const double margin = 1e-9 * kBarSize.y();
  Constraints constraints;
  HandleGroup top;
  for (Eigen::Index v = 0; v < rest.rows(); ++v) {
    const double y = rest(v, 1);
    if (y <= margin) constraints.stable.push_back(static_cast<int>(v));
    if (y >= kBarSize.y() - margin) top.vertices.push_back(static_cast<int>(v));
  }
  top.motion.linear = HandleMotion::rotationAboutAxis(Eigen::Vector3d::UnitY(), 45.0);
  top.motion.translation = Eigen::Vector3d(1.5, 0, 0);
  constraints.handles.push_back(std::move(top));
  return constraints;
}

BenchCase makeBarCase(const std::string& spec, int cells) {
  const Eigen::Vector3i lattice = barCells(spec, cells);
  BenchCase result;
  const auto start = Clock::now();
  MeshData mesh = makeBox(kBarSize, lattice);
  result.loadMs = millisecondsSince(start);
  result.rest = std::move(mesh.positions);
  result.triangles = std::move(mesh.triangles);
  result.name = "bar-" + roundedCount(result.rest.rows());
  result.source = callText("makeBox", lattice);
  result.constraints = barConstraints(result.rest);
  return result;
}

// The bar as a solid of tetrahedra, named after its tetrahedron count (the vertices are far fewer: 19,456 for
// 101,250 tetrahedra).
BenchCase makeSolidBarCase(const std::string& spec, int cells) {
  const Eigen::Vector3i lattice = barCells(spec, cells);
  BenchCase result;
  const auto start = Clock::now();
  VolumeData volume = makeTetrahedralBox(kBarSize, lattice);
  result.loadMs = millisecondsSince(start);
  result.rest = std::move(volume.positions);
  result.tetrahedra = std::move(volume.tetrahedra);
  result.name = "solid-" + roundedCount(result.tetrahedra.rows());
  result.source = callText("makeTetrahedralBox", lattice);
  result.constraints = barConstraints(result.rest);
  return result;
}

// The whole number `count`, the CELLS of `spec`, which should read as `spelling` ("bar:CELLS") says.
int cellsOf(const std::string& spec, const std::string& count, const char* spelling) {
  std::size_t used = 0;
  int cells = 0;
  try {
    cells = std::stoi(count, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != count.size()) {
    throw InputError("Bench case '" + spec + "': expected " + spelling + " with CELLS a whole number, found '" + count +
                     "'.");
  }
  return cells;
}

// The bar of makeBarCase with only its top 5 % free to move, spelled as a region of interest (`region`) or with
// every other vertex fixed (`fixed-outside`); the bottom cap is then no longer needed to hold it.
BenchCase makeTopOfBarCase(const std::string& spec, int cells, const std::string& spelling) {
  if (spelling != "region" && spelling != "fixed-outside") {
    throw InputError("Bench case '" + spec + "': expected bar:CELLS:region or bar:CELLS:fixed-outside, found '" +
                     spelling + "'.");
  }
  BenchCase result = makeBarCase(spec, cells);
  result.name += "-top5%-" + spelling;
  constexpr double kRegionBottom = 0.95 * 5;
  std::vector<int> region, outside;
  for (Eigen::Index v = 0; v < result.rest.rows(); ++v) {
    (result.rest(v, 1) >= kRegionBottom ? region : outside).push_back(static_cast<int>(v));
  }
  if (spelling == "region") {
    result.constraints.stable.clear();
    result.constraints.region = std::move(region);
  } else {
    result.constraints.stable = std::move(outside);
  }
  return result;
}

// The mesh of `path`, timed.
BenchCase loadMesh(const std::filesystem::path& path, const std::string& name) {
  BenchCase result;
  const auto start = Clock::now();
  const LoadedMesh loaded = readMesh(path);
  result.rest = loaded.mesh.positions;
  result.triangles = loaded.mesh.triangles;
  result.loadMs = millisecondsSince(start);
  result.name = name;
  result.source = path.string();
  return result;
}

BenchCase loadSceneCase(const std::string& spec) {
  Scene scene = readScene(spec);
  if (!scene.mesh) throw InputError(spec + ": a bench case's scene must name its mesh (\"mesh\").");
  BenchCase result = loadMesh(*scene.mesh, std::filesystem::path(spec).stem().string());
  scene.resolveSelectors(result.rest, result.triangles);
  scene.validate(static_cast<int>(result.rest.rows()), spec);
  result.constraints = scene.constraints;
  result.source = spec;
  return result;
}

BenchCase loadSurveyCase(const std::string& spec) {
  const std::filesystem::path sel(spec);
  std::filesystem::path mesh = sel, def = sel;
  mesh.replace_extension(".off");
  def.replace_extension(".def");
  BenchCase result = loadMesh(mesh, sel.stem().string());
  result.constraints = readSurveyConstraints(sel, def, static_cast<int>(result.rest.rows()));
  result.source = spec;
  return result;
}

BenchCase loadMeshCase(const std::string& spec) {
  BenchCase result;
  const auto start = Clock::now();
  const LoadedMesh loaded = readMesh(spec);
  result.rest = loaded.mesh.positions;
  result.triangles = loaded.mesh.triangles;
  result.loadMs = millisecondsSince(start);
  result.name = std::filesystem::path(spec).stem().string();
  result.source = spec;

  const Eigen::Vector3d extent = result.rest.colwise().maxCoeff() - result.rest.colwise().minCoeff();
  int axis = 0;
  extent.maxCoeff(&axis);
  const int turnAxis = (axis + 1) % 3;
  const int shiftAxis = (axis + 2) % 3;

  // Vertices ordered along the longest axis; ties are broken by index so the selection is reproducible.
  const auto vertexCount = static_cast<int>(result.rest.rows());
  std::vector<int> order(static_cast<std::size_t>(vertexCount));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return result.rest(a, axis) < result.rest(b, axis); });
  const int tenth = std::max(1, vertexCount / 10);
  if (2 * tenth > vertexCount) {
    throw InputError(spec + ": a bench case needs at least 2 vertices; found " + std::to_string(vertexCount) + ".");
  }
  result.constraints.stable.assign(order.begin(), order.begin() + tenth);
  HandleGroup top;
  top.vertices.assign(order.end() - tenth, order.end());
  top.motion.linear = HandleMotion::rotationAboutAxis(Eigen::Vector3d::Unit(turnAxis), 30.0);
  top.motion.translation = 0.15 * extent[axis] * Eigen::Vector3d::Unit(shiftAxis);
  result.constraints.handles.push_back(std::move(top));
  return result;
}

}  // namespace

BenchCase loadBenchCase(const std::string& spec) {
  const std::string barPrefix = "bar:";
  if (spec.compare(0, barPrefix.size(), barPrefix) == 0) {
    std::string count = spec.substr(barPrefix.size());
    std::string spelling;
    if (const auto colon = count.find(':'); colon != std::string::npos) {
      spelling = count.substr(colon + 1);
      count.resize(colon);
    }
    const int cells = cellsOf(spec, count, "bar:CELLS");
    return spelling.empty() ? makeBarCase(spec, cells) : makeTopOfBarCase(spec, cells, spelling);
  }
  const std::string solidPrefix = "solid:";
  if (spec.compare(0, solidPrefix.size(), solidPrefix) == 0) {
    return makeSolidBarCase(spec, cellsOf(spec, spec.substr(solidPrefix.size()), "solid:CELLS"));
  }
  const std::string extension = std::filesystem::path(spec).extension().string();
  if (extension == ".json") return loadSceneCase(spec);
  if (extension == ".sel") return loadSurveyCase(spec);
  return loadMeshCase(spec);
}

ArapSolver solverOf(const BenchCase& benchCase, SolverOptions options) {
  if (benchCase.isVolume()) return ArapSolver(benchCase.rest, benchCase.tetrahedra, std::move(options));
  return ArapSolver(benchCase.rest, benchCase.triangles, std::move(options));
}

ArapSolver moveIntoSolver(BenchCase& benchCase, SolverOptions options) {
  if (benchCase.isVolume()) {
    return ArapSolver(std::move(benchCase.rest), std::move(benchCase.tetrahedra), std::move(options));
  }
  return ArapSolver(std::move(benchCase.rest), std::move(benchCase.triangles), std::move(options));
}

void requireSurface(const BenchCase& benchCase, const std::string& command, const std::string& what) {
  if (!benchCase.isVolume()) return;
  throw InputError("arap_bench " + command + ": bench case '" + benchCase.name + "' is a volume of " +
                   std::to_string(benchCase.tetrahedra.rows()) + " tetrahedra, but " + command + " " + what +
                   "; give it a surface case (bar:CELLS, a scene, a survey selection or a mesh file).");
}

}  // namespace arap::bench
