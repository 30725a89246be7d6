#pragma once
/// Usage errors of `arap`: what the user typed that the command line does not take, said as git and cargo say it,
/// the first unknown word first, with the closest known one:
///   arap: 'defrom' is not an arap command; did you mean 'deform'?
///   arap: deform: unknown option '--ouput'; did you mean '--output'?
/// main() prints the message and exits 1.

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

namespace arap::app {

/// A usage error found after the command line parsed (a help topic that is no command, no mesh to deform); its
/// message is whole, "arap: " first.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The one-line message (no newline) for a command line that CLI11 refused with `error` while parsing `app`: an
/// argument nobody took first (an unknown command, option or extra argument), whatever CLI11 refused it for, then
/// CLI11's own complaint ("--output is required") after the command it concerns.
std::string usageMessage(const CLI::App& app, const CLI::ParseError& error);

/// "arap: 'defrom' is not an arap command; did you mean 'deform'?", or with the list of commands when none is close.
std::string unknownCommandMessage(const CLI::App& app, const std::string& word);

}  // namespace arap::app
