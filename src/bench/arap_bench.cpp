// arap_bench: times our ARAP solver on one case per process (so that peak memory is that case's), and writes the
// files through which the peers (peers/libigl_arap.py, arap_bench_cgal) get the same case and check their results
// against ours. run.sh drives it; see README.md beside this file.
//
//   arap_bench time CASE [--iterations K] [--repeats R] [--weights W] [--json FILE]
//   arap_bench export CASE --dir DIR [--iterations K]
//   arap_bench settle CASE [--within W] [--tolerance T] [--plain-cap N] [--energy E] [--json FILE]
//   arap_bench agree CASE_A CASE_B [--iterations K] [--json FILE]
//
// CASE is bar:CELLS, solid:CELLS (a volume of tetrahedra), a scene file, a survey .sel or a mesh path (bench_case.h).

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "arap/atomic_file.h"
#include "arap/errors.h"
#include "arap/mesh_io.h"
#include "arap/solver.h"
#include "arap/volume_mesh.h"
#include "bandwidth.h"
#include "bench_case.h"
#include "candidates.h"
#include "case_files.h"
#include "file_io.h"
#include "measure.h"
#include "median.h"
#include "peak_memory.h"
#ifdef ARAP_WITH_CHOLMOD
#include "factor_compare.h"
#endif
#include "settle.h"

