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

BenchCase makeBarCase(const std::string& spec, int cells) {
  if (cells < 1)
    throw InputError("Bench case '" + spec + "': the bar needs at least 1 cell; found " + std::to_string(cells) + ".");
  BenchCase result;
  const auto start = Clock::now();
  const Eigen::Vector3d size(1, 5, 1);
  MeshData mesh = makeBox(size, Eigen::Vector3i(cells, 5 * cells, cells));
  result.loadMs = millisecondsSince(start);
  result.rest = std::move(mesh.positions);
  result.triangles = std::move(mesh.triangles);
  result.name = "bar-" + roundedCount(result.rest.rows());
  result.source = "makeBox({1, 5, 1}, {" + std::to_string(cells) + ", " + std::to_string(5 * cells) + ", " +
                  std::to_string(cells) + "})";

  // Cap vertices lie exactly on the planes y = 0 and y = 5 (lattice points), so a tiny margin suffices.
  const double margin = 1e-9 * size.y();
  HandleGroup top;
  for (Eigen::Index v = 0; v < result.rest.rows(); ++v) {
    const double y = result.rest(v, 1);
    if (y <= margin) result.constraints.stable.push_back(static_cast<int>(v));
    if (y >= size.y() - margin) top.vertices.push_back(static_cast<int>(v));
  }
  top.motion.linear = HandleMotion::rotationAboutAxis(Eigen::Vector3d::UnitY(), 45.0);
  top.motion.translation = Eigen::Vector3d(1.5, 0, 0);
  result.constraints.handles.push_back(std::move(top));
  return result;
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
    std::size_t used = 0;
    int cells = 0;
    try {
      cells = std::stoi(count, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != count.size()) {
      throw InputError("Bench case '" + spec + "': expected bar:CELLS with CELLS a whole number, found '" + count +
                       "'.");
    }
    return spelling.empty() ? makeBarCase(spec, cells) : makeTopOfBarCase(spec, cells, spelling);
  }
  const std::string extension = std::filesystem::path(spec).extension().string();
  if (extension == ".json") return loadSceneCase(spec);
  if (extension == ".sel") return loadSurveyCase(spec);
  return loadMeshCase(spec);
}

}  // namespace arap::bench
