// The check of our smoothed-rotations energy against CGAL 5.5's own SRE_ARAP (Surface_mesh_deformation), iterate
// for iterate, in CGAL's convention, on a deformation-survey case (the format of CGAL's
// deform_mesh_for_botsch08_format_sre_arap example, whose cactus is the survey's).
//
//   arap_cgal_sre_check MESH.off CASE.sel CASE.def [--iterations K] [--alpha A] [--tolerance T] [--skip-missing]
//
// Both sides solve the same problem: every vertex in CGAL's region of interest, the survey's fixed vertices and
// handles its control vertices (at rest, and moved by the .def), α as set_sre_arap_alpha takes it, CGAL's
// clamped cotangent weights (ours: --weights clamped). With the whole mesh as its region, CGAL fits the rotations
// in vertex order, one Gauss–Seidel sweep per iteration, as ours does.
//
// CGAL's convention: each deform() iteration is { global step with the current rotations; local step }, the
// rotations starting at the identity, so its first iterate X_1 is plain Laplacian editing. Ours is { local; global }
// from the current positions, with the rotations the solver last fitted (the identity on a fresh solver). Started
// at X_1 with identity rotations, our iteration k is therefore CGAL's iteration k + 1; the check compares
// every one of them. Exit status: 0 when every iterate agrees to the tolerance (relative to the bounding-box
// diagonal), 1 when one does not, 2 on an error, 77 (a skipped test's) when the mesh is missing and --skip-missing
// was given, as the shared meshes are beside a developer's checkout but not a user's.

#include <CGAL/Surface_mesh_deformation.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "arap/errors.h"
#include "arap/selection_io.h"
#include "arap/solver.h"
#include "case_files.h"
#include "cgal_surface_mesh.h"

namespace {

using Point = arap::bench::CgalPoint;
using SurfaceMesh = arap::bench::CgalSurfaceMesh;
using VertexIndex = arap::bench::CgalVertex;
using arap::bench::positionsOf;
using Deformation = CGAL::Surface_mesh_deformation<SurfaceMesh, CGAL::Default, CGAL::Default, CGAL::SRE_ARAP>;

arap::Triangles trianglesOf(const SurfaceMesh& mesh, const std::string& path) {
  arap::Triangles result(static_cast<Eigen::Index>(mesh.number_of_faces()), 3);
  Eigen::Index row = 0;
  for (const auto f : mesh.faces()) {
    int k = 0;
    for (const VertexIndex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k == 3) throw arap::InputError(path + ": face " + std::to_string(row) + " is not a triangle.");
      result(row, k++) = static_cast<int>(v.idx());
    }
    ++row;
  }
  return result;
}

// CGAL's iterates X_1 .. X_K of the case.
std::vector<arap::Positions> cgalIterates(SurfaceMesh mesh, const arap::Constraints& constraints,
                                          const arap::Positions& rest, double alpha, int iterations) {
  Deformation deformation(mesh);
  deformation.set_sre_arap_alpha(alpha);
  deformation.insert_roi_vertices(mesh.vertices().begin(), mesh.vertices().end());
  const std::vector<int> ids = constraints.constrainedVertices();
  const arap::Positions targets = constraints.targets(rest);
  for (std::size_t r = 0; r < ids.size(); ++r) {
    const VertexIndex v(static_cast<SurfaceMesh::size_type>(ids[r]));
    const auto row = static_cast<Eigen::Index>(r);
    deformation.insert_control_vertex(v);
    deformation.set_target_position(v, Point(targets(row, 0), targets(row, 1), targets(row, 2)));
  }
  if (!deformation.preprocess()) throw arap::NumericalError("CGAL's preprocess() failed to factor the system.");
  std::vector<arap::Positions> result;
  for (int k = 0; k < iterations; ++k) {
    deformation.deform(1, 0.0);  // Rotations and solution carry over: K calls are deform(K).
    result.push_back(positionsOf(mesh));
  }
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Checks the smoothed-rotations energy against CGAL's SRE_ARAP, iterate for iterate."};
  std::string meshPath, selPath, defPath;
  int iterations = 20;
  double alpha = 0.02, tolerance = 1e-9;
  app.add_option("mesh", meshPath, "The case's mesh (.off)")->required();
  app.add_option("sel", selPath, "Its deformation-survey selection (.sel)")->required();
  app.add_option("def", defPath, "Its handle transform (.def)")->required();
  app.add_option("-k,--iterations", iterations, "CGAL iterations to compare (at least 2)")
      ->check(CLI::Range(2, 100000));
  app.add_option("--alpha", alpha, "The rotation smoothness α (CGAL's example uses 0.02)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--tolerance", tolerance, "Largest distance allowed, relative to the bounding-box diagonal");
  bool skipMissing = false;
  app.add_flag("--skip-missing", skipMissing, "Exit with 77 (skipped) when the mesh does not exist");
  try {
    app.parse(argc, argv);
    if (skipMissing && !std::filesystem::exists(meshPath)) {
      std::printf("skipped: %s does not exist (the shared meshes are not beside this checkout).\n", meshPath.c_str());
      return 77;
    }
    const SurfaceMesh mesh = arap::bench::readCgalSurfaceMesh(meshPath);
    const arap::Positions rest = positionsOf(mesh);
    const arap::Triangles triangles = trianglesOf(mesh, meshPath);
    const arap::Constraints constraints = arap::readSurveyConstraints(selPath, defPath, static_cast<int>(rest.rows()));
    const std::vector<arap::Positions> cgal = cgalIterates(mesh, constraints, rest, alpha, iterations);

    arap::SolverOptions options;
    options.energy = arap::Energy::SmoothedRotations;
    options.rotationSmoothness = alpha;
    options.weights = arap::Weighting::Clamped;
    options.acceleration = arap::Acceleration::None;
    options.tolerance = 0;
    options.maxIterations = iterations - 1;
    arap::ArapSolver solver(rest, triangles, options);
    solver.setConstraints(constraints, selPath);
    solver.setPositions(cgal.front());
    double worst = 0;
    solver.solve([&](int k, const arap::IterationStats&, const arap::Positions& positions) {
      const double distance = arap::bench::maxRelativeDistance(positions, cgal[static_cast<std::size_t>(k)]);
      worst = std::max(worst, distance);
      if (k == 1 || k + 1 == iterations || (k + 1) % 10 == 0) {
        std::printf("  CGAL iteration %4d: max distance %.2e of the diagonal\n", k + 1, distance);
      }
      return true;
    });
    const bool agrees = worst <= tolerance;
    std::printf(
        "%s: smoothed-rotations (alpha %g) %s CGAL %s's SRE_ARAP over %d iterations: max distance %.2e of "
        "the diagonal (tolerance %.0e)\n",
        meshPath.c_str(), alpha, agrees ? "agrees with" : "DISAGREES with", CGAL_VERSION_STR, iterations, worst,
        tolerance);
    return agrees ? 0 : 1;
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  } catch (const std::exception& error) {
    std::cerr << "arap_cgal_sre_check: " << error.what() << '\n';
    return 2;
  }
}
