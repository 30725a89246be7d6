// `arap deform`: loads a mesh and its constraints, runs the ARAP solver, writes the result and an optional report.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "arap/atomic_file.h"
#include "arap/errors.h"
#include "arap/mesh_io.h"
#include "arap/scene.h"
#include "arap/selection_io.h"
#include "arap/solver.h"
#include "commands.h"

namespace arap::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct DeformArguments {
  std::string input;
  std::string output;
  std::string scene;
  std::string sel;
  std::string def;
  std::string report;
  std::optional<int> maxIterations;
  std::optional<double> tolerance;
  std::optional<Backend> backend;
  std::optional<Weighting> weights;
  std::optional<Energy> energy;
  bool quiet = false;
  bool force = false;
};

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// "0.42 ms", "12.3 ms", "1.85 s": three significant digits, in the unit a person reads best.
std::string formatDuration(double milliseconds) {
  char text[32];
  if (milliseconds >= 1000) {
    std::snprintf(text, sizeof(text), "%.3g s", milliseconds / 1000);
  } else {
    std::snprintf(text, sizeof(text), "%.3g ms", milliseconds);
  }
  return text;
}

// A CLI11 option that takes one of the names an enum is spelled with.
template <typename Enum>
void addChoice(CLI::App& command, const std::string& flag, std::optional<Enum>& target,
               std::optional<Enum> (*parse)(std::string_view), const std::string& help) {
  command
      .add_option_function<std::string>(
          flag,
          [&target, parse, flag](const std::string& name) {
            target = parse(name);
            if (!target) throw CLI::ValidationError(flag, "unknown value \"" + name + "\"");
          },
          help)
      ->type_name("NAME");
}

nlohmann::json reportJson(const DeformArguments& args, const TriMesh& mesh, const SolveReport& report,
                          const SolverOptions& options, double loadMs, double precomputeMs,
                          const std::vector<std::string>& warnings) {
  nlohmann::json json;
  json["input"] = args.input;
  json["output"] = args.output;
  json["vertices"] = mesh.n_vertices();
  json["faces"] = mesh.n_faces();
  json["iterations"] = report.iterations;
  json["converged"] = report.converged;
  auto& energy = json["energy"] = nlohmann::json::array();
  auto& step = json["max_step"] = nlohmann::json::array();
  nlohmann::json local = nlohmann::json::array(), rhs = nlohmann::json::array(), global = nlohmann::json::array();
  for (const auto& stats : report.perIteration) {
    energy.push_back(stats.energy);
    step.push_back(stats.maxStep);
    local.push_back(stats.localMs);
    rhs.push_back(stats.rhsMs);
    global.push_back(stats.globalMs);
  }
  json["timings_ms"] = {{"load", loadMs}, {"precompute", precomputeMs}, {"solve", report.solveMs}};
  json["iteration_timings_ms"] = {{"local", local}, {"rhs", rhs}, {"global", global}};
  json["solver"] = {{"max_iterations", options.maxIterations},
                    {"tolerance", options.tolerance},
                    {"backend", toString(options.backend)},
                    {"weights", toString(options.weights)},
                    {"energy", toString(options.energy)}};
  json["warnings"] = warnings;
  return json;
}

