#include "arap/deform_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "test_meshes.h"

namespace arap {
namespace {

using Json = nlohmann::ordered_json;

// The bottom tenth of `mesh` (along y) fixed and the top tenth moved by a fifth of the diagonal along x.
Constraints pulledTop(const Positions& p) {
  const double lo = p.col(1).minCoeff();
  const double hi = p.col(1).maxCoeff();
  Constraints constraints;
  HandleGroup top;
  for (int v = 0; v < p.rows(); ++v) {
    if (p(v, 1) <= lo + 0.1 * (hi - lo)) constraints.stable.push_back(v);
    if (p(v, 1) >= hi - 0.1 * (hi - lo)) top.vertices.push_back(v);
  }
  top.motion.center = Eigen::Vector3d::Zero();
  top.motion.translation = Eigen::Vector3d(0.2 * boundingBoxDiagonal(p), 0, 0);
  constraints.handles.push_back(top);
  return constraints;
}

TEST(DeformReport, GivesDistancesAsFractionsOfTheRestDiagonalAndTheSolversCounts) {
  for (const auto& [name, mesh] : test::meshFamily()) {
    ArapSolver solver(mesh.positions, mesh.triangles);
    solver.setConstraints(pulledTop(mesh.positions));
    const SolveReport solve = solver.solve();
    const DeformReport report = deformReport(solver, solve, {});
    const double diagonal = boundingBoxDiagonal(mesh.positions);
    EXPECT_EQ(report.diagonal, diagonal) << name;
    ASSERT_TRUE(std::isfinite(solve.settledDistance)) << name;
    EXPECT_EQ(report.settledDistance, solve.settledDistance / diagonal) << name;
    ASSERT_EQ(report.settledDistances.size(), solve.perIteration.size()) << name;
    for (std::size_t k = 0; k < solve.perIteration.size(); ++k) {
      const double distance = solve.perIteration[k].settledDistance;
      if (std::isfinite(distance)) {
        EXPECT_EQ(report.settledDistances[k], distance / diagonal) << name << " iteration " << k + 1;
      } else {
        EXPECT_FALSE(report.settledDistances[k].has_value()) << name << " iteration " << k + 1;
      }
      EXPECT_EQ(report.energy[k], solve.perIteration[k].energy) << name;
    }
    EXPECT_EQ(report.iterations, solve.iterations) << name;
    EXPECT_EQ(report.vertices, mesh.positions.rows()) << name;
    EXPECT_EQ(report.triangles, mesh.triangles.rows()) << name;
    EXPECT_EQ(report.freeVertices, solver.freeVertexCount()) << name;
    EXPECT_EQ(report.domainVertices, solver.domainVertexCount()) << name;
    EXPECT_EQ(report.precomputeMs, solver.precomputeTimings().weightsMs + solver.precomputeTimings().factorMs);
  }
}

TEST(DeformReport, WritesNullForWhatTheCallerDoesNotKnowAndForEstimatesThatDoNotExist) {
  const MeshData mesh = makeGrid(2.0, 6);
  ArapSolver solver(mesh.positions, mesh.triangles);
  solver.setConstraints(pulledTop(mesh.positions));
  SolveReport solve;
  solve.iterations = 1;
  solve.settledDistance = std::numeric_limits<double>::infinity();
  IterationStats stats;
  stats.energy = 2.5;
  stats.settledDistance = std::numeric_limits<double>::infinity();
  stats.contraction = std::numeric_limits<double>::quiet_NaN();
  solve.perIteration.push_back(stats);

  const Json unknown = Json::parse(toJson(deformReport(solver, solve, {})));
  for (const char* key : {"input", "output", "faces", "settled_distance", "region_vertices"}) {
    EXPECT_TRUE(unknown[key].is_null()) << key;
  }
  EXPECT_TRUE(unknown["timings_ms"]["load"].is_null());
  EXPECT_TRUE(unknown["settled_distances"][0].is_null());
  EXPECT_TRUE(unknown["contraction"][0].is_null());
  EXPECT_EQ(unknown["energy"][0], 2.5);
  EXPECT_EQ(unknown["warnings"], Json::array());

  DeformReportInputs inputs;
  inputs.input = "in.off";
  inputs.output = "out.obj";
  inputs.loadMs = 1.5;
  inputs.faces = 7;
  inputs.regionVertices = 3;
  inputs.warnings = {"first", "second"};
  const Json known = Json::parse(toJson(deformReport(solver, solve, inputs)));
  EXPECT_EQ(known["input"], "in.off");
  EXPECT_EQ(known["output"], "out.obj");
  EXPECT_EQ(known["timings_ms"]["load"], 1.5);
  EXPECT_EQ(known["faces"], 7);
  EXPECT_EQ(known["region_vertices"], 3);
  EXPECT_EQ(known["warnings"], Json::array({"first", "second"}));
}

TEST(DeformReport, JsonReadsBackEveryNumberExactlyAndTheSettingsTyped) {
  const MeshData mesh = makeIcosphere(2);
  SolverOptions options;
  options.tolerance = 1.0 / 3.0;  // no short decimal
  options.maxIterations = 7;
  ArapSolver solver(mesh.positions, mesh.triangles, options);
  solver.setConstraints(pulledTop(mesh.positions));
  const DeformReport report = deformReport(solver, solver.solve(), {});
  const Json json = Json::parse(toJson(report, -1));
  EXPECT_EQ(json["diagonal"].get<double>(), report.diagonal);
  ASSERT_EQ(json["energy"].size(), report.energy.size());
  for (std::size_t k = 0; k < report.energy.size(); ++k) EXPECT_EQ(json["energy"][k].get<double>(), report.energy[k]);
  EXPECT_EQ(json["solver"]["max_iterations"], 7);
  EXPECT_EQ(json["solver"]["tolerance"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(json["solver"]["energy"], "spokes-and-rims");
  EXPECT_EQ(toJson(report, -1).find('\n'), std::string::npos);  // -1: one line
}

}  // namespace
}  // namespace arap
