// The CGAL peer of the benchmark: CGAL 5.5's Surface_mesh_deformation with ORIGINAL_ARAP on a Surface_mesh, on a
// case written by `arap_bench export` (mesh.off, constraints.txt), every vertex in the region of interest and every
// constrained vertex a control vertex at its target, a fixed iteration count (tolerance 0).
//
//   arap_bench_cgal CASE_DIR [--iterations K] [--repeats R] [--json FILE]
//
// What CGAL does by default, from its headers (CGAL/Surface_mesh_deformation.h, CGAL/Weights/cotangent_weights.h):
// - weights: CGAL::Weights::Cotangent_weight, w_ij = max(0, cot α)/2 + max(0, cot β)/2, i.e. each half-cotangent
//   clamped at 0: our Weighting::Clamped (ours additionally caps |cot| at 1e5, which only needles reach);
// - matrix: the full #V by #V system with an identity row per control vertex, not symmetric, factored by Eigen's
//   SparseLU with COLAMD ordering; rotations by Deformation_Eigen_polar_closest_rotation_traits_3 (double);
// - iteration: deform(K) runs K times { global step with the current rotations; local step }, and the rotations start
//   at the identity after preprocess(). So CGAL's first global step is plain Laplacian editing, and its K-th result
//   uses K - 1 fitted rotations, where ours (rest positions with the handles at their targets, then K times
//   { local; global }) uses K. The two conventions therefore differ after the same K.
//
// Agreement, before timing: CGAL keeps a vertex's rotation when the control set changes, which lets it be started in
// our convention. A first deform(1) with every vertex but one (away from the constraints) controlled at our initial
// guess leaves the rotations fitted to exactly that guess; then the real control set and deform(K) reproduce our K
// iterations. That result is compared with ours_clamped.txt (our solver with clamped weights). The plain run's
// distance from ours is reported too, for information.

#include <CGAL/Surface_mesh_deformation.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "arap/atomic_file.h"
#include "arap/errors.h"
#include "case_files.h"
#include "cgal_surface_mesh.h"
#include "median.h"
#include "peak_memory.h"