int runDeform(const DeformArguments& args) {
  auto say = [&](const std::string& line) {
    if (!args.quiet) std::cerr << line << "\n";
  };
  std::vector<std::string> warnings;
  auto warn = [&](const std::string& line) {
    warnings.push_back(line);
    std::cerr << "arap: warning: " << line << "\n";
  };

  std::optional<Scene> scene;
  if (!args.scene.empty()) scene = readScene(args.scene);
  fs::path input = args.input;
  if (input.empty()) {
    if (!scene || !scene->mesh) {
      std::cerr << "arap deform: no input mesh: give INPUT, or a scene whose \"mesh\" names one.\n";
      return 1;
    }
    input = *scene->mesh;
  }
  const fs::path output = args.output;
  refuseToOverwriteInput(output, input, args.force);
  checkMeshOutputPath(output);  // Before any long work.

  say("Loading " + input.string() + " ...");
  const auto loadStart = Clock::now();
  const LoadedMesh loaded = readMesh(input);
  const double loadMs = millisecondsSince(loadStart);
  for (const auto& line : loaded.warnings) warn(line);
  for (const auto& line : loaded.notices) say(line);
  const int vertexCount = static_cast<int>(loaded.mesh.n_vertices());
  say("Loaded " + std::to_string(vertexCount) + " vertices and " + std::to_string(loaded.mesh.n_faces()) +
      " triangles in " + formatDuration(loadMs) + ".");

  Constraints constraints;
  std::string constraintSource;
  SolverOptions options;
  if (scene) {
    scene->validate(vertexCount, args.scene);
    constraints = scene->constraints;
    constraintSource = args.scene;
    scene->solver.applyTo(options);
  } else {
    constraints = readSurveyConstraints(args.sel, args.def, vertexCount);
    constraintSource = args.sel;
  }
  if (args.maxIterations) options.maxIterations = *args.maxIterations;
  if (args.tolerance) options.tolerance = *args.tolerance;
  if (args.backend) options.backend = *args.backend;
  if (args.weights) options.weights = *args.weights;
  if (args.energy) options.energy = *args.energy;

  ProgressCallback progress;
  if (!args.quiet) progress = [](const std::string& stage) { std::cerr << "  " << stage << " ...\n"; };
  ArapSolver solver(vertexPositions(loaded.mesh), triangleIndices(loaded.mesh), options, progress);
  solver.setConstraints(constraints, constraintSource);
  for (const auto& line : solver.warnings()) warn(line);
  const PrecomputeTimings& timings = solver.precomputeTimings();
  const double precomputeMs = timings.weightsMs + timings.factorMs;
  say("Precomputed in " + formatDuration(precomputeMs) + "; solving for " +
      std::to_string(solver.freeVertexCount()) + " free vertices.");

  const SolveReport report = solver.solve([&](int iteration, const IterationStats& stats, const Positions&) {
    if (iteration % 10 == 0) {
      say("  iteration " + std::to_string(iteration) + "/" + std::to_string(options.maxIterations) +
          ": energy " + std::to_string(stats.energy) + ", largest step " + std::to_string(stats.maxStep));
    }
    return true;
  });
  say(std::string(report.converged ? "Converged" : "Stopped at the iteration cap") + " after " +
      std::to_string(report.iterations) + " iterations in " + formatDuration(report.solveMs) +
      (report.perIteration.empty() ? "" : "; final energy " + std::to_string(report.perIteration.back().energy)) +
      ".");

  writeMesh(output, solver.positions(), solver.triangles());
  say("Wrote " + output.string() + ".");
  if (!args.report.empty()) {
    const auto json = reportJson(args, loaded.mesh, report, options, loadMs, precomputeMs, warnings);
    writeFileAtomically(args.report, [&](std::ostream& stream) { stream << json.dump(2) << "\n"; });
    say("Wrote " + args.report + ".");
  }
  return 0;
}

}  // namespace

Command addDeformCommand(CLI::App& app) {
  auto args = std::make_shared<DeformArguments>();
  CLI::App* command = app.add_subcommand(
      "deform",
      "Deform a mesh in batch: pin the stable vertices, move the handles, and write the ARAP result.\n"
      "Exit codes: 0 done, 1 usage error, 2 bad input or output, 3 numerical failure.");
  command->add_option("INPUT", args->input, "Mesh to deform (.off, .obj, .ply, .stl); optional with a scene that "
                                            "names its mesh.");
  command->add_option("-o,--output", args->output, "Where to write the deformed mesh (.off, .obj or .ply).")
      ->required();
  auto* scene = command->add_option("--scene", args->scene, "Scene file (JSON) with the constraints and settings.");
  auto* sel = command->add_option("--sel", args->sel, "Deformation-survey selection: one status per vertex "
                                                      "(0 fixed, 1 free, 2 handle).");
  auto* def = command->add_option("--def", args->def, "Deformation-survey handle transform: a 4x4 row-major matrix.");
  scene->excludes(sel)->excludes(def);
  sel->needs(def);
  def->needs(sel);
  command->add_option("--max-iterations", args->maxIterations, "Iteration cap (default 100).")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--tolerance", args->tolerance, "Stop when no vertex moves more than this fraction of the "
                                                      "bounding-box diagonal in an iteration; 0 runs the cap "
                                                      "(default 1e-4).")
      ->check(CLI::NonNegativeNumber);
  addChoice(*command, "--solver", args->backend, &parseBackend, "Factorization: lu or cholesky (default cholesky).");
  addChoice(*command, "--weights", args->weights, &parseWeighting,
            "Edge weights: cotangent, clamped or uniform (default cotangent).");
  addChoice(*command, "--energy", args->energy, &parseEnergy, "Rigid cells: spokes or spokes-and-rims "
                                                              "(default spokes).");
  command->add_option("--report", args->report, "Write a JSON report: iterations, energies, timings.");
  command->add_flag("-q,--quiet", args->quiet, "Print nothing but warnings and errors.");
  command->add_flag("-f,--force", args->force, "Allow the output to replace the input file.");
  command->callback([command, scene, sel] {
    if (scene->count() == 0 && sel->count() == 0) {
      throw CLI::RequiredError("deform needs constraints: --scene FILE, or --sel FILE with --def FILE");
    }
    (void)command;
  });
  return {command, [args] { return runDeform(*args); }};
}

}  // namespace arap::app
