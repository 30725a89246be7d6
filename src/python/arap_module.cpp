// The Python module `arap`: the solver, the mesh files and the scenes of libarap, with numpy arrays in and out.
// Errors are the library's sentences, raised as arap.InputError (a ValueError), arap.OutputError (an OSError) and
// arap.NumericalError (an ArithmeticError); the GIL is released while the solver factors and iterates.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arap/atomic_file.h"
#include "arap/constraints.h"
#include "arap/errors.h"
#include "arap/mesh_document.h"
#include "arap/mesh_io.h"
#include "arap/scene.h"
#include "arap/solver.h"
#include "arap/solver_options.h"
#include "arap/version.h"

namespace py = pybind11;

namespace arap::python {
namespace {

/// An affine map as Python hands it: 4 by 4 (its last row 0 0 0 1) or 3 by 4, x -> A x + t.
using Affine = Eigen::Matrix<double, Eigen::Dynamic, 4>;

HandleMotion motionOf(const Affine& transform, std::size_t group) {
  const std::string where = "handles[" + std::to_string(group) + "]";
  if (transform.rows() != 3 && transform.rows() != 4) {
    throw InputError(where + ": a transform is a 3 by 4 or 4 by 4 matrix, but this one has " +
                     std::to_string(transform.rows()) + " rows.");
  }
  if (transform.rows() == 4 && transform.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    throw InputError(where + ": the last row of a 4 by 4 transform must be 0 0 0 1.");
  }
  HandleMotion motion;
  motion.linear = transform.topLeftCorner<3, 3>();
  motion.center = Eigen::Vector3d::Zero();  // x -> A (x - 0) + 0 + t
  motion.translation = transform.topRightCorner<3, 1>();
  return motion;
}

/// The solver's settings from keywords: each as the CLI and the scene spell it ("spokes-and-rims", 1000, 1e-4).
SolverOptions optionsOf(const py::kwargs& settings) {
  SolverOptions options;
  for (const auto& [key, value] : settings) {
    const std::string name = py::str(key);
    applySolverSetting(options, name, std::string(py::str(value)));  // 1000 and 1e-4 as Python writes them.
  }
  return options;
}

py::dict settingsOf(const SolverOptions& options) {
  py::dict settings;
  for (const SolverSetting& setting : solverSettings()) {
    const std::string text = setting.get(options);
    const std::string key(setting.key);
    if (setting.kind == SettingKind::Count) {
      settings[key.c_str()] = std::stoi(text);
    } else if (setting.kind == SettingKind::Number) {
      settings[key.c_str()] = std::stod(text);
    } else {
      settings[key.c_str()] = text;
    }
  }
  return settings;
}

py::dict reportOf(const SolveReport& report) {
  const IterationSeries series = seriesOf(report);
  py::dict result;
  result["iterations"] = report.iterations;
  result["converged"] = report.converged;
  result["settled_distance"] = report.settledDistance;
  result["energy"] = series.energy;
  result["max_step"] = series.maxStep;
  result["plain_step"] = series.plainStep;
  result["threads"] = series.threads;
  result["solve_ms"] = report.solveMs;
  result["iteration_ms"] =
      py::dict(py::arg("local") = series.localMs, py::arg("rhs") = series.rhsMs, py::arg("global") = series.globalMs);
  return result;
}

/// Constraints from keywords: `fixed` ids, `handles` as (ids, transform) pairs, `region` ids or None.
Constraints constraintsOf(const std::vector<int>& fixed,
                          const std::vector<std::pair<std::vector<int>, Affine>>& handles,
                          const std::optional<std::vector<int>>& region) {
  Constraints constraints;
  constraints.stable = fixed;
  for (std::size_t g = 0; g < handles.size(); ++g) {
    HandleGroup group;
    group.vertices = handles[g].first;
    group.motion = motionOf(handles[g].second, g);
    constraints.handles.push_back(std::move(group));
  }
  constraints.region = region;
  return constraints;
}

void writeDocument(const std::filesystem::path& path, const MeshDocument& mesh,
                   const std::optional<Positions>& positions, const SolverOptions& options, bool overwrite) {
  refuseToOverwriteInput(path, mesh.source, overwrite);
  checkMeshOutputPath(path);
  if (!positions) {
    writeMesh(path, mesh);
    return;
  }
  MeshDocument moved = mesh;
  // As `arap deform` does: stored normals turn with their vertices' fitted rotations.
  applyDeformation(moved, *positions,
                   mesh.storesNormals() ? fitVertexRotations(mesh.positions, mesh.triangles, *positions, options)
                                        : std::vector<Eigen::Matrix3d>{});
  writeMesh(path, moved);
}

}  // namespace
}  // namespace arap::python

