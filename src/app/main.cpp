// The `arap` executable: parses the command line, runs one subcommand, and catches errors once.
// Exit codes: 0 done, 1 usage error, 2 bad input or output, 3 numerical failure, 4 the viewer cannot run here
// (no display, no OpenGL 3.3, unusable shaders).

#include <exception>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "arap/errors.h"
#include "arap/version.h"
#include "commands.h"
#include "help_formatter.h"
#include "usage_error.h"

int main(int argc, char** argv) {
  CLI::App app{"As-Rigid-As-Possible deformation of triangle meshes (Sorkine & Alexa 2007), in batch or by hand.",
               "arap"};
  // Before the subcommands, which inherit the formatter and the help flag.
  app.formatter(std::make_shared<arap::app::HelpFormatter>(arap::app::helpWidth()));
  app.set_help_flag("-h,--help", "Print this help and exit.");
  app.footer("'arap help COMMAND' describes a command and its options.");
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("arap ") + arap::version() + " (commit " + arap::buildCommit() + ")",
                       "Print the version and the commit it was built from, and exit.");
  std::vector<arap::app::Command> commands;
  commands.push_back(arap::app::addDeformCommand(app));
  std::vector<arap::app::ManTable> manTables;
#ifdef ARAP_WITH_VIEWER
  commands.push_back(arap::app::addViewCommand(app));
  manTables.push_back(arap::app::viewKeysTable());
#endif
  commands.push_back(arap::app::addHelpCommand(app));  // Last: it lists the others.
  // The manual page (the build writes it, and `cmake --install` puts it in share/man/man1); not in --help.
  app.add_flag_callback(
         "--man",
         [&app, &manTables] {
           std::cout << arap::app::manPage(app, manTables, arap::version());
           throw CLI::Success();
         },
         "Print the manual page (roff) and exit")
      ->group("");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) return app.exit(error);  // --help, --version, --man.
    std::cerr << arap::app::usageMessage(app, error) << "\n";
    return 1;
  }

  try {
    for (const auto& command : commands) {
      if (command.subcommand->parsed()) return command.run();
    }
  } catch (const arap::app::UsageError& error) {
    std::cerr << error.what() << "\n";
    return 1;
  } catch (const arap::InputError& error) {
    std::cerr << "arap: " << error.what() << "\n";
    return 2;
  } catch (const arap::OutputError& error) {
    std::cerr << "arap: " << error.what() << "\n";
    return 2;
  } catch (const arap::NumericalError& error) {
    std::cerr << "arap: " << error.what() << "\n";
    return 3;
  } catch (const std::exception& error) {
    std::cerr << "arap: internal error: " << error.what() << "\n";
    return 3;
  }
  return 1;
}
