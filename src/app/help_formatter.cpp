#include "help_formatter.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace arap::app {
namespace {

constexpr std::size_t kPipeWidth = 80;     // Not a terminal: what a pager, a log or an e-mail shows whole.
constexpr std::size_t kNarrowest = 40;     // Below this a two-column row has no room for its text.
constexpr std::size_t kWidest = 100;       // Longer lines are hard to follow back to their start.
constexpr std::size_t kTermIndent = 2;     // Where an option or a command starts on its row.

// Display columns of UTF-8 text: one per character (the help has no double-width characters).
std::size_t columnsOf(std::string_view text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;  // Not a continuation byte.
  }));
}

// The words of a line, a default with its value as one: "(default" and "1000)".
std::vector<std::string> wordsOf(std::string_view line) {
  std::vector<std::string> words;
  std::istringstream stream{std::string(line)};
  for (std::string word; stream >> word;) {
    if (!words.empty() && words.back() == "(default") {
      words.back() += " " + word;
    } else {
      words.push_back(word);
    }
  }
  return words;
}

// "-o, --output FILE", "--max-iterations N", "-q, --quiet".
std::string optionTerm(const CLI::Option& option) {
  std::string term;
  std::istringstream names(option.get_name(false, true));
  for (std::string name; std::getline(names, name, ',');) term += (term.empty() ? "" : ", ") + name;
  if (option.get_type_size() != 0 && !option.get_type_name().empty()) term += " " + option.get_type_name();
  return term;
}

std::string joinedNames(const std::set<CLI::Option*>& options, const std::string& last) {
  std::vector<std::string> names;
  for (const CLI::Option* option : options) names.push_back(option->get_name());
  std::sort(names.begin(), names.end());
  std::string text;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) text += k + 1 == names.size() ? last : ", ";
    text += names[k];
  }
  return text;
}

// The option's description with what it needs and excludes, and its default or that it is required.
std::string optionText(const CLI::Option& option) {
  std::string text = option.get_description();
  std::vector<std::string> notes;
  if (option.get_required() && !option.get_positional()) notes.push_back("required");
  if (!option.get_needs().empty()) notes.push_back("needs " + joinedNames(option.get_needs(), " and "));
  if (!option.get_excludes().empty()) notes.push_back("not with " + joinedNames(option.get_excludes(), " or "));
  if (!option.get_default_str().empty()) notes.push_back("default " + option.get_default_str());
  if (!notes.empty()) {
    text += " (";
    for (std::size_t k = 0; k < notes.size(); ++k) text += (k > 0 ? "; " : "") + notes[k];
    text += ")";
  }
  return text;
}

// A footer line "  2  text" keeps its text in a column; any other line wraps at its own indentation.
std::string footerLine(const std::string& line, std::size_t width) {
  const std::size_t lead = std::min(line.find_first_not_of(' '), line.size());
  const std::size_t termEnd = line.find(' ', lead);
  std::size_t textStart = termEnd == std::string::npos ? std::string::npos : line.find_first_not_of(' ', termEnd);
  if (termEnd == std::string::npos || textStart == std::string::npos || textStart - termEnd < 2) textStart = lead;
  const std::string head = line.substr(0, textStart);
  return head + wrapText(line.substr(textStart), width, textStart, columnsOf(head));
}

// A term starting at kTermIndent, broken after a '|' where it would pass `width` (a long list of choices), the rest
// aligned under the first choice; `lastColumns` is where its last line ends.
std::string wrappedTerm(const std::string& term, std::size_t width, std::size_t& lastColumns) {
  const std::size_t space = term.find(' ');
  const std::size_t indent = kTermIndent + (space == std::string::npos ? 0 : columnsOf(term.substr(0, space)) + 1);
  std::string out;
  std::size_t column = kTermIndent;
  std::size_t from = 0;
  while (from < term.size()) {
    const std::size_t bar = term.find('|', from);
    const std::size_t end = bar == std::string::npos ? term.size() : bar + 1;
    const std::string piece = term.substr(from, end - from);
    if (from > space && column > indent && column + columnsOf(piece) > width) {
      out += "\n" + std::string(indent, ' ');
      column = indent;
    }
    out += piece;
    column += columnsOf(piece);
    from = end;
  }
  lastColumns = column;
  return out;
}

}  // namespace

std::size_t terminalColumns(int fd) {
  winsize size{};
  if (!::isatty(fd) || ::ioctl(fd, TIOCGWINSZ, &size) != 0) return 0;
  return size.ws_col;
}

std::size_t helpWidth() {
  std::size_t width = kPipeWidth;
  const char* columns = std::getenv("COLUMNS");
  char* end = nullptr;
  const long fromEnvironment = columns ? std::strtol(columns, &end, 10) : 0;
  if (columns && *columns && *end == '\0' && fromEnvironment > 0) {
    width = static_cast<std::size_t>(fromEnvironment);
  } else if (const std::size_t terminal = terminalColumns(STDOUT_FILENO); terminal > 0) {
    width = terminal;
  }
  return std::clamp(width, kNarrowest, kWidest);
}

