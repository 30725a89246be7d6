#include "arap/deform_report.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

#include "arap/mesh.h"

namespace arap {
namespace {

using Json = nlohmann::ordered_json;

// JSON has no infinity: an estimate that does not exist yet is written as null.
std::optional<double> finiteOrNone(double value) {
  return std::isfinite(value) ? std::optional<double>(value) : std::nullopt;
}

template <typename T>
Json orNull(const std::optional<T>& value) {
  return value ? Json(*value) : Json();
}

}  // namespace

DeformReport deformReport(const ArapSolver& solver, const SolveReport& solve, DeformReportInputs inputs) {
  DeformReport report;
  report.input = std::move(inputs.input);
  report.output = std::move(inputs.output);
  report.vertices = static_cast<int>(solver.restPositions().rows());
  report.faces = inputs.faces;
  report.triangles = static_cast<int>(solver.triangles().rows());
  report.tetrahedra = static_cast<int>(solver.tetrahedra().rows());
  report.iterations = solve.iterations;
  report.converged = solve.converged;
  // The rest pose's diagonal: the one the solver's tolerance is a fraction of.
  report.diagonal = boundingBoxDiagonal(solver.restPositions());
  report.settledDistance = finiteOrNone(solve.settledDistance / report.diagonal);
  IterationSeries series = seriesOf(solve);
  report.energy = std::move(series.energy);
  report.maxStep = std::move(series.maxStep);
  for (const double distance : series.settledDistance) {
    report.settledDistances.push_back(finiteOrNone(distance / report.diagonal));
  }
  report.contraction = std::move(series.contraction);
  report.plainStep = std::move(series.plainStep);
  report.threads = std::move(series.threads);
  report.loadMs = inputs.loadMs;
  const PrecomputeTimings& timings = solver.precomputeTimings();
  report.precomputeMs = timings.weightsMs + timings.factorMs;
  report.solveMs = solve.solveMs;
  report.localMs = std::move(series.localMs);
  report.rhsMs = std::move(series.rhsMs);
  report.globalMs = std::move(series.globalMs);
  report.solver = solver.options();
  report.warnings = std::move(inputs.warnings);
  report.freeVertices = solver.freeVertexCount();
  report.regionVertices = inputs.regionVertices;
  report.domainVertices = solver.domainVertexCount();
  return report;
}

std::string toJson(const DeformReport& report, int indent) {
  Json json;
  json["input"] = orNull(report.input);
  json["output"] = orNull(report.output);
  json["vertices"] = report.vertices;
  json["faces"] = orNull(report.faces);
  json["triangles"] = report.triangles;
  json["tetrahedra"] = report.tetrahedra;
  json["iterations"] = report.iterations;
  json["converged"] = report.converged;
  json["diagonal"] = report.diagonal;
  json["settled_distance"] = orNull(report.settledDistance);
  json["energy"] = report.energy;
  json["max_step"] = report.maxStep;
  auto& settled = json["settled_distances"] = Json::array();
  for (const auto& distance : report.settledDistances) settled.push_back(orNull(distance));
  json["contraction"] = report.contraction;  // nlohmann writes a value that is not finite as null.
  json["plain_step"] = report.plainStep;
  json["threads"] = report.threads;
  json["timings_ms"] = {
      {"load", orNull(report.loadMs)}, {"precompute", report.precomputeMs}, {"solve", report.solveMs}};
  json["iteration_timings_ms"] = {{"local", report.localMs}, {"rhs", report.rhsMs}, {"global", report.globalMs}};
  Json solver = Json::object();
  for (const SolverSetting& setting : solverSettings()) {
    const std::string text = setting.get(report.solver);
    // Counts and numbers as JSON numbers (their text is JSON), choices as strings.
    solver[std::string(setting.key)] = setting.kind == SettingKind::Choice ? Json(text) : Json::parse(text);
  }
  json["solver"] = std::move(solver);
  json["warnings"] = report.warnings;
  json["free_vertices"] = report.freeVertices;
  json["region_vertices"] = orNull(report.regionVertices);
  json["domain_vertices"] = report.domainVertices;
  // A path or warning that is not UTF-8 is written with U+FFFD where it is not, rather than not at all.
  return json.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace arap
