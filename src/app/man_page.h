#pragma once
/// The manual page of `arap` (man(7) roff, section 1), written from the command line's own definitions: every
/// subcommand, positional and option with its description and default as `--help` shows it, and the tables given
/// (the viewer's keys), around the fixed text of the page (scene files, exit status, environment, examples).

#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

namespace arap::app {

/// A two-column table of the page: a section title and its rows (term, explanation).
struct ManTable {
  std::string title;
  std::vector<std::pair<std::string, std::string>> rows;
};

/// The page for `app` (its subcommands registered), with `tables` after the commands; `version` goes in its header.
std::string manPage(const CLI::App& app, const std::vector<ManTable>& tables, const std::string& version);

/// `text` escaped for roff: backslashes, hyphens and a leading dot or apostrophe.
std::string roffEscape(const std::string& text);

}  // namespace arap::app
