// Writes the demo meshes of data/ and a scene for each: `arap_make_demo_meshes OUTPUT_FOLDER`.
// The files in data/ are this program's output; tests/demo_data_test.cpp checks that they still are.
// `arap_make_demo_meshes --bar CELLS OUTPUT_FOLDER` writes the benchmark's bar:CELLS case instead (bar_CELLS.off and
// .json), for tests and measurements of the viewer on large meshes, which data/ does not keep.

#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "arap/mesh_io.h"
#include "arap/primitive_meshes.h"
#include "arap/scene.h"
#include "arap/volume_mesh.h"

namespace {

using arap::Constraints;
using arap::HandleGroup;
using arap::HandleMotion;
using arap::MeshData;

// A demo: a mesh (a volume when it has tetrahedra, its triangles then empty), and constraints chosen by position
// (stable where `isStable`, one handle group where `isHandle`).
struct Demo {
  std::string name;
  MeshData mesh;
  arap::Tetrahedra tetrahedra;
  std::function<bool(const Eigen::Vector3d&)> isStable;
  std::function<bool(const Eigen::Vector3d&)> isHandle;
  HandleMotion motion;
};

Constraints constraintsOf(const Demo& demo) {
  Constraints constraints;
  HandleGroup handle;
  for (Eigen::Index v = 0; v < demo.mesh.positions.rows(); ++v) {
    const Eigen::Vector3d p = demo.mesh.positions.row(v).transpose();
    if (demo.isStable(p)) constraints.stable.push_back(static_cast<int>(v));
    if (demo.isHandle(p)) handle.vertices.push_back(static_cast<int>(v));
  }
  handle.motion = demo.motion;
  constraints.handles.push_back(handle);
  return constraints;
}

HandleMotion motion(const Eigen::Vector3d& axis, double degrees, const Eigen::Vector3d& translation) {
  HandleMotion m;
  m.linear = HandleMotion::rotationAboutAxis(axis, degrees);
  m.translation = translation;
  return m;
}

std::vector<Demo> demos() {
  std::vector<Demo> list;
  // The bar of the ARAP paper (bar2.off): 30 × 150 × 30 units, 20 rings; bottom pinned, top bent sideways.
  list.push_back({"bar", arap::makeBox({30, 150, 30}, {4, 20, 4}), {}, [](const auto& p) { return p.y() < 8; },
                  [](const auto& p) { return p.y() > 142; }, motion({0, 0, 1}, 60, {75, -60, 0})});
  // The same bar as a solid of tetrahedra (a MEDIT .mesh), bent alike.
  const arap::VolumeData solid = arap::makeTetrahedralBox({30, 150, 30}, {4, 20, 4});
  list.push_back({"bar_volume", {solid.positions, {}}, solid.tetrahedra, [](const auto& p) { return p.y() < 8; },
                  [](const auto& p) { return p.y() > 142; }, motion({0, 0, 1}, 60, {75, -60, 0})});
  // A capped cylinder bent by a quarter turn.
  list.push_back({"cylinder", arap::makeCylinder(10, 80, 24, 32, 3), {}, [](const auto& p) { return p.y() < 1e-9; },
                  [](const auto& p) { return p.y() > 80 - 1e-9; }, motion({0, 0, 1}, 90, {40, -40, 0})});
  // A flat square with one side pinned and the opposite side lifted.
  list.push_back({"grid", arap::makeGrid(10, 30), {}, [](const auto& p) { return p.y() < 0.5; },
                  [](const auto& p) { return p.y() > 9.5; }, motion({1, 0, 0}, 45, {0, -2, 4})});
  // A sphere stretched and twisted from its poles.
  list.push_back({"sphere", arap::makeIcosphere(4), {}, [](const auto& p) { return p.y() < -0.85; },
                  [](const auto& p) { return p.y() > 0.85; }, motion({0, 1, 0}, 45, {0, 0.8, 0})});
  return list;
}

// The benchmark's bar:CELLS (src/bench/bench_case.h): [0,1] × [0,5] × [0,1] with CELLS × 5·CELLS × CELLS cells, the
// bottom cap fixed and the top cap turned 45° about y and shifted 1.5 along x.
Demo benchmarkBar(int cells) {
  const double margin = 5e-9;  // Cap vertices lie exactly on y = 0 and y = 5.
  return {"bar_" + std::to_string(cells), arap::makeBox({1, 5, 1}, {cells, 5 * cells, cells}), {},
          [margin](const auto& p) { return p.y() <= margin; }, [margin](const auto& p) { return p.y() >= 5 - margin; },
          motion({0, 1, 0}, 45, {1.5, 0, 0})};
}

constexpr const char* kUsage =
    "usage: arap_make_demo_meshes [--bar CELLS] OUTPUT_FOLDER\n"
    "Writes bar, cylinder, grid and sphere as .off meshes and bar_volume as a .mesh volume, with a .json scene\n"
    "each; with --bar, the benchmark's\n"
    "bar of CELLS x 5 CELLS x CELLS cells (bar_CELLS.off and bar_CELLS.json) instead.\n";

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 1 && args[0] == "--help") {
    std::cout << kUsage;
    return 0;
  }
  int barCells = 0;
  if (args.size() == 3 && args[0] == "--bar") {
    try {
      barCells = std::stoi(args[1]);
    } catch (const std::exception&) {
    }
  }
  if (!(args.size() == 1 || barCells >= 1)) {
    std::cerr << kUsage;
    return 1;
  }
  const std::filesystem::path folder = args.back();
  try {
    std::filesystem::create_directories(folder);
    for (const Demo& demo : barCells > 0 ? std::vector<Demo>{benchmarkBar(barCells)} : demos()) {
      const bool volume = demo.tetrahedra.rows() > 0;
      const auto meshPath = folder / (demo.name + (volume ? ".mesh" : ".off"));
      if (volume) {
        arap::VolumeDocument document;
        document.positions = demo.mesh.positions;
        document.tetrahedra = demo.tetrahedra;
        arap::writeVolumeMesh(meshPath, document);
      } else {
        arap::writeMesh(meshPath, demo.mesh.positions, demo.mesh.triangles);
      }
      arap::Scene scene;
      scene.mesh = meshPath;
      scene.constraints = constraintsOf(demo);
      arap::writeScene(folder / (demo.name + ".json"), scene);
      std::cout << meshPath.string() << ": " << demo.mesh.positions.rows() << " vertices, "
                << (volume ? demo.tetrahedra.rows() : demo.mesh.triangles.rows())
                << (volume ? " tetrahedra, " : " triangles, ") << scene.constraints.stable.size() << " stable, "
                << scene.constraints.handles[0].vertices.size() << " handle vertices\n";
    }
  } catch (const std::exception& error) {
    std::cerr << "arap_make_demo_meshes: " << error.what() << "\n";
    return 2;
  }
  return 0;
}