std::string wrapText(std::string_view text, std::size_t width, std::size_t indent, std::size_t start) {
  std::string out;
  std::size_t column = start;
  bool lineEmpty = true;
  std::size_t from = 0;
  for (bool first = true; from <= text.size(); first = false) {
    const std::size_t end = std::min(text.find('\n', from), text.size());
    if (!first) {
      out += "\n" + std::string(indent, ' ');
      column = indent;
      lineEmpty = true;
    }
    for (const std::string& word : wordsOf(text.substr(from, end - from))) {
      const std::size_t columns = columnsOf(word);
      if (!lineEmpty && column + 1 + columns > width) {
        out += "\n" + std::string(indent, ' ');
        column = indent;
        lineEmpty = true;
      }
      if (!lineEmpty) {
        out += ' ';
        ++column;
      }
      out += word;
      column += columns;
      lineEmpty = false;
    }
    from = end + 1;
  }
  return out;
}

std::string exitCodesFooter(const std::vector<std::pair<int, std::string>>& codes) {
  std::string text = "Exit codes:";
  for (const auto& [code, meaning] : codes) text += "\n  " + std::to_string(code) + "  " + meaning;
  return text;
}

HelpFormatter::HelpFormatter(std::size_t width) : width_(std::max(width, kNarrowest)) {}

std::string HelpFormatter::twoColumns(const std::vector<std::pair<std::string, std::string>>& rows) const {
  std::size_t longest = 0;
  for (const auto& row : rows) longest = std::max(longest, columnsOf(row.first));
  // A column past three eighths of the line would leave the texts too narrow; longer terms take a line of their own.
  const std::size_t column = std::min(kTermIndent + longest + 2, std::max<std::size_t>(16, width_ * 3 / 8));
  std::string out;
  for (const auto& [term, text] : rows) {
    std::size_t used = 0;
    out += std::string(kTermIndent, ' ') + wrappedTerm(term, width_, used);
    if (!text.empty()) {
      out += used + 2 <= column ? std::string(column - used, ' ') : "\n" + std::string(column, ' ');
      out += wrapText(text, width_, column, column);
    }
    out += "\n";
  }
  return out;
}

std::string HelpFormatter::make_usage(const CLI::App* app, std::string name) const {
  std::string usage = "Usage: " + name;
  const auto options = app->get_options([](const CLI::Option* option) { return option->nonpositional(); });
  if (!options.empty()) usage += " [OPTIONS]";
  for (const CLI::Option* option : options) {
    if (!option->get_required()) continue;
    std::istringstream names(option->get_name(false, true));
    std::string first;
    std::getline(names, first, ',');
    usage += " " + first + (option->get_type_size() != 0 ? " " + option->get_type_name() : "");
  }
  for (const CLI::Option* option : app->get_options([](const CLI::Option* o) { return o->get_positional(); })) {
    const std::string positional = option->get_name();
    usage += " " + (option->get_required() ? positional : "[" + positional + "]");
  }
  if (!app->get_subcommands([](const CLI::App* sub) { return !sub->get_disabled(); }).empty()) {
    usage += app->get_require_subcommand_min() > 0 ? " COMMAND" : " [COMMAND]";
  }
  return wrapText(usage, width_, std::string("Usage: ").size()) + "\n";
}

std::string HelpFormatter::make_help(const CLI::App* app, std::string name, CLI::AppFormatMode) const {
  std::string out = make_usage(app, name);
  if (!app->get_description().empty()) out += "\n" + wrapText(app->get_description(), width_, 0) + "\n";

  std::vector<std::pair<std::string, std::string>> positionals;
  for (const CLI::Option* option : app->get_options([](const CLI::Option* o) { return o->get_positional(); })) {
    if (!option->get_group().empty()) positionals.emplace_back(option->get_name(), optionText(*option));
  }
  if (!positionals.empty()) out += "\nArguments:\n" + twoColumns(positionals);

  std::vector<std::pair<std::string, std::string>> commands;
  for (const CLI::App* sub : app->get_subcommands([](const CLI::App* s) { return !s->get_disabled(); })) {
    commands.emplace_back(sub->get_name(), sub->get_description());
  }
  if (!commands.empty()) out += "\nCommands:\n" + twoColumns(commands);

  for (const std::string& group : app->get_groups()) {
    if (group.empty()) continue;  // Hidden options.
    std::vector<std::pair<std::string, std::string>> rows;
    for (const CLI::Option* option : app->get_options(
             [&group](const CLI::Option* o) { return o->nonpositional() && o->get_group() == group; })) {
      rows.emplace_back(optionTerm(*option), optionText(*option));
    }
    if (!rows.empty()) out += "\n" + group + ":\n" + twoColumns(rows);
  }

  if (!app->get_footer().empty()) {
    out += "\n";
    std::istringstream lines(app->get_footer());
    for (std::string line; std::getline(lines, line);) out += footerLine(line, width_) + "\n";
  }
  return out;
}

}  // namespace arap::app
