// `arap help [COMMAND]`: the same text as `arap --help` and `arap COMMAND --help`, as git and cargo give it.

#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "usage_error.h"

namespace arap::app {

Command addHelpCommand(CLI::App& app) {
  auto topic = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("help", "Print the help of arap, or of one command, and exit.");
  command->add_option("COMMAND", *topic, "The command to describe: " + [&app] {
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + sub->get_name();
    return names;
  }() + ".");
  return {command, [&app, topic] {
            // The formatter itself: App::help() would describe the chosen command, `help`.
            if (topic->empty()) {
              std::cout << app.get_formatter()->make_help(&app, "arap", CLI::AppFormatMode::Normal);
              return 0;
            }
            const CLI::App* described = nullptr;
            for (const CLI::App* sub : app.get_subcommands({})) {
              if (sub->get_name() == *topic) described = sub;
            }
            if (!described) throw UsageError(unknownCommandMessage(app, *topic));
            std::cout << described->get_formatter()->make_help(described, "arap " + *topic,
                                                               CLI::AppFormatMode::Normal);
            return 0;
          }};
}

}  // namespace arap::app
