#pragma once
/// The `--help` of `arap` and its commands, laid out as git and cargo lay theirs out: the usage line first, then
/// the description, the arguments, the options (and the commands), then the footer (the exit codes), every line
/// wrapped to the width of the terminal.

#include <CLI/CLI.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace arap::app {

/// The width of the terminal that file descriptor `fd` writes to, or 0 when it is not a terminal.
std::size_t terminalColumns(int fd);

/// The columns help is wrapped to: $COLUMNS when it holds a number, else the width of the terminal when standard
/// output is one, else 80 (a pipe, a file); never below 40, and never above 100, past which lines read badly.
std::size_t helpWidth();

/// `text` broken at spaces into lines of at most `width` columns (a word longer than that stands alone on its
/// line), each line after the first indented by `indent` spaces; the first line starts `start` columns in. Columns
/// count UTF-8 characters. A default stays whole: "(default 1000)" is never broken. A newline in `text` starts a new
/// (indented) line. The result has no final newline.
std::string wrapText(std::string_view text, std::size_t width, std::size_t indent, std::size_t start = 0);

/// The footer listing a command's exit codes, as `--help` shows them after the options: "Exit codes:" and one row
/// per code ("  2  bad input or output ...").
std::string exitCodesFooter(const std::vector<std::pair<int, std::string>>& codes);

/// CLI11's formatter, laid out as this header says. Set it on the application before adding subcommands, which
/// inherit it.
class HelpFormatter : public CLI::Formatter {
 public:
  /// Wraps to `width` columns (at least 40).
  explicit HelpFormatter(std::size_t width);

  /// The whole help of `app`, whose usage line starts with `name` ("arap deform").
  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override;

  /// "Usage: arap deform [OPTIONS] -o FILE [MESH]": required options are named, positionals in [] when optional.
  std::string make_usage(const CLI::App* app, std::string name) const override;

 private:
  // Rows (term, text) as two columns: terms from column 2, texts from one column shared by the rows; a term too
  // long for it puts its text on the next line, and one too long for the line is broken after a '|'.
  std::string twoColumns(const std::vector<std::pair<std::string, std::string>>& rows) const;

  std::size_t width_;
};

}  // namespace arap::app