PYBIND11_MODULE(arap, m) {
  using namespace arap;
  using namespace arap::python;
  m.doc() =
      "As-Rigid-As-Possible surface deformation (Sorkine & Alexa 2007): the solver, mesh files and scenes of "
      "libarap, with numpy arrays (float64 #V x 3 positions, int #F x 3 triangles).";
  m.attr("__version__") = arap::version();
  m.attr("build_commit") = arap::buildCommit();

  static py::exception<InputError> inputError(m, "InputError", PyExc_ValueError);
  static py::exception<OutputError> outputError(m, "OutputError", PyExc_OSError);
  static py::exception<NumericalError> numericalError(m, "NumericalError", PyExc_ArithmeticError);
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const InputError& e) {
      inputError(e.what());
    } catch (const OutputError& e) {
      outputError(e.what());
    } catch (const NumericalError& e) {
      numericalError(e.what());
    }
  });

  py::class_<Constraints>(m, "Constraints", "A constraint set: fixed vertices, handle groups and a region.")
      .def_property_readonly(
          "fixed", [](const Constraints& c) { return c.stable; }, "The vertices that never move.")
      .def_property_readonly(
          "handles",
          [](const Constraints& c) {
            std::vector<std::vector<int>> groups;
            for (const auto& group : c.handles) groups.push_back(group.vertices);
            return groups;
          },
          "Each handle group's vertices.")
      .def_property_readonly(
          "region", [](const Constraints& c) { return c.region; }, "The only vertices that may move, or None for all.");

  py::class_<MeshDocument>(m, "Mesh", "A mesh file as read: positions, triangles, and everything else it holds.")
      .def_property_readonly(
          "positions", [](const MeshDocument& d) { return d.positions; }, "#V x 3 float64.")
      .def_property_readonly(
          "triangles", [](const MeshDocument& d) { return d.triangles; },
          "#T x 3 vertex ids: the polygons fan-split from their first corner.")
      .def_property_readonly("face_count", &MeshDocument::faceCount, "Polygons in the file.")
      .def_property_readonly(
          "source", [](const MeshDocument& d) { return d.source; }, "The file it was read from.");

  py::class_<Scene>(m, "Scene", "A scene file: the mesh it names, its constraints and solver settings.")
      .def_property_readonly(
          "mesh", [](const Scene& s) { return s.mesh; }, "The mesh's path, or None.")
      .def_readonly("constraints", &Scene::constraints, "Its constraints (Solver.set_constraints takes them).")
      .def_property_readonly(
          "baked_count", [](const Scene& s) { return s.baked.size(); },
          "Earlier edits baked before its constraints apply.")
      .def_property_readonly(
          "solver",
          [](const Scene& s) {
            py::dict settings;
            for (const auto& [key, value] : s.solver.values) settings[key.c_str()] = value;
            return settings;
          },
          "The settings it overrides, as text (pass them to Solver as keywords).");

  m.def(
      "read_mesh", [](const std::filesystem::path& path) { return readMesh(path).mesh; }, py::arg("path"),
      "Reads a .off, .obj, .ply or .stl mesh, checked as `arap deform` checks it; raises InputError naming the "
      "file and the place.");
  m.def(
      "write_mesh",
      [](const std::filesystem::path& path, const MeshDocument& mesh, std::optional<Positions> positions,
         bool overwrite, const py::kwargs& settings) {
        const SolverOptions options = optionsOf(settings);
        const py::gil_scoped_release release;
        writeDocument(path, mesh, positions, options, overwrite);
      },
      py::arg("path"), py::arg("mesh"), py::arg("positions") = py::none(), py::arg("overwrite") = false,
      "Writes `mesh` (with its vertices at `positions`, #V x 3, when given) as the extension says, atomically; "
      "written to the format it was read from, the file comes back whole with only the vertices moved, and its "
      "stored normals turned by the rotations the solver's settings (keywords, as Solver's: energy, weights) fit "
      "to the motion. Refuses to replace the file the mesh was read from unless overwrite=True; raises "
      "OutputError.");
  m.def("read_scene", &readScene, py::arg("path"),
        "Reads a scene file (.json), as `arap deform --scene` does; raises InputError naming the file and the key.");

  py::class_<ArapSolver>(m, "Solver", "The ARAP solver of one mesh: factors once per constraint set, then iterates.")
      .def(py::init([](const Positions& positions, const Triangles& triangles, const py::kwargs& settings) {
             const SolverOptions options = optionsOf(settings);
             const py::gil_scoped_release release;
             return ArapSolver(positions, triangles, options);
           }),
           py::arg("positions"), py::arg("triangles"),
           "Solver(V, F, **settings): V the rest positions (#V x 3), F the triangles (#F x 3); settings as "
           "`arap deform` names them: energy, weights, acceleration, backend, max_iterations, tolerance.")
      .def(
          "set_constraints",
          [](ArapSolver& solver, const std::vector<int>& fixed,
             const std::vector<std::pair<std::vector<int>, Affine>>& handles,
             const std::optional<std::vector<int>>& region) {
            const Constraints constraints = constraintsOf(fixed, handles, region);
            const py::gil_scoped_release release;
            solver.setConstraints(constraints);
          },
          py::arg("fixed") = std::vector<int>{},
          py::arg("handles") = std::vector<std::pair<std::vector<int>, Affine>>{}, py::arg("region") = py::none(),
          "Fixes `fixed`, and moves each handle group (ids, transform) by its 4 x 4 or 3 x 4 affine transform of the "
          "rest positions; `region` limits what may move. Factors when the constrained set changed.")
      .def(
          "set_constraints",
          [](ArapSolver& solver, const Constraints& constraints) {
            const py::gil_scoped_release release;
            solver.setConstraints(constraints);
          },
          py::arg("constraints"), "Takes a scene's constraints.")
      .def(
          "solve",
          [](ArapSolver& solver, std::optional<int> maxIterations, std::optional<double> tolerance) {
            SolverOptions options = solver.options();
            if (maxIterations) options.maxIterations = *maxIterations;
            if (tolerance) options.tolerance = *tolerance;
            SolveReport report;
            {
              const py::gil_scoped_release release;
              if (maxIterations || tolerance) solver.setOptions(options);  // Checks them (InputError).
              report = solver.solve();
            }
            return reportOf(report);
          },
          py::arg("max_iterations") = py::none(), py::arg("tolerance") = py::none(),
          "Iterates from the current positions until settled within `tolerance` of the diagonal or "
          "`max_iterations` (given, they stay the solver's settings); returns the report (iterations, converged, "
          "settled_distance, energy per iteration, "
          "threads, times).")
      .def_property_readonly(
          "positions", [](const ArapSolver& s) { return s.positions(); }, "The current positions (#V x 3, a copy).")
      .def_property_readonly(
          "positions_view", [](const ArapSolver& s) -> const Positions& { return s.positions(); },
          py::return_value_policy::reference_internal,
          "The current positions without a copy: a read-only #V x 3 view of the solver's own array (Fortran order), "
          "which every later solve, set_constraints, reset_to_rest or bake updates in place; it keeps the solver "
          "alive.")
      .def_property_readonly("rest_positions", [](const ArapSolver& s) { return s.restPositions(); })
      .def_property_readonly("triangles", [](const ArapSolver& s) { return s.triangles(); })
      .def_property_readonly("settings", [](const ArapSolver& s) { return settingsOf(s.options()); })
      .def_property_readonly("warnings", &ArapSolver::warnings)
      .def("reset_to_rest", &ArapSolver::resetToRest, "Puts every vertex back at its rest position.")
      .def("bake", &ArapSolver::bake, "Makes the current shape the rest pose.");
}
