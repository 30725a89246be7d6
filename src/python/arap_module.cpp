// The Python module `arap`: the solver, the mesh files and the scenes of libarap, with numpy arrays in and out, and
// the solver's report as `arap deform --report` writes it (report_binding.cpp). Errors are the library's sentences,
// raised as arap.InputError (a ValueError), arap.OutputError (an OSError) and arap.NumericalError (an
// ArithmeticError); the GIL is released while the solver factors and iterates.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "arap/atomic_file.h"
#include "arap/constraints.h"
#include "arap/deform_report.h"
#include "arap/errors.h"
#include "arap/fill_volume.h"
#include "arap/mesh_document.h"
#include "arap/mesh_io.h"
#include "arap/scene.h"
#include "arap/solver.h"
#include "arap/solver_options.h"
#include "arap/version.h"
#include "arap/vertex_selector.h"
#include "handle_transform.h"
#include "report_binding.h"
#include "setting_values.h"

namespace py = pybind11;

namespace arap::python {
namespace {

/// The settings of `Solver` and `write_mesh`, as their keyword arguments (setting_values.h) give them; each checked
/// by the settings table (InputError naming the setting).
SolverOptions optionsOf(const std::vector<std::pair<std::string_view, std::string>>& settings) {
  SolverOptions options;
  for (const auto& [key, text] : settings) applySolverSetting(options, key, text);
  return options;
}

SolverOptions optionsOf(int maxIterations, double tolerance, const std::string& acceleration, const std::string& energy,
                        double rotationSmoothness, const std::string& weights, const std::string& backend) {
  return optionsOf({{"max_iterations", settingText(maxIterations)},
                    {"tolerance", settingText(tolerance)},
                    {"acceleration", acceleration},
                    {"energy", energy},
                    {"rotation_smoothness", settingText(rotationSmoothness)},
                    {"weights", weights},
                    {"backend", backend}});
}

/// A handle group as Python gives it: (vertex ids, transform), the transform checked by motionOf.
using PyHandle = std::pair<std::vector<int>, py::object>;

/// The solver, with what the report needs and the solver does not know: the mesh file it came from (Solver(mesh))
/// and the region of the latest constraints.
struct Solver {
  ArapSolver arap;
  std::optional<std::string> input;   // The mesh file, for Solver(mesh).
  std::optional<int> faces;           // Its polygons, for Solver(mesh).
  std::optional<int> regionVertices;  // The latest constraints' region.

  void setConstraints(const Constraints& constraints) {
    {
      const py::gil_scoped_release release;
      arap.setConstraints(constraints);
    }
    regionVertices.reset();
    if (constraints.region) regionVertices = static_cast<int>(constraints.region->size());
  }
};

/// Constraints from keywords: `fixed` ids, `handles` as (ids, transform) pairs, `region` ids or None.
Constraints constraintsOf(const std::vector<int>& fixed,
                          const std::vector<PyHandle>& handles, const std::optional<std::vector<int>>& region) {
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
  writeMesh(path, deformedDocument(mesh, *positions, options));  // As `arap deform` writes it.
}

// The module needs numpy for every array it takes or gives; without it pybind11 would fail at the first array with
// "numpy.core.multiarray failed to import", long after the import that should have said so.
void requireNumpy() {
  try {
    py::module_::import("numpy");
  } catch (py::error_already_set& error) {
    if (!error.matches(PyExc_ImportError)) throw;
    throw py::import_error("The module arap needs numpy, which could not be imported (" +
                           std::string(py::str(error.value())) +
                           "); install it with `python3 -m pip install numpy` (Debian: `apt install python3-numpy`).");
  }
}

}  // namespace
}  // namespace arap::python

