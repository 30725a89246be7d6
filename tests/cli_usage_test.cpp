// The command line as people know it from git and cargo: typos named first with the closest known word, `arap help`,
// "arap: " before every message, help laid out for an 80-column pipe, and the progress printer's cadence and the
// distance it shows (with an injected clock, so nothing sleeps).

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"
#include "closest_match.h"
#include "help_formatter.h"
#include "progress_printer.h"

namespace arap {
namespace {

namespace fs = std::filesystem;

using test::readText;
using test::RunResult;

constexpr double kUnknown = std::numeric_limits<double>::infinity();

const fs::path kDemoBar = fs::path(ARAP_DATA_DIR) / "bar.off";
const fs::path kDemoBarScene = fs::path(ARAP_DATA_DIR) / "bar.json";

// Runs `arap` as a user does in a pipe: stdout and stderr into files, no COLUMNS unless the test sets one.
class ArapCliUsage : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() / ("arap_cli_usage_" + std::string(info->name()) + "_" +
                                           std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  RunResult run(const std::string& arguments, const std::string& environment = "") const {
    return test::runArap(folder_, arguments, environment);
  }

  fs::path path(const std::string& name) const { return folder_ / name; }

  fs::path folder_;
};

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

// Columns of a UTF-8 line: its characters ("½", "α" and "ᵀ" are one each).
std::size_t columnsOf(const std::string& line) {
  std::size_t columns = 0;
  for (const char c : line) columns += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return columns;
}

// The commands whose help the tests read: the viewer's only where it is built.
std::vector<std::string> commands() {
#ifdef ARAP_WITH_VIEWER
  return {"deform", "view"};
#else
  return {"deform"};
#endif
}

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndAdjacentSwapsOnce) {
  EXPECT_EQ(app::editDistance("deform", "deform"), 0);
  EXPECT_EQ(app::editDistance("defrom", "deform"), 1);  // Two letters swapped.
  EXPECT_EQ(app::editDistance("ouput", "output"), 1);
  EXPECT_EQ(app::editDistance("vew", "view"), 1);
  EXPECT_EQ(app::editDistance("kitten", "sitting"), 3);
  EXPECT_EQ(app::editDistance("", "view"), 4);
  EXPECT_EQ(app::editDistance("abc", "ca"), 3);  // Optimal string alignment: no edit of a swapped pair.
}

TEST(ClosestMatch, SuggestsANearNameAndNothingForAFarOrShortWord) {
  const std::vector<std::string> options = {"-h", "--help", "-o", "--output", "--scene", "--max-iterations"};
  EXPECT_EQ(app::closestMatch("--ouput", options), "--output");
  EXPECT_EQ(app::closestMatch("--max-iteratoins", options), "--max-iterations");
  EXPECT_EQ(app::closestMatch("--zzzzzz", options), std::nullopt);
  EXPECT_EQ(app::closestMatch("-x", options), std::nullopt);  // One letter from every short option.
  EXPECT_EQ(app::closestMatch("defrom", {"deform", "view", "help"}), "deform");
  EXPECT_EQ(app::closestMatch("nosuch", {"deform", "view", "help"}), std::nullopt);
}

TEST(WrapText, KeepsEveryLineWithinTheWidthAndADefaultWhole) {
  const std::string text = "Converged means within this fraction of the bounding-box diagonal of the settled shape "
                           "(as estimated); 0 runs exactly the iteration cap. (default 0.0001)";
  for (std::size_t width = 30; width <= 60; ++width) {
    const std::string wrapped = app::wrapText(text, width, 4);
    for (const std::string& line : linesOf(wrapped)) EXPECT_LE(columnsOf(line), width) << line;
    EXPECT_NE(wrapped.find("(default 0.0001)"), std::string::npos) << wrapped;
  }
}

// The distance the line shows, fed the estimates of a converging solve that rise (a slower rate turned up).
TEST(ShownDistance, NeverRisesAndShowsNothingBeforeTheEstimateIsReliable) {
  app::ShownDistance distance;
  // A first plain step with a tiny estimate (the rate was guessed from one step): not shown.
  distance.observe(1e-6, true);
  EXPECT_FALSE(distance.shown());
  for (int k = 2; k < app::ShownDistance::kReliableRun; ++k) distance.observe(1e-3, true);
  EXPECT_FALSE(distance.shown()) << "shown before " << app::ShownDistance::kReliableRun << " finite estimates";
  distance.observe(2e-3, true);
  ASSERT_TRUE(distance.shown());
  EXPECT_EQ(*distance.shown(), 2e-3);
  // Rising estimates, an unknown one, and an accelerated step's low one: what is shown stays.
  double shown = *distance.shown();
  for (const double estimate : {3e-3, 8e-3, 1.7e-2}) {
    distance.observe(estimate, true);
    EXPECT_LE(*distance.shown(), shown) << estimate;
    shown = *distance.shown();
  }
  distance.observe(kUnknown, true);
  EXPECT_EQ(*distance.shown(), 2e-3);
  distance.observe(1e-9, false);
  EXPECT_EQ(*distance.shown(), 2e-3) << "an accelerated step's estimate was shown";
  // After the break, falling again: shown once the run (the accelerated step's estimate began it) is long enough.
  for (int k = 2; k < app::ShownDistance::kReliableRun; ++k) distance.observe(1e-4, true);
  EXPECT_EQ(*distance.shown(), 2e-3);
  distance.observe(1e-4, true);
  EXPECT_EQ(*distance.shown(), 1e-4);
}

// A solve of 10.5 s, 16 iterations a second (a step exact in binary), printed to a log: a line a second, and the
// last iteration's.
TEST(ProgressPrinter, PrintsALineAboutEverySecondAndTheLastInAPipe) {
  std::ostringstream out;
  double now = 100;
  app::ProgressPrinter printer(out, app::ProgressPrinter::Mode::Log, 1000, [&now] { return now; });
  constexpr int kIterations = 168;
  for (int iteration = 1; iteration <= kIterations; ++iteration) {
    now += 0.0625;
    printer.update({iteration, 10.0 / iteration, kUnknown, true});
  }
  printer.finish();
  const std::vector<std::string> lines = linesOf(out.str());
  ASSERT_EQ(lines.size(), 11u) << out.str();
  EXPECT_EQ(out.str().find('\r'), std::string::npos);
  for (const std::string& line : lines) EXPECT_EQ(line.rfind("arap: iteration ", 0), 0u) << line;
  for (int second = 1; second <= 10; ++second) {
    const std::string line = lines[second - 1];
    EXPECT_EQ(line.rfind("arap: iteration " + std::to_string(16 * second) + "/1000, ", 0), 0u) << line;
    EXPECT_NE(line.find(", " + std::to_string(second) + ".0 s"), std::string::npos) << line;
  }
  EXPECT_EQ(lines.back().rfind("arap: iteration 168/1000, ", 0), 0u) << lines.back();
  EXPECT_NE(lines.back().find(", 10.5 s"), std::string::npos) << lines.back();
}

TEST(ProgressPrinter, PrintsOnlyTheLastLineOfAShortSolveInAPipe) {
  std::ostringstream out;
  double now = 0;
  app::ProgressPrinter printer(out, app::ProgressPrinter::Mode::Log, 50, [&now] { return now; });
  for (int iteration = 1; iteration <= 30; ++iteration) {
    now += 0.01;
    printer.update({iteration, 1.0, kUnknown, true});
  }
  printer.finish();
  EXPECT_EQ(linesOf(out.str()).size(), 1u) << out.str();
  EXPECT_EQ(out.str().rfind("arap: iteration 30/50, ", 0), 0u) << out.str();
}

// A solve that settles after a short run: the last line gives the estimate "converged" rests on, as the final
// message does.
TEST(ProgressPrinter, ShowsTheSettledEstimateOnTheLastLineOfASettledSolve) {
  std::ostringstream out;
  double now = 0;
  app::ProgressPrinter printer(out, app::ProgressPrinter::Mode::Log, 100, [&now] { return now; });
  for (int iteration = 1; iteration <= 12; ++iteration) {
    now += 0.01;
    printer.update({iteration, 1.0, iteration < 12 ? kUnknown : 2.5e-5, true});
  }
  printer.finish(true);
  EXPECT_EQ(out.str(), "arap: iteration 12/100, energy 1, 2.5e-05 from settled (lowest estimate), 0.1 s\n");
}

TEST(ProgressPrinter, RewritesOneTerminalLineAndErasesItAtTheEnd) {
  std::ostringstream out;
  double now = 0;
  app::ProgressPrinter printer(out, app::ProgressPrinter::Mode::Terminal, 1000, [&now] { return now; }, 60);
  for (int iteration = 1; iteration <= 100; ++iteration) {
    now += 0.0625;
    printer.update({iteration, 1.0, kUnknown, true});
  }
  const std::string shown = out.str();
  EXPECT_EQ(shown.find('\n'), std::string::npos) << shown;
  EXPECT_EQ(std::count(shown.begin(), shown.end(), '\r'), 50) << "a redraw every other iteration (0.125 s)";
  // Each drawing fits the 60 columns (a wrapped line could not be rewritten).
  std::istringstream drawings(shown);
  for (std::string drawing; std::getline(drawings, drawing, '\r');) EXPECT_LT(drawing.size(), 60u) << drawing;
  printer.finish();
  const std::string all = out.str();
  const std::string erased = all.substr(shown.size());
  ASSERT_GE(erased.size(), 2u);
  EXPECT_EQ(erased.front(), '\r');
  EXPECT_EQ(erased.back(), '\r');
  EXPECT_EQ(erased.find_first_not_of(' ', 1), erased.size() - 1) << "not only spaces: " << erased;
}

// A solve that throws leaves no half-drawn line for the error message to follow.
TEST(ProgressPrinter, ErasesTheTerminalLineWhenTheSolveEndsWithoutFinish) {
  std::ostringstream out;
  double now = 0;
  {
    app::ProgressPrinter printer(out, app::ProgressPrinter::Mode::Terminal, 10, [&now] { return now; });
    now += 1;
    printer.update({1, 1.0, kUnknown, true});
    ASSERT_EQ(out.str().rfind("\rarap: iteration 1/10, ", 0), 0u) << out.str();
  }
  const std::string all = out.str();
  const std::size_t drawn = all.find('\r', 1);
  ASSERT_NE(drawn, std::string::npos) << all;
  EXPECT_EQ(all.substr(drawn), "\r" + std::string(drawn - 1, ' ') + "\r");
}

TEST(ProgressPrinter, LabelsTheDistanceAsTheLowestEstimate) {
  std::ostringstream out;
  double now = 0;
  app::ProgressPrinter printer(out, app::ProgressPrinter::Mode::Log, 1000, [&now] { return now; });
  const app::ProgressSample sample{7, 3.5, 1e-3, true};
  EXPECT_NE(printer.lineFor(sample, 1.25).find("distance from settled not yet known"), std::string::npos);
  for (int iteration = 1; iteration <= app::ShownDistance::kReliableRun; ++iteration) {
    printer.update({iteration, 3.5, 0.00042, true});
  }
  const std::string line = printer.lineFor(sample, 1.25);
  EXPECT_EQ(line, "arap: iteration 7/1000, energy 3.5, 0.00042 from settled (lowest estimate), 1.2 s");
}

TEST_F(ArapCliUsage, AMistypedCommandIsNamedWithTheClosestOne) {
  const RunResult result = run("defrom " + kDemoBar.string());
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_EQ(result.err, "arap: 'defrom' is not an arap command; did you mean 'deform'?\n");
  EXPECT_EQ(result.out, "");
}

TEST_F(ArapCliUsage, AMistypedOptionIsNamedBeforeTheRequiredOneItLeftOut) {
  const RunResult result = run("deform " + kDemoBar.string() + " --scene " + kDemoBarScene.string() + " --ouput " +
                               path("y.off").string());
  EXPECT_EQ(result.exitCode, 1);
  EXPECT_EQ(result.err, "arap: deform: unknown option '--ouput'; did you mean '--output'?\n");
  EXPECT_FALSE(fs::exists(path("y.off")));
  const RunResult withValue = run("deform --scene " + kDemoBarScene.string() + " --max-iteratoins=5 -o " +
                                  path("y.off").string());
  EXPECT_EQ(withValue.exitCode, 1);
  EXPECT_EQ(withValue.err, "arap: deform: unknown option '--max-iteratoins'; did you mean '--max-iterations'?\n");
}

TEST_F(ArapCliUsage, AFarOffWordGetsNoSuggestion) {
  const RunResult command = run("frobnicate");
  EXPECT_EQ(command.exitCode, 1);
  EXPECT_EQ(command.err.find("did you mean"), std::string::npos) << command.err;
  EXPECT_EQ(command.err.rfind("arap: 'frobnicate' is not an arap command; the commands are deform", 0), 0u)
      << command.err;
  const RunResult option = run("deform --scene " + kDemoBarScene.string() + " --zzzzzz -o " + path("y.off").string());
  EXPECT_EQ(option.exitCode, 1);
  EXPECT_EQ(option.err, "arap: deform: unknown option '--zzzzzz'; 'arap help deform' lists the options.\n");
}

TEST_F(ArapCliUsage, HelpAndHelpCommandPrintWhatDashDashHelpPrints) {
  const RunResult help = run("help");
  EXPECT_EQ(help.exitCode, 0) << help.err;
  EXPECT_EQ(help.out, run("--help").out);
  EXPECT_NE(help.out.find("deform"), std::string::npos);
  for (const std::string& command : commands()) {
    const RunResult about = run("help " + command);
    EXPECT_EQ(about.exitCode, 0) << about.err;
    EXPECT_EQ(about.err, "");
    EXPECT_EQ(about.out, run(command + " --help").out) << command;
    EXPECT_EQ(about.out.rfind("Usage: arap " + command + " ", 0), 0u) << about.out;
  }
  const RunResult nosuch = run("help nosuch");
  EXPECT_EQ(nosuch.exitCode, 1);
  EXPECT_EQ(nosuch.out, "");
  EXPECT_EQ(nosuch.err.rfind("arap: 'nosuch' is not an arap command; the commands are ", 0), 0u) << nosuch.err;
  const RunResult typo = run("help defrom");
  EXPECT_EQ(typo.exitCode, 1);
  EXPECT_EQ(typo.err, "arap: 'defrom' is not an arap command; did you mean 'deform'?\n");
}

TEST_F(ArapCliUsage, EveryUsageErrorLineStartsWithArap) {
  const std::string scene = " --scene " + kDemoBarScene.string();
  const std::vector<std::string> usageErrors = {"",
                                                "deform" + scene,
                                                "deform" + scene + " -o",
                                                "deform -o " + path("x.off").string(),
                                                "deform" + scene + " -o x.off --backend qr",
                                                "deform" + scene + " --sel a.sel -o x.off",
                                                "--verison",
                                                "deform a.off b.off" + scene + " -o x.off",
                                                "help nosuch"};
  for (const std::string& arguments : usageErrors) {
    const RunResult result = run(arguments);
    EXPECT_EQ(result.exitCode, 1) << arguments << ": " << result.err;
    const std::vector<std::string> lines = linesOf(result.err);
    ASSERT_FALSE(lines.empty()) << arguments;
    for (const std::string& line : lines) EXPECT_EQ(line.rfind("arap: ", 0), 0u) << arguments << ": " << line;
    EXPECT_EQ(result.err.find("Run with --help"), std::string::npos) << result.err;
  }
  EXPECT_EQ(run("deform" + scene + " -o").err, "arap: deform: --output needs a value (FILE).\n");
  EXPECT_EQ(run("").err.rfind("arap: no command given; the commands are deform", 0), 0u);
}

TEST_F(ArapCliUsage, HelpFitsEightyColumnsInAPipeAndTheColumnsAsked) {
  std::vector<std::string> arguments = {"--help"};
  for (const std::string& command : commands()) arguments.push_back(command + " --help");
  for (const std::string& argument : arguments) {
    const RunResult help = run(argument);
    ASSERT_EQ(help.exitCode, 0) << help.err;
    for (const std::string& line : linesOf(help.out)) EXPECT_LE(columnsOf(line), 80u) << argument << ": " << line;
    const RunResult narrow = run(argument, "COLUMNS=60");
    std::size_t widest = 0;
    for (const std::string& line : linesOf(narrow.out)) widest = std::max(widest, columnsOf(line));
    EXPECT_LE(widest, 60u) << argument << "\n" << narrow.out;
    EXPECT_GT(widest, 50u) << "not wrapped to the width asked, but narrower: " << argument;
  }
}

TEST_F(ArapCliUsage, HelpShowsTheUsageThenTheDescriptionThenTheOptions) {
  const RunResult main = run("--help");
  EXPECT_EQ(main.out.rfind("Usage: arap [OPTIONS] COMMAND\n", 0), 0u) << main.out;
  for (const std::string& command : commands()) {
    const RunResult help = run(command + " --help");
    EXPECT_EQ(help.out.rfind("Usage: arap " + command + " [OPTIONS]", 0), 0u) << help.out;
    const auto description =
        help.out.find(command == "deform" ? "Deform a mesh in batch" : "Deform a mesh interactively");
    const auto options = help.out.find("\nOptions:\n");
    ASSERT_NE(description, std::string::npos) << help.out;
    ASSERT_NE(options, std::string::npos) << help.out;
    EXPECT_LT(description, options);
    EXPECT_NE(help.out.find("--output FILE"), std::string::npos) << "paths are FILE: " << help.out;
    EXPECT_NE(help.out.find("--scene FILE"), std::string::npos) << help.out;
  }
}

TEST_F(ArapCliUsage, BothCommandsCallTheirMeshMesh) {
  const std::string deform = run("deform --help").out;
  EXPECT_EQ(deform.rfind("Usage: arap deform [OPTIONS] -o FILE [MESH]\n", 0), 0u) << deform;
  EXPECT_NE(deform.find("\n  MESH  "), std::string::npos) << deform;
#ifdef ARAP_WITH_VIEWER
  const std::string view = run("view --help").out;
  EXPECT_EQ(view.rfind("Usage: arap view [OPTIONS] MESH\n", 0), 0u) << view;
  EXPECT_NE(view.find("\n  MESH  "), std::string::npos) << view;
  EXPECT_EQ(run("view").err, "arap: view: MESH is required.\n");
#endif
  for (const std::string& text : {deform, run("help").out}) {
    EXPECT_EQ(text.find("INPUT"), std::string::npos) << text;
    EXPECT_EQ(text.find(" mesh TEXT"), std::string::npos) << text;
  }
}

TEST_F(ArapCliUsage, BothCommandsListTheirExitCodes) {
  for (const std::string& command : commands()) {
    const std::string help = run(command + " --help").out;
    const auto codes = help.find("\nExit codes:\n");
    ASSERT_NE(codes, std::string::npos) << help;
    const int last = command == "view" ? 4 : 3;
    for (int code = 0; code <= last; ++code) {
      EXPECT_NE(help.find("\n  " + std::to_string(code) + "  ", codes), std::string::npos) << command << " " << code;
    }
    EXPECT_NE(help.find("\n  1  usage error\n", codes), std::string::npos) << help;
  }
}

// In a pipe the solve prints at most a line a second and the last, every line "arap: " first, nothing rewritten.
TEST_F(ArapCliUsage, ProgressInAPipeIsALineASecondWithArapFirst) {
  const auto start = std::chrono::steady_clock::now();
  const RunResult result = run("deform --scene " + kDemoBarScene.string() + " -o " + path("out.off").string() +
                               " --tolerance 0 --max-iterations 300");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(result.exitCode, 0) << result.err;
  EXPECT_EQ(result.err.find('\r'), std::string::npos) << result.err;
  int iterationLines = 0;
  for (const std::string& line : linesOf(result.err)) {
    EXPECT_EQ(line.rfind("arap: ", 0), 0u) << line;
    iterationLines += line.rfind("arap: iteration ", 0) == 0;
  }
  EXPECT_GE(iterationLines, 1) << "the last iteration's line: " << result.err;
  EXPECT_LE(iterationLines, static_cast<int>(seconds) + 1) << result.err;
  EXPECT_NE(result.err.find("arap: iteration 300/300, "), std::string::npos) << result.err;
}

}  // namespace
}  // namespace arap
