#include "file_io.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "arap/errors.h"
#include "arap/mesh_io.h"
#include "bench_case.h"
#include "median.h"

namespace arap::bench {
namespace {

struct DoubleTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

double millisecondsOf(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::vector<double> timed(int repeats, const std::function<void()>& work) {
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) times.push_back(millisecondsOf(work));
  return times;
}

PolyMesh openMeshOf(const BenchCase& benchCase) {
  PolyMesh mesh;
  std::vector<PolyMesh::VertexHandle> vertices;
  for (Eigen::Index v = 0; v < benchCase.rest.rows(); ++v) {
    vertices.push_back(mesh.add_vertex({benchCase.rest(v, 0), benchCase.rest(v, 1), benchCase.rest(v, 2)}));
  }
  for (Eigen::Index f = 0; f < benchCase.triangles.rows(); ++f) {
    mesh.add_face(vertices[benchCase.triangles(f, 0)], vertices[benchCase.triangles(f, 1)],
                  vertices[benchCase.triangles(f, 2)]);
  }
  return mesh;
}

}  // namespace

void runFileIo(const FileIoSettings& settings) {
  const BenchCase benchCase = loadBenchCase(settings.spec);
  requireSurface(benchCase, "io", "times surface files (OFF, OBJ, PLY)");
  std::filesystem::create_directories(settings.directory);
  const PolyMesh source = openMeshOf(benchCase);
  nlohmann::ordered_json json;
  json["case"] = benchCase.name;
  json["vertices"] = benchCase.rest.rows();
  struct Format {
    const char* name;
    const char* extension;
    bool binary;
  };
  for (const Format& format :
       {Format{"OFF", ".off", false}, Format{"OBJ", ".obj", false}, Format{"binary PLY", ".ply", true}}) {
    const auto input = settings.directory / (std::string("input") + format.extension);
    const auto ours = settings.directory / (std::string("ours") + format.extension);
    const auto theirs = settings.directory / (std::string("openmesh") + format.extension);
    OpenMesh::IO::Options options;
    if (format.binary) options += OpenMesh::IO::Options::Binary;
    if (!OpenMesh::IO::write_mesh(source, input.string(), options, 17)) {
      throw OutputError("OpenMesh could not write " + input.string() + ".");
    }
    LoadedMesh loaded;
    const auto ourRead = timed(settings.repeats, [&] { loaded = readMesh(input); });
    const auto ourWrite = timed(settings.repeats, [&] { writeMesh(ours, loaded.mesh); });
    PolyMesh mesh;
    const auto theirRead = timed(settings.repeats, [&] {
      mesh.clear();
      OpenMesh::IO::Options readOptions = options;
      OpenMesh::IO::read_mesh(mesh, input.string(), readOptions);
    });
    const auto theirWrite =
        timed(settings.repeats, [&] { OpenMesh::IO::write_mesh(mesh, theirs.string(), options, 17); });
    const auto megabytes = static_cast<double>(std::filesystem::file_size(input)) / 1e6;
    std::printf(
        "io %-14s %-10s %6.1f MB  ours read %8.1f ms, write %8.1f ms   OpenMesh read %8.1f ms, write %8.1f ms"
        "   (OpenMesh ÷ ours: read %.2f×, write %.2f×)\n",
        benchCase.name.c_str(), format.name, megabytes, median(ourRead), median(ourWrite), median(theirRead),
        median(theirWrite), median(theirRead) / median(ourRead), median(theirWrite) / median(ourWrite));
    std::fflush(stdout);
    json["formats"][format.name] = {{"megabytes", megabytes},
                                    {"ours_read_ms", ourRead},
                                    {"ours_write_ms", ourWrite},
                                    {"openmesh_read_ms", theirRead},
                                    {"openmesh_write_ms", theirWrite}};
    for (const auto& path : {input, ours, theirs}) std::filesystem::remove(path);
  }
  if (!settings.jsonPath.empty()) std::ofstream(settings.jsonPath) << json.dump(2) << "\n";
}

}  // namespace arap::bench