PYBIND11_MODULE(arap, m) {
  using namespace arap;
  using namespace arap::python;
  requireNumpy();
  m.doc() =
      "As-Rigid-As-Possible surface deformation (Sorkine & Alexa 2007): the solver, mesh files and scenes of "
      "libarap, with numpy arrays (float64 #V x 3 positions, int #F x 3 triangles). Solver.solve() returns a "
      "Report, the same as `arap deform --report` writes.";
  m.attr("__version__") = arap::version();
  m.attr("build_commit") = arap::buildCommit();

  static py::exception<InputError> inputError(m, "InputError", PyExc_ValueError);
  static py::exception<OutputError> outputError(m, "OutputError", PyExc_OSError);
  static py::exception<NumericalError> numericalError(m, "NumericalError", PyExc_ArithmeticError);
  inputError.attr("__doc__") =
      "A file, an argument or a constraint the library refuses; the message names the file and the place.";
  outputError.attr("__doc__") = "A file that could not be written (nothing half-written is left).";
  numericalError.attr("__doc__") =
      "A factorization or an iteration that failed (a degenerate mesh, weights that are not positive definite).";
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
          "fixed", [](const Constraints& c) { return c.stable; }, "The vertices that never move (ids).")
      .def_property_readonly(
          "handles",
          [](const Constraints& c) {
            std::vector<std::vector<int>> groups;
            for (const auto& group : c.handles) groups.push_back(group.vertices);
            return groups;
          },
          "Each handle group's vertices (ids).")
      .def_property_readonly(
          "region", [](const Constraints& c) { return c.region; },
          "The only vertices that may move (ids), or None for all.");

  py::class_<MeshDocument>(m, "Mesh", "A mesh file as read: positions, triangles, and everything else it holds.")
      .def_property_readonly(
          "positions", [](const MeshDocument& d) { return d.positions; }, "#V x 3 float64, in the file's units.")
      .def_property_readonly(
          "triangles", [](const MeshDocument& d) { return d.triangles; },
          "#T x 3 vertex ids: the polygons fan-split from their first corner.")
      .def_property_readonly("face_count", &MeshDocument::faceCount, "Polygons in the file.")
      .def_property_readonly(
          "source", [](const MeshDocument& d) { return d.source; }, "The file it was read from.");

  py::class_<Scene>(m, "Scene", "A scene file: the mesh it names, its constraints and solver settings.")
      .def_property_readonly(
          "mesh", [](const Scene& s) { return s.mesh; },
          "The mesh's path (resolved against the scene's folder), or None.")
      .def_property_readonly(
          "constraints",
          [](const Scene& s) -> const Constraints& {
            if (!s.selectors.empty()) {
              const SceneSelector& first = s.selectors.front();
              throw InputError(first.file + ": " + first.key + ": " + first.selector.description() +
                               " is a selector, which needs the mesh; read the scene with arap.read_scene(path, "
                               "mesh) to resolve it.");
            }
            return s.constraints;
          },
          py::return_value_policy::reference_internal,
          "Its constraints (Solver.set_constraints takes them); raises InputError while selectors are unresolved.")
      .def_property_readonly(
          "baked_count", [](const Scene& s) { return s.baked.size(); },
          "Earlier edits baked before its constraints apply.")
      .def_property_readonly(
          "solver",
          [](const Scene& s) {
            py::dict settings;
            for (const auto& [key, text] : s.solver.values) {
              const SolverSetting* setting = findSolverSetting(key);
              settings[py::str(key)] = setting ? valueOf(*setting, text) : py::str(text);
            }
            return settings;
          },
          "The settings it overrides, typed as Solver takes them ({'energy': 'spokes', 'max_iterations': 50}): "
          "pass them on as Solver(mesh, **scene.solver).");

  bindReport(m);

  m.def(
      "read_mesh", [](const std::filesystem::path& path) { return readMesh(path).mesh; }, py::arg("path"),
      "Reads a .off, .obj, .ply or .stl mesh, checked as `arap deform` checks it; raises InputError naming the "
      "file and the place.");
  m.def(
      "write_mesh",
      [](const std::filesystem::path& path, const MeshDocument& mesh, std::optional<Positions> positions,
         bool overwrite, const std::string& energy, double rotationSmoothness, const std::string& weights) {
        const SolverOptions options = optionsOf(
            {{"energy", energy}, {"rotation_smoothness", settingText(rotationSmoothness)}, {"weights", weights}});
        const py::gil_scoped_release release;
        writeDocument(path, mesh, positions, options, overwrite);
      },
      py::arg("path"), py::arg("mesh"), py::arg("positions") = py::none(), py::arg("overwrite") = false, py::kw_only(),
      settingArgument("energy"), settingArgument("rotation_smoothness"), settingArgument("weights"),
      "Writes `mesh` (with its vertices at `positions`, #V x 3, when given) as the extension says, atomically; "
      "written to the format it was read from, the file comes back whole with only the vertices moved. Its stored "
      "normals turn by the rotations that `energy`, `rotation_smoothness` and `weights` (as Solver takes them: give "
      "the solver's) fit to the motion. An OBJ gets its own material library beside it, named after it, and a "
      "texture that lies outside the output's folder is copied beside it, as for `arap deform`. Refuses to replace "
      "the file the mesh was read from unless overwrite=True; raises OutputError, and InputError for a setting it "
      "does not take.");
  m.def(
      "fill",
      [](const MeshDocument& mesh) {
        const std::string name = mesh.source.empty() ? std::string("the mesh") : mesh.source.string();
        FilledSurface filled;
        {
          const py::gil_scoped_release release;
          filled = fillWithTetrahedra(mesh.positions, mesh.triangles, name);
        }
        return py::make_tuple(std::move(filled.positions), std::move(filled.tetrahedra));
      },
      py::arg("mesh"),
      "Fills the closed surface `mesh` (an arap.Mesh) with tetrahedra, as `arap deform --fill` does, by running "
      "TetGen's `tetgen` program (Debian's tetgen package): returns (positions, tetrahedra), #V + #I x 3 with the "
      "mesh's vertices first and exactly as they are, then those added inside, and #T x 4 vertex ids, positively "
      "oriented. Solve on them with Solver(positions, tetrahedra), then write the surface back with "
      "write_mesh(path, mesh, solver.positions[:len(mesh.positions)]). Raises InputError, in a sentence naming the "
      "remedy, for a surface with a hole, or when tetgen is missing or fails.");
  // Vertex selectors: read_scene resolves a scene's selectors against the mesh it is given; select resolves one.
  m.def(
      "read_scene",
      [](const std::filesystem::path& path, const MeshDocument* mesh) {
        Scene scene = readScene(path);
        if (mesh) {
          scene.resolveSelectors(mesh->positions, mesh->triangles);
          scene.validate(mesh->vertexCount(), path);
        }
        return scene;
      },
      py::arg("path"), py::arg("mesh") = py::none(),
      "Reads a scene file (.json), as `arap deform --scene` does; with `mesh` (an arap.Mesh), resolves its vertex "
      "selectors against the mesh's rest positions and checks its ids against it. Without a mesh, the constraints "
      "of a scene with selectors raise InputError. Raises InputError naming the file and the key.");
  m.def(
      "select",
      [](const MeshDocument& mesh, const py::object& selector) {
        std::string text;
        try {
          // numpy values (a row of mesh.positions as a centre, an np.int64 k) are written as the lists and
          // numbers they hold.
          const py::cpp_function plain([](const py::object& value) -> py::object {
            if (py::hasattr(value, "tolist")) return value.attr("tolist")();
            throw py::type_error("a " + std::string(py::str(py::type::of(value).attr("__name__"))) +
                                 " is not a JSON value");
          });
          text = py::str(py::module_::import("json").attr("dumps")(selector, py::arg("allow_nan") = false,
                                                                   py::arg("default") = plain));
        } catch (py::error_already_set& error) {
          const std::string reason = py::str(error.value());
          throw InputError("selector: cannot be written as JSON (" + reason +
                           "); give a dict such as {\"lowest\": 0.1}, or a list of them.");
        }
        const VertexSelector chosen = VertexSelector::parse(text, "selector", std::filesystem::current_path());
        const std::vector<int> ids = chosen.resolve(mesh.positions, mesh.triangles, "selector");
        return py::array_t<int>(static_cast<py::ssize_t>(ids.size()), ids.data());
      },
      py::arg("mesh"), py::arg("selector"),
      "The ids (ascending numpy int array) of the vertices of `mesh` (an arap.Mesh) that `selector` chooses: a "
      "dict as a scene writes one ({\"lowest\": 0.1}, {\"sphere\": {\"center\": [0, 1, 0], \"radius\": 0.2}}, "
      "...), or a list of them for their union; a \"file\" is found relative to the current directory. Raises "
      "InputError naming the key when the selector is malformed or chooses no vertex.");

  py::class_<Solver>(m, "Solver", "The ARAP solver of one mesh: factors once per constraint set, then iterates.")
      .def(py::init([](const MeshDocument& mesh, int maxIterations, double tolerance, const std::string& acceleration,
                       const std::string& energy, double rotationSmoothness, const std::string& weights,
                       const std::string& backend) {
             const SolverOptions options =
                 optionsOf(maxIterations, tolerance, acceleration, energy, rotationSmoothness, weights, backend);
             const py::gil_scoped_release release;
             Solver solver{ArapSolver(mesh.positions, mesh.triangles, options)};
             if (!mesh.source.empty()) solver.input = mesh.source.string();
             solver.faces = mesh.faceCount();
             return solver;
           }),
           py::arg("mesh"), py::kw_only(), settingArgument("max_iterations"), settingArgument("tolerance"),
           settingArgument("acceleration"), settingArgument("energy"), settingArgument("rotation_smoothness"),
           settingArgument("weights"), settingArgument("backend"),
           "The solver of `mesh` (read_mesh's): its reports name the file and its face count. The settings as "
           "`arap deform` names them: max_iterations (iteration cap of a solve), tolerance (converged within this "
           "fraction of the bounding-box diagonal of the settled shape; 0 runs exactly max_iterations), "
           "acceleration ('lbfgs', 'anderson', 'none'), energy ('spokes-and-rims', 'spokes', 'elements', "
           "'smoothed-rotations'), "
           "rotation_smoothness (α of 'smoothed-rotations', as CGAL's), weights ('cotangent', 'clamped', 'uniform'), "
           "backend ('cholesky', 'lu'); raises InputError for a value a setting does not take.")
      .def(py::init([](const Positions& positions, const Eigen::MatrixXi& elements, int maxIterations, double tolerance,
                       const std::string& acceleration, const std::string& energy, double rotationSmoothness,
                       const std::string& weights, const std::string& backend) {
             const SolverOptions options =
                 optionsOf(maxIterations, tolerance, acceleration, energy, rotationSmoothness, weights, backend);
             if (elements.cols() != 3 && elements.cols() != 4) {
               throw InputError(
                   "The mesh's elements must be triangles (#F x 3 vertex ids) or tetrahedra (#T x 4); "
                   "found " +
                   std::to_string(elements.cols()) + " columns.");
             }
             const py::gil_scoped_release release;
             if (elements.cols() == 4) return Solver{ArapSolver(positions, Tetrahedra(elements), options)};
             return Solver{ArapSolver(positions, Triangles(elements), options)};
           }),
           py::arg("positions"), py::arg("triangles"), py::kw_only(), settingArgument("max_iterations"),
           settingArgument("tolerance"), settingArgument("acceleration"), settingArgument("energy"),
           settingArgument("rotation_smoothness"), settingArgument("weights"), settingArgument("backend"),
           "The solver of the mesh with rest positions `positions` (#V x 3) and `triangles` (#F x 3 vertex ids), or "
           "of the volume with tetrahedra (#T x 4 vertex ids, positively oriented) in their place; settings as for "
           "Solver(mesh). Its reports have no input file and no face count (None).")
      .def(
          "set_constraints",
          [](Solver& solver, const std::vector<int>& fixed, const std::vector<PyHandle>& handles,
             const std::optional<std::vector<int>>& region) {
            solver.setConstraints(constraintsOf(fixed, handles, region));
          },
          py::arg("fixed") = std::vector<int>{}, py::arg("handles") = std::vector<PyHandle>{},
          py::arg("region") = py::none(),
          "Fixes `fixed` (vertex ids), and moves each handle group (ids, transform) by its transform of the rest "
          "positions: a 4 x 4 (last row 0 0 0 1) or 3 x 4 affine matrix, x -> A x + t; `region` (ids) limits what "
          "may move. Factors when the constrained set changed. Raises InputError naming the handle group for a "
          "transform of another shape, and naming the vertex for an id out of range.")
      .def(
          "set_constraints", [](Solver& solver, const Constraints& constraints) { solver.setConstraints(constraints); },
          py::arg("constraints"), "Takes a scene's constraints (Scene.constraints).")
      .def(
          "solve",
          [](Solver& solver, std::optional<int> maxIterations, std::optional<double> tolerance) {
            SolverOptions options = solver.arap.options();
            if (maxIterations) options.maxIterations = *maxIterations;
            if (tolerance) options.tolerance = *tolerance;
            const py::gil_scoped_release release;
            if (maxIterations || tolerance) solver.arap.setOptions(options);  // Checks them (InputError).
            const SolveReport solve = solver.arap.solve();
            DeformReportInputs known;
            known.input = solver.input;
            known.faces = solver.faces;
            known.regionVertices = solver.regionVertices;
            known.warnings = solver.arap.warnings();
            return deformReport(solver.arap, solve, std::move(known));
          },
          py::arg("max_iterations") = py::none(), py::arg("tolerance") = py::none(),
          "Iterates from the current positions until settled within `tolerance` (a fraction of the diagonal) or "
          "at `max_iterations` (given, they stay the solver's settings); returns the Report, the same as "
          "`arap deform --report` writes (Report.to_dict()).")
      .def_property_readonly(
          "positions", [](const Solver& s) { return s.arap.positions(); },
          "The current positions (#V x 3 float64, a copy).")
      .def_property_readonly(
          "positions_view", [](const Solver& s) -> const Positions& { return s.arap.positions(); },
          py::return_value_policy::reference_internal,
          "The current positions without a copy: a read-only #V x 3 view of the solver's own array (Fortran order), "
          "which every later solve, set_constraints, reset_to_rest or bake updates in place; it keeps the solver "
          "alive.")
      .def_property_readonly(
          "rest_positions", [](const Solver& s) { return s.arap.restPositions(); },
          "The rest pose (#V x 3 float64, a copy): the mesh's positions, or the shape the latest bake() kept.")
      .def_property_readonly(
          "triangles", [](const Solver& s) { return s.arap.triangles(); },
          "The triangles (#F x 3 vertex ids; none for a volume).")
      .def_property_readonly(
          "tetrahedra", [](const Solver& s) { return s.arap.tetrahedra(); },
          "The tetrahedra (#T x 4 vertex ids; none for a surface).")
      .def_property_readonly(
          "settings", [](const Solver& s) { return settingsOf(s.arap.options()); },
          "Every setting as Solver takes them: {'max_iterations': 1000, 'tolerance': 0.0001, ...}.")
      .def_property_readonly(
          "warnings", [](const Solver& s) { return s.arap.warnings(); },
          "The warnings of the latest set_constraints (components held in place for want of a constraint, "
          "negative weights under the spokes energy), one sentence each.")
      .def(
          "reset_to_rest", [](Solver& s) { s.arap.resetToRest(); },
          "Puts every vertex back at its rest position (constrained ones at their targets).")
      .def(
          "bake", [](Solver& s) { s.arap.bake(); },
          "Makes the current shape the rest pose, so that the next set_constraints starts a new edit from it.");
}
