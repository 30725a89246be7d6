#pragma once
/// The subcommands of the `arap` executable. Each registers its options on the parsed application and returns the
/// function that runs it once parsing succeeded; that function returns the process exit code.

#include <CLI/CLI.hpp>
#include <functional>

#include "man_page.h"

namespace arap::app {

/// What a registered subcommand hands back to main().
struct Command {
  CLI::App* subcommand = nullptr;  ///< The CLI11 subcommand, to ask whether it was chosen.
  std::function<int()> run;        ///< Runs it; returns the exit code. May throw; main() catches once.
};

/// `arap help [COMMAND]`: the help of the application or of one of its commands, as --help gives it. Add it last:
/// its argument's description lists the commands added before it.
Command addHelpCommand(CLI::App& app);

/// `arap deform`: batch deformation from a scene or .sel/.def files.
Command addDeformCommand(CLI::App& app);

#ifdef ARAP_WITH_VIEWER
/// `arap view`: the interactive viewer.
Command addViewCommand(CLI::App& app);

/// The viewer's keys and mouse gestures for the manual page, from the table its key dispatch reads.
ManTable viewKeysTable();
#endif

}  // namespace arap::app
