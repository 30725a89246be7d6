#include "report_binding.h"

#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "arap/deform_report.h"
#include "setting_values.h"

namespace py = pybind11;

namespace arap::python {
namespace {

// As the JSON writes them: a value that is not finite is None.
std::vector<std::optional<double>> finiteOrNone(const std::vector<double>& values) {
  std::vector<std::optional<double>> result;
  for (const double value : values) {
    result.push_back(std::isfinite(value) ? std::optional<double>(value) : std::nullopt);
  }
  return result;
}

// Three significant digits: "4.61e-09", "51.5".
std::string threeDigits(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", value);
  return text;
}

// "1 iteration", "72 iterations"; "1 vertex", "354 vertices".
std::string counted(long count, const std::string& one, const std::string& many) {
  return std::to_string(count) + " " + (count == 1 ? one : many);
}

// "<arap.Report: converged in 72 iterations, about 4.61e-09 of the diagonal from the settled shape, energy 1.23e+03;
// 272 of 354 vertices free; solved in 51.5 ms; no warnings>"
std::string describe(const DeformReport& report) {
  std::string text = "<arap.Report: ";
  text += report.converged ? "converged in " : "not converged after ";
  text += counted(report.iterations, "iteration", "iterations");
  text += report.settledDistance ? ", about " + threeDigits(*report.settledDistance) +
                                       " of the diagonal from the settled shape"
                                 : ", distance to the settled shape not yet known";
  if (!report.energy.empty()) text += ", energy " + threeDigits(report.energy.back());
  text += "; " + std::to_string(report.freeVertices) + " of " + counted(report.vertices, "vertex", "vertices");
  text += " free";
  text += "; solved in " + threeDigits(report.solveMs) + " ms; ";
  text += report.warnings.empty() ? std::string("no warnings")
                                  : counted(static_cast<long>(report.warnings.size()), "warning", "warnings");
  return text + ">";
}

}  // namespace

void bindReport(py::module_& module) {
  py::class_<DeformReport>(
      module, "Report",
      "What Solver.solve() did: the report `arap deform --report` writes, with the same values (to_dict() gives its "
      "JSON object). Distances to the settled shape are fractions of the rest pose's bounding-box diagonal, other "
      "lengths are in the mesh's units, times in milliseconds; a per-iteration list has one entry per iteration.")
      .def_property_readonly(
          "input", [](const DeformReport& r) { return r.input; },
          "The mesh file the solver's mesh was read from (Solver(mesh)), or None (Solver(positions, triangles)).")
      .def_property_readonly(
          "output", [](const DeformReport& r) { return r.output; },
          "The mesh file written: always None here (write_mesh comes after the report; the CLI's names its -o).")
      .def_readonly("vertices", &DeformReport::vertices, "Vertices of the mesh.")
      .def_readonly("faces", &DeformReport::faces,
                    "Polygons of the mesh file (Solver(mesh)), or None (Solver(positions, triangles)).")
      .def_readonly("triangles", &DeformReport::triangles, "Triangles the solver works on (0 for a volume).")
      .def_readonly("tetrahedra", &DeformReport::tetrahedra, "Tetrahedra the solver works on (0 for a surface).")
      .def_readonly("iterations", &DeformReport::iterations, "Iterations this solve ran.")
      .def_readonly("converged", &DeformReport::converged,
                    "True when the solve settled within the tolerance (a fraction of the diagonal).")
      .def_readonly("diagonal", &DeformReport::diagonal,
                    "The rest pose's bounding-box diagonal, in the mesh's units: what the distances are fractions of.")
      .def_readonly("settled_distance", &DeformReport::settledDistance,
                    "The last iterate's estimated distance to the settled shape, a fraction of the diagonal; None "
                    "while the solver has no estimate.")
      .def_readonly("energy", &DeformReport::energy, "The ARAP energy after each iteration (mesh units squared).")
      .def_readonly("max_step", &DeformReport::maxStep,
                    "The largest distance a vertex moved in each iteration, in the mesh's units.")
      .def_readonly("settled_distances", &DeformReport::settledDistances,
                    "Each iteration's settled_distance: a fraction of the diagonal, or None while unknown.")
      .def_property_readonly(
          "contraction", [](const DeformReport& r) { return finiteOrNone(r.contraction); },
          "Each iteration's estimated contraction rate of the plain iteration (no unit; None while unknown).")
      .def_readonly("plain_step", &DeformReport::plainStep,
                    "For each iteration, True when it took the plain local/global step (not an accelerated one).")
      .def_readonly("threads", &DeformReport::threads, "The threads each iteration ran on.")
      .def_readonly("load_ms", &DeformReport::loadMs,
                    "Milliseconds reading the mesh file: None here (the CLI's timings_ms.load).")
      .def_readonly("precompute_ms", &DeformReport::precomputeMs,
                    "Milliseconds of the latest weights and factorization (timings_ms.precompute).")
      .def_readonly("solve_ms", &DeformReport::solveMs, "Milliseconds of all iterations (timings_ms.solve).")
      .def_readonly("local_ms", &DeformReport::localMs,
                    "Milliseconds of each iteration's rotation fit (iteration_timings_ms.local).")
      .def_readonly("rhs_ms", &DeformReport::rhsMs,
                    "Milliseconds of each iteration's right-hand side (iteration_timings_ms.rhs).")
      .def_readonly("global_ms", &DeformReport::globalMs,
                    "Milliseconds of each iteration's back-substitution (iteration_timings_ms.global).")
      .def_property_readonly(
          "solver", [](const DeformReport& r) { return settingsOf(r.solver); },
          "The settings solved with, as Solver takes them: {'max_iterations': int, 'tolerance': float, ...}.")
      .def_readonly("warnings", &DeformReport::warnings,
                    "The solver's warnings from the latest set_constraints (one sentence each).")
      .def_readonly("free_vertices", &DeformReport::freeVertices, "Vertices the global step solved for.")
      .def_readonly("region_vertices", &DeformReport::regionVertices,
                    "Vertices of the constraints' region, or None without one.")
      .def_readonly("domain_vertices", &DeformReport::domainVertices,
                    "Vertices the solve worked on (the free ones' cells and their neighbours).")
      .def(
          "to_dict", [](const DeformReport& r) { return py::module_::import("json").attr("loads")(toJson(r, -1)); },
          "The report as the JSON object `arap deform --report` writes, key for key (times under 'timings_ms' and "
          "'iteration_timings_ms', settings under 'solver'): a new dict of plain Python values each call.")
      .def("__repr__", &describe);
}

}  // namespace arap::python
