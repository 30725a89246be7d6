#include "usage_error.h"

#include <sstream>
#include <string_view>
#include <vector>

#include "arap/solver_options.h"
#include "closest_match.h"

namespace arap::app {
namespace {

std::vector<std::string> commandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App* sub) { return !sub->get_disabled(); })) {
    names.push_back(command->get_name());
  }
  return names;
}

// "deform, view and help".
std::string listed(const std::vector<std::string>& names) {
  return listedAsSentence(std::vector<std::string_view>(names.begin(), names.end()), "and");
}

// Every name of every option of `command` ("-o", "--output", ...), hidden ones too (they work).
std::vector<std::string> optionNames(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* option : command.get_options()) {
    if (option->get_positional()) continue;
    std::istringstream list(option->get_name(false, true));
    for (std::string name; std::getline(list, name, ',');) names.push_back(name);
  }
  return names;
}

// "arap help deform" or "arap help".
std::string helpCommand(const CLI::App& command) {
  return command.get_parent() ? "'arap help " + command.get_name() + "'" : "'arap help'";
}

// "arap: deform: " for a command, "arap: " for the application itself.
std::string prefixFor(const CLI::App& command) {
  return command.get_parent() ? "arap: " + command.get_name() + ": " : "arap: ";
}

// The message for `argument`, which `command` did not take: an unknown option or an extra argument.
std::string notTaken(const CLI::App& command, const std::string& argument) {
  if (argument.size() > 1 && argument[0] == '-' && argument != "--") {
    const std::string name = argument.substr(0, argument.find('='));  // "--ouput=y.off" names "--ouput".
    const auto match = closestMatch(name, optionNames(command));
    return prefixFor(command) + "unknown option '" + name + "'" +
           (match ? "; did you mean '" + *match + "'?" : "; " + helpCommand(command) + " lists the options.");
  }
  if (!command.get_parent()) return unknownCommandMessage(command, argument);
  return prefixFor(command) + "unexpected argument '" + argument + "'; " + helpCommand(command) +
         " shows what it takes.";
}

// CLI11's "--output: 1 required FILE missing" says that a value was left out: "--output needs a value (FILE)".
// Any other complaint is returned as it is.
std::string valueLeftOut(const std::string& complaint) {
  const std::string middle = ": 1 required ", tail = " missing";
  const std::size_t colon = complaint.find(middle);
  if (colon == std::string::npos || complaint.size() < colon + middle.size() + tail.size() ||
      complaint.compare(complaint.size() - tail.size(), tail.size(), tail) != 0) {
    return complaint;
  }
  const std::size_t type = colon + middle.size();
  return complaint.substr(0, colon) + " needs a value (" +
         complaint.substr(type, complaint.size() - tail.size() - type) + ")";
}

}  // namespace

std::string unknownCommandMessage(const CLI::App& app, const std::string& word) {
  const std::vector<std::string> names = commandNames(app);
  const auto match = closestMatch(word, names);
  return "arap: '" + word + "' is not an arap command; " +
         (match ? "did you mean '" + *match + "'?" : "the commands are " + listed(names) + ".");
}

std::string usageMessage(const CLI::App& app, const CLI::ParseError& error) {
  // From the application down the commands given: the first argument that one of them did not take.
  const CLI::App* command = &app;
  while (command) {
    const std::vector<std::string> left = command->remaining();
    if (!left.empty()) return notTaken(*command, left.front());
    const auto chosen = command->get_subcommands();
    if (chosen.empty()) break;
    command = chosen.front();
  }
  if (command == &app && std::string(error.get_name()) == "RequiredError") {
    return "arap: no command given; the commands are " + listed(commandNames(app)) + " ('arap help' describes them).";
  }
  std::string complaint = error.what();
  if (std::string(error.get_name()) == "ArgumentMismatch") complaint = valueLeftOut(complaint);
  std::string message = prefixFor(*command) + complaint;
  if (message.back() != '.' && message.back() != '?') message += ".";
  return message;
}

}  // namespace arap::app