namespace {

using Point = arap::bench::CgalPoint;
using SurfaceMesh = arap::bench::CgalSurfaceMesh;
using VertexIndex = arap::bench::CgalVertex;
using Deformation = CGAL::Surface_mesh_deformation<SurfaceMesh, CGAL::Default, CGAL::Default, CGAL::ORIGINAL_ARAP>;
using Clock = std::chrono::steady_clock;
using arap::bench::median;

// Beyond this maximum vertex distance (relative to the bounding-box diagonal) a result does not match ours.
constexpr double kAgreementTolerance = 1e-4;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

Point pointAt(const arap::Positions& positions, Eigen::Index row) {
  return Point(positions(row, 0), positions(row, 1), positions(row, 2));
}

// The real control set: every constrained vertex at its target.
void setControls(Deformation& deformation, const arap::bench::ConstraintTargets& constraints) {
  deformation.clear_control_vertices();
  for (std::size_t r = 0; r < constraints.ids.size(); ++r) {
    const VertexIndex v(static_cast<SurfaceMesh::size_type>(constraints.ids[r]));
    deformation.insert_control_vertex(v);
    deformation.set_target_position(v, pointAt(constraints.targets, static_cast<Eigen::Index>(r)));
  }
}

// K iterations started in our convention (see the top of the file); returns the positions.
arap::Positions deformInOurConvention(const std::filesystem::path& meshPath,
                                      const arap::bench::ConstraintTargets& constraints, int iterations) {
  SurfaceMesh mesh = arap::bench::readCgalSurfaceMesh(meshPath);
  const auto vertexCount = static_cast<Eigen::Index>(mesh.number_of_vertices());
  arap::Positions initial = arap::bench::positionsOf(mesh);
  std::vector<bool> nearConstraint(static_cast<std::size_t>(vertexCount), false);
  for (std::size_t r = 0; r < constraints.ids.size(); ++r) {
    initial.row(constraints.ids[r]) = constraints.targets.row(static_cast<Eigen::Index>(r));
    const VertexIndex v(static_cast<SurfaceMesh::size_type>(constraints.ids[r]));
    nearConstraint[v.idx()] = true;
    for (const VertexIndex w : CGAL::vertices_around_target(mesh.halfedge(v), mesh)) nearConstraint[w.idx()] = true;
  }
  Eigen::Index freeVertex = 0;
  while (freeVertex < vertexCount && nearConstraint[static_cast<std::size_t>(freeVertex)]) ++freeVertex;
  if (freeVertex == vertexCount) {
    throw arap::InputError(meshPath.string() +
                           ": every vertex is constrained or next to a constrained vertex, so "
                           "CGAL cannot be started in our convention.");
  }

  Deformation deformation(mesh);
  deformation.insert_roi_vertices(mesh.vertices().begin(), mesh.vertices().end());
  // Every vertex but one held at our initial guess: the global step leaves the free one where it is (its
  // neighbours are at rest), and the local step then fits the rotations to exactly our initial guess.
  for (Eigen::Index v = 0; v < vertexCount; ++v) {
    if (v == freeVertex) continue;
    const VertexIndex vertex(static_cast<SurfaceMesh::size_type>(v));
    deformation.insert_control_vertex(vertex);
    deformation.set_target_position(vertex, pointAt(initial, v));
  }
  deformation.deform(1, 0.0);
  setControls(deformation, constraints);
  deformation.deform(static_cast<unsigned int>(iterations), 0.0);
  return arap::bench::positionsOf(mesh);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Times CGAL's Surface_mesh_deformation (ORIGINAL_ARAP) on a case written by arap_bench export."};
  std::string caseDirectory, jsonPath;
  int iterations = 10, repeats = 3;
  app.add_option("case_dir", caseDirectory, "Folder written by arap_bench export")->required();
  app.add_option("-k,--iterations", iterations, "Iterations per repeat")->check(CLI::PositiveNumber);
  app.add_option("-r,--repeats", repeats, "Repeats (medians are reported)")->check(CLI::PositiveNumber);
  app.add_option("--json", jsonPath, "Where to write every raw number");
  try {
    app.parse(argc, argv);
    const std::filesystem::path directory(caseDirectory);
    const std::filesystem::path meshPath = directory / "mesh.off";
    nlohmann::json description;
    std::ifstream(directory / "case.json") >> description;
    const std::string name = description.at("case").get<std::string>();
    const arap::bench::ConstraintTargets constraints =
        arap::bench::readConstraintTargets(directory / "constraints.txt");

    double agreement = 0;
    double nativeDistance = 0;
    {
      const arap::Positions reference = arap::bench::readPositions(directory / "ours_clamped.txt");
      agreement = arap::bench::maxRelativeDistance(deformInOurConvention(meshPath, constraints, iterations), reference);
      std::printf(
          "cgal   %-14s %s with ours after %d iterations (started in our convention): max distance %.2e of "
          "the bounding-box diagonal\n",
          name.c_str(), agreement <= kAgreementTolerance ? "agrees" : "DISAGREES", iterations, agreement);
      std::fflush(stdout);
    }

    const arap::Positions reference = arap::bench::readPositions(directory / "ours_clamped.txt");
    nlohmann::json raw = nlohmann::json::array();
    std::vector<double> load, weights, factor, precompute, iteration;
    long vertexCount = 0, faceCount = 0;
    for (int repeat = 0; repeat < repeats; ++repeat) {
      auto start = Clock::now();
      SurfaceMesh mesh = arap::bench::readCgalSurfaceMesh(meshPath);
      const double loadMs = millisecondsSince(start);
      vertexCount = static_cast<long>(mesh.number_of_vertices());
      faceCount = static_cast<long>(mesh.number_of_faces());

      start = Clock::now();
      Deformation deformation(mesh);  // Computes the halfedge weights.
      const double weightsMs = millisecondsSince(start);
      start = Clock::now();
      deformation.insert_roi_vertices(mesh.vertices().begin(), mesh.vertices().end());
      setControls(deformation, constraints);
      const bool factored = deformation.preprocess();  // Assembles and factors the system.
      const double factorMs = millisecondsSince(start);
      if (!factored) throw arap::NumericalError(name + ": CGAL's preprocess() failed to factor the system.");

      start = Clock::now();
      deformation.deform(static_cast<unsigned int>(iterations), 0.0);
      const double solveMs = millisecondsSince(start);
      if (repeat == 0) nativeDistance = arap::bench::maxRelativeDistance(arap::bench::positionsOf(mesh), reference);

      load.push_back(loadMs);
      weights.push_back(weightsMs);
      factor.push_back(factorMs);
      precompute.push_back(weightsMs + factorMs);
      iteration.push_back(solveMs / iterations);
      raw.push_back({{"load_ms", loadMs}, {"weights_ms", weightsMs}, {"factor_ms", factorMs}, {"solve_ms", solveMs}});
    }
    const double peakMb = arap::bench::peakResidentMegabytes();
    const nlohmann::json result = {{"tool", "cgal"},
                                   {"version", CGAL_VERSION_STR},
                                   {"case", name},
                                   {"vertices", vertexCount},
                                   {"faces", faceCount},
                                   {"iterations", iterations},
                                   {"repeats", repeats},
                                   {"weights", "clamped"},
                                   {"peak_mb", peakMb},
                                   {"median_ms",
                                    {{"load", median(load)},
                                     {"weights", median(weights)},
                                     {"factor", median(factor)},
                                     {"precompute", median(precompute)},
                                     {"iteration", median(iteration)}}},
                                   {"agreement",
                                    {{"reference", "ours_clamped.txt"},
                                     {"max_relative_distance", agreement},
                                     {"agrees", agreement <= kAgreementTolerance},
                                     {"tolerance", kAgreementTolerance},
                                     {"native_convention_max_relative_distance", nativeDistance}}},
                                   {"raw", raw}};
    std::printf(
        "cgal   %-14s %8ld vertices  load %9.1f ms  precompute %9.1f ms (weights %.1f, factor %.1f)  per "
        "iteration %8.2f ms  peak %7.1f MB  [median of %d]; CGAL's own convention differs from ours by %.2e\n",
        name.c_str(), vertexCount, median(load), median(precompute), median(weights), median(factor), median(iteration),
        peakMb, repeats, nativeDistance);
    if (!jsonPath.empty()) {
      arap::writeFileAtomically(jsonPath, [&](std::ostream& out) { out << result.dump(1) << '\n'; });
    }
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  } catch (const std::exception& error) {
    std::cerr << "arap_bench_cgal: " << error.what() << '\n';
    return 2;
  }
  return 0;
}