namespace {

using arap::bench::Clock;
using arap::bench::median;
using arap::bench::millisecondsSince;

// The paper's iteration, as the peers run it: spokes cells, no acceleration, exactly `iterations` steps.
arap::SolverOptions peerOptions(int iterations, const std::string& weights) {
  arap::SolverOptions options;
  options.maxIterations = iterations;
  options.tolerance = 0;
  options.acceleration = arap::Acceleration::None;
  options.energy = arap::Energy::Spokes;
  arap::applySolverSetting(options, "weights", weights);
  return options;
}

// What arap::deform does for a surface, for the case's surface or volume alike.
arap::SolveReport deformCase(const arap::bench::BenchCase& benchCase, const arap::SolverOptions& options,
                             arap::Positions& result) {
  arap::ArapSolver solver = arap::bench::solverOf(benchCase, options);
  solver.setConstraints(benchCase.constraints, benchCase.name);
  arap::SolveReport report = solver.solve();
  result = solver.positions();
  return report;
}

double mean(const std::vector<double>& values) {
  double total = 0;
  for (const double v : values) total += v;
  return values.empty() ? 0 : total / static_cast<double>(values.size());
}

struct TimeSettings {
  std::string spec;
  int iterations = 10;
  int repeats = 3;
  std::string weights = "cotangent";
  std::string jsonPath;
};

// Each repeat starts from nothing: load, weights, factorization, then exactly `iterations` iterations.
void runTime(const TimeSettings& settings) {
  const arap::SolverOptions options = peerOptions(settings.iterations, settings.weights);

  nlohmann::json raw = nlohmann::json::array();
  std::vector<double> load, weights, factor, analyze, numeric, setup, precompute, iteration, local, rhs, global, other;
  std::vector<double> retarget;
  std::string ordering;
  double factorEntries = 0;
  std::string name, source;
  long vertices = 0, faces = 0, tetrahedra = 0, freeVertices = 0, domainVertices = 0;
  double finalEnergy = 0;
  for (int repeat = 0; repeat < settings.repeats; ++repeat) {
    arap::bench::BenchCase benchCase = arap::bench::loadBenchCase(settings.spec);
    name = benchCase.name;
    source = benchCase.source;
    vertices = static_cast<long>(benchCase.rest.rows());
    faces = static_cast<long>(benchCase.triangles.rows());
    tetrahedra = static_cast<long>(benchCase.tetrahedra.rows());

    auto start = Clock::now();
    arap::ArapSolver solver = arap::bench::moveIntoSolver(benchCase, options);
    const double constructorMs = millisecondsSince(start);
    start = Clock::now();
    solver.setConstraints(benchCase.constraints, benchCase.name);
    const double setConstraintsMs = millisecondsSince(start);
    const arap::SolveReport report = solver.solve();
    // What a dragged handle costs before its first iteration: the same constraints with the handles' targets moved.
    arap::Constraints moved = benchCase.constraints;
    for (auto& group : moved.handles) group.motion.translation += Eigen::Vector3d(1e-3, 0, 0);
    start = Clock::now();
    solver.setConstraints(moved, benchCase.name);
    retarget.push_back(millisecondsSince(start));
    if (report.iterations != settings.iterations) {
      throw arap::NumericalError(benchCase.name + ": the solver ran " + std::to_string(report.iterations) +
                                 " iterations instead of the " + std::to_string(settings.iterations) + " asked for.");
    }
    freeVertices = solver.freeVertexCount();
    domainVertices = solver.domainVertexCount();

    const arap::IterationSeries series = arap::seriesOf(report);
    finalEnergy = series.energy.empty() ? 0 : series.energy.back();
    const arap::PrecomputeTimings& timings = solver.precomputeTimings();
    const double perIteration = report.solveMs / settings.iterations;
    load.push_back(benchCase.loadMs);
    weights.push_back(timings.weightsMs);
    factor.push_back(timings.factorMs);
    analyze.push_back(timings.analyzeMs);
    numeric.push_back(timings.numericMs);
    setup.push_back(timings.factorSetupMs);
    ordering = timings.ordering;
    factorEntries = timings.factorEntries;
    precompute.push_back(constructorMs + setConstraintsMs);
    iteration.push_back(perIteration);
    local.push_back(mean(series.localMs));
    rhs.push_back(mean(series.rhsMs));
    global.push_back(mean(series.globalMs));
    // What solve() spends beyond the three phases: the energy and step of each iteration, copying positions.
    other.push_back(perIteration - local.back() - rhs.back() - global.back());
    raw.push_back({{"load_ms", benchCase.loadMs},
                   {"constructor_ms", constructorMs},
                   {"weights_ms", timings.weightsMs},
                   {"set_constraints_ms", setConstraintsMs},
                   {"factor_ms", timings.factorMs},
                   {"analyze_ms", timings.analyzeMs},
                   {"numeric_ms", timings.numericMs},
                   {"factor_setup_ms", timings.factorSetupMs},
                   {"ordering", timings.ordering},
                   {"factor_entries", timings.factorEntries},
                   {"solve_ms", report.solveMs},
                   {"local_ms", series.localMs},
                   {"rhs_ms", series.rhsMs},
                   {"global_ms", series.globalMs},
                   {"threads", series.threads},
                   {"energy", series.energy}});
  }

  const double peakMb = arap::bench::peakResidentMegabytes();
  const nlohmann::json result = {{"tool", "ours"},
                                 {"case", name},
                                 {"source", source},
                                 {"vertices", vertices},
                                 {"faces", faces},
                                 {"tetrahedra", tetrahedra},
                                 {"free_vertices", freeVertices},
                                 {"domain_vertices", domainVertices},
                                 {"iterations", settings.iterations},
                                 {"repeats", settings.repeats},
                                 {"weights", settings.weights},
                                 {"backend", std::string(arap::toString(options.backend))},
                                 {"final_energy", finalEnergy},
                                 {"peak_mb", peakMb},
                                 {"ordering", ordering},
                                 {"factor_entries", factorEntries},
                                 {"median_ms",
                                  {{"load", median(load)},
                                   {"weights", median(weights)},
                                   {"factor", median(factor)},
                                   {"analyze", median(analyze)},
                                   {"numeric", median(numeric)},
                                   {"factor_setup", median(setup)},
                                   {"retarget", median(retarget)},
                                   {"precompute", median(precompute)},
                                   {"iteration", median(iteration)},
                                   {"local", median(local)},
                                   {"rhs", median(rhs)},
                                   {"global", median(global)},
                                   {"other", median(other)}}},
                                 {"raw", raw}};
  std::printf(
      "ours  %-14s %8ld vertices  load %9.1f ms  precompute %9.1f ms (weights %.1f, factor %.1f = analyze %.1f + "
      "numeric %.1f + setup %.1f, %s, %.3g entries)  per iteration %8.2f ms (local %.2f, rhs %.2f, global %.2f, other "
      "%.2f)  new targets %.2f ms  peak %7.1f MB  [median of %d]\n",
      name.c_str(), vertices, median(load), median(precompute), median(weights), median(factor), median(analyze),
      median(numeric), median(setup), ordering.c_str(), factorEntries, median(iteration), median(local), median(rhs),
      median(global), median(other), median(retarget), peakMb, settings.repeats);
  if (!settings.jsonPath.empty()) {
    arap::writeFileAtomically(settings.jsonPath, [&](std::ostream& out) { out << result.dump(1) << '\n'; });
  }
}

struct ExportSettings {
  std::string spec;
  std::string directory;
  int iterations = 10;
};

// The case for the peers, and our results after exactly `iterations` iterations with each peer's weights: a surface
// as mesh.off with both weights (libigl's and CGAL's), a volume as mesh.mesh with libigl's only (CGAL deforms
// surfaces only).
void runExport(const ExportSettings& settings) {
  const std::filesystem::path directory(settings.directory);
  std::filesystem::create_directories(directory);
  const arap::bench::BenchCase benchCase = arap::bench::loadBenchCase(settings.spec);
  // One mesh file per folder: a stale one of the other kind would tell the peers the wrong case.
  const char* meshFile = benchCase.isVolume() ? "mesh.mesh" : "mesh.off";
  std::filesystem::remove(directory / (benchCase.isVolume() ? "mesh.off" : "mesh.mesh"));
  if (benchCase.isVolume()) std::filesystem::remove(directory / "ours_clamped.txt");
  if (benchCase.isVolume()) {
    arap::VolumeDocument volume;
    volume.format = arap::VolumeFormat::Medit;
    volume.positions = benchCase.rest;
    volume.tetrahedra = benchCase.tetrahedra;
    arap::writeVolumeMesh(directory / meshFile, volume);
  } else {
    arap::writeMesh(directory / meshFile, benchCase.rest, benchCase.triangles);
  }
  benchCase.constraints.validate(static_cast<int>(benchCase.rest.rows()), benchCase.name);
  arap::bench::ConstraintTargets targets{benchCase.constraints.constrainedVertices(),
                                         benchCase.constraints.targets(benchCase.rest)};
  arap::bench::writeConstraintTargets(directory / "constraints.txt", targets);

  nlohmann::json description = {{"case", benchCase.name},
                                {"source", benchCase.source},
                                {"mesh", meshFile},
                                {"vertices", benchCase.rest.rows()},
                                {"faces", benchCase.triangles.rows()},
                                {"tetrahedra", benchCase.tetrahedra.rows()},
                                {"constrained", targets.ids.size()},
                                {"iterations", settings.iterations},
                                {"diagonal", arap::boundingBoxDiagonal(benchCase.rest)}};
  std::vector<std::string> weightings = {"cotangent"};
  if (!benchCase.isVolume()) weightings.emplace_back("clamped");
  for (const std::string& weights : weightings) {
    const arap::SolverOptions options = peerOptions(settings.iterations, weights);
    arap::Positions result;
    const arap::SolveReport report = deformCase(benchCase, options, result);
    arap::bench::writePositions(directory / ("ours_" + weights + ".txt"), result);
    description["energy_" + weights] = report.perIteration.empty() ? 0.0 : report.perIteration.back().energy;
  }
  arap::writeFileAtomically(directory / "case.json", [&](std::ostream& out) { out << description.dump(1) << '\n'; });
  std::printf("exported %s (%ld vertices, %zu constrained) to %s\n", benchCase.name.c_str(),
              static_cast<long>(benchCase.rest.rows()), targets.ids.size(), directory.string().c_str());
}

struct AgreeSettings {
  std::string first, second;
  int iterations = 10;
  std::string jsonPath;
};

// Two spellings of one problem (the same mesh), solved alike: the largest distance between their results.
void runAgree(const AgreeSettings& settings) {
  const arap::SolverOptions options = peerOptions(settings.iterations, "cotangent");
  arap::Positions results[2];
  std::string names[2];
  double diagonal = 0;
  for (int k = 0; k < 2; ++k) {
    const arap::bench::BenchCase benchCase = arap::bench::loadBenchCase(k == 0 ? settings.first : settings.second);
    deformCase(benchCase, options, results[k]);
    names[k] = benchCase.name;
    diagonal = arap::boundingBoxDiagonal(benchCase.rest);
  }
  if (results[0].rows() != results[1].rows()) {
    throw arap::InputError(names[0] + " and " + names[1] + " are not the same mesh.");
  }
  const double distance = (results[0] - results[1]).rowwise().norm().maxCoeff() / diagonal;
  std::printf("agree %s and %s after %d iterations: largest distance %.3g of the diagonal\n", names[0].c_str(),
              names[1].c_str(), settings.iterations, distance);
  if (!settings.jsonPath.empty()) {
    const nlohmann::json result = {{"cases", {names[0], names[1]}},
                                   {"iterations", settings.iterations},
                                   {"largest_distance", distance}};
    arap::writeFileAtomically(settings.jsonPath, [&](std::ostream& out) { out << result.dump(1) << '\n'; });
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Times the ARAP solver on one benchmark case, or exports a case for the peers."};
  app.require_subcommand(1);

  TimeSettings time;
  CLI::App* timeCommand = app.add_subcommand("time", "Time load, precompute and iterations of our solver.");
  timeCommand->add_option("case", time.spec, "bar:CELLS, solid:CELLS or a mesh file")->required();
  timeCommand->add_option("-k,--iterations", time.iterations, "Iterations per repeat")->check(CLI::PositiveNumber);
  timeCommand->add_option("-r,--repeats", time.repeats, "Repeats (medians are reported)")->check(CLI::PositiveNumber);
  timeCommand->add_option("--weights", time.weights, "cotangent, clamped or uniform");
  timeCommand->add_option("--json", time.jsonPath, "Where to write every raw number");

  ExportSettings exported;
  CLI::App* exportCommand = app.add_subcommand("export", "Write the case and our reference results for the peers.");
  exportCommand->add_option("case", exported.spec, "bar:CELLS, solid:CELLS or a mesh file")->required();
  exportCommand->add_option("--dir", exported.directory, "Folder to write into")->required();
  exportCommand->add_option("-k,--iterations", exported.iterations, "Iterations of the reference results")
      ->check(CLI::PositiveNumber);

  arap::bench::SettleSettings settle;
  CLI::App* settleCommand =
      app.add_subcommand("settle", "Time our solver to the settled shape; count the plain iteration's steps there.");
  settleCommand->add_option("case", settle.spec, "bar:CELLS, a scene (.json), a survey selection (.sel) or a mesh")
      ->required();
  settleCommand->add_option("--within", settle.within, "Settled: within this fraction of the diagonal");
  settleCommand->add_option("--tolerance", settle.tolerance, "Our solver's tolerance");
  settleCommand->add_option("--plain-cap", settle.plainCap, "Plain iterations before extrapolating")
      ->check(CLI::PositiveNumber);
  settleCommand->add_option("--json", settle.jsonPath, "Where to write every number");
  settleCommand->add_option("--energy", settle.energy, "The energy (default the peers', spokes)");

  arap::bench::CandidateSettings candidates;
  CLI::App* candidatesCommand =
      app.add_subcommand("candidates", "Measure the ways to settle a hard shape on one case.");
  candidatesCommand->add_option("case", candidates.spec, "A case (see settle)")->required();
  candidatesCommand->add_option("--tolerance", candidates.tolerance, "Our solver's tolerance");

  arap::bench::FileIoSettings io;
  CLI::App* ioCommand = app.add_subcommand(
      "io", "Time reading and writing the case's mesh as OFF, OBJ and binary PLY, ours against OpenMesh's.");
  ioCommand->add_option("case", io.spec, "bar:CELLS or a mesh file")->required();
  ioCommand->add_option("--dir", io.directory, "Folder for the files (removed afterwards)")->required();
  ioCommand->add_option("-r,--repeats", io.repeats, "Repeats (medians are reported)")->check(CLI::PositiveNumber);
  ioCommand->add_option("--json", io.jsonPath, "Where to write every raw number");

  AgreeSettings agree;
  CLI::App* agreeCommand =
      app.add_subcommand("agree", "Solve two spellings of one problem alike and print how far their results differ.");
  agreeCommand->add_option("first", agree.first, "A case (see time)")->required();
  agreeCommand->add_option("second", agree.second, "The same problem spelled otherwise")->required();
  agreeCommand->add_option("-k,--iterations", agree.iterations, "Iterations")->check(CLI::PositiveNumber);
  agreeCommand->add_option("--json", agree.jsonPath, "Where to write the result");

  arap::bench::BandwidthSettings bandwidth;
  CLI::App* bandwidthCommand = app.add_subcommand(
      "bandwidth", "Measure how fast memory beyond the caches is read on every core (the floor of a streaming phase).");
  bandwidthCommand->add_option("--megabytes", bandwidth.megabytes, "Size of the array read")
      ->check(CLI::PositiveNumber);
  bandwidthCommand->add_option("-r,--repeats", bandwidth.repeats, "Reads (the fastest counts)")
      ->check(CLI::PositiveNumber);
  bandwidthCommand->add_option("--json", bandwidth.jsonPath, "Where to write the result");

#ifdef ARAP_WITH_CHOLMOD
  arap::bench::FactorCompareSettings factor;
  CLI::App* factorCommand = app.add_subcommand(
      "factor", "Time our numeric factorization against CHOLMOD's cholmod_factorize on the same analysis.");
  factorCommand->add_option("case", factor.spec, "bar:CELLS, a scene (.json), a survey selection (.sel) or a mesh")
      ->required();
  factorCommand->add_option("-r,--repeats", factor.repeats, "Factorizations per method (medians are reported)")
      ->check(CLI::PositiveNumber);
  factorCommand->add_option("--json", factor.jsonPath, "Where to write every raw number");
#endif

  try {
    app.parse(argc, argv);
#ifdef ARAP_WITH_CHOLMOD
    if (*factorCommand) arap::bench::runFactorCompare(factor);
#endif
    if (*bandwidthCommand) arap::bench::runBandwidth(bandwidth);
    if (*agreeCommand) runAgree(agree);
    if (*ioCommand) arap::bench::runFileIo(io);
    if (*settleCommand) arap::bench::runSettle(settle);
    if (*candidatesCommand) arap::bench::runCandidates(candidates);
    if (*timeCommand) runTime(time);
    if (*exportCommand) runExport(exported);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  } catch (const std::exception& error) {
    std::cerr << "arap_bench: " << error.what() << '\n';
    return 2;
  }
  return 0;
}
