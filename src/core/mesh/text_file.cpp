#include "text_file.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>

#include "arap/errors.h"

namespace arap {

std::uintmax_t checkedFileSize(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (status.type() == std::filesystem::file_type::not_found) {
    throw InputError(name + ": the file does not exist; check the path.");
  }
  if (error) throw InputError(name + ": the file cannot be accessed (" + error.message() + ").");
  if (std::filesystem::is_directory(status)) {
    throw InputError(name + ": this is a directory, not a mesh file; give the path of a mesh file.");
  }
  if (!std::filesystem::is_regular_file(status)) throw InputError(name + ": this is not a regular file.");
  const auto size = std::filesystem::file_size(path, error);
  if (error) throw InputError(name + ": the size of the file cannot be read (" + error.message() + ").");
  if (size == 0) throw InputError(name + ": the file is empty (0 bytes); it holds no mesh.");
  return size;
}

std::string readWholeFile(const std::filesystem::path& path) {
  const auto size = checkedFileSize(path);
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw InputError(path.string() + ": the file cannot be opened for reading; check its permissions.");
  std::string text;
  text.resize(static_cast<std::size_t>(size));
  stream.read(text.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(stream.gcount()) != size) {
    throw InputError(path.string() + ": reading the file failed after " + std::to_string(stream.gcount()) + " of " +
                     std::to_string(size) + " bytes.");
  }
  return text;
}

std::string readTextFile(const std::filesystem::path& path, const std::string& what) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (std::filesystem::is_directory(status)) {
    throw InputError(path.string() + ": this is a folder, not a " + what + " file.");
  }
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    throw InputError(path.string() + ": this is not a regular file (a device or a pipe); give the path of a " + what +
                     " file.");
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream) {
    throw InputError(path.string() + ": cannot open the " + what + " file (" + std::strerror(errno) +
                     "); check the path.");
  }
  std::string text((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  if (stream.bad()) throw InputError(path.string() + ": reading the " + what + " file failed.");
  return text;
}

namespace {
constexpr std::string_view kWordSpace = " \t\r\n\v\f";
}  // namespace

std::optional<std::string_view> WordCursor::next() {
  while (at_ < text_.size() && kWordSpace.find(text_[at_]) != std::string_view::npos) {
    if (text_[at_++] == '\n') ++line_;
  }
  if (at_ == text_.size()) return std::nullopt;
  const std::size_t start = at_;
  while (at_ < text_.size() && kWordSpace.find(text_[at_]) == std::string_view::npos) ++at_;
  wordLine_ = line_;
  return text_.substr(start, at_ - start);
}

std::vector<std::string_view> nextLineWords(std::string_view text, std::size_t& at) {
  std::size_t end = text.find('\n', at);
  if (end == std::string_view::npos) end = text.size();
  std::vector<std::string_view> words;
  WordCursor cursor(text.substr(0, end), at);
  while (const auto word = cursor.next()) words.push_back(*word);
  at = end + 1;
  return words;
}

std::vector<TextLine> tokenizedLines(std::string_view text) {
  std::vector<TextLine> lines;
  int number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    ++number;
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    line = line.substr(0, line.find('#'));
    TextLine tokenized;
    tokenized.number = number;
    std::size_t position = 0;
    // A CR is whitespace here, so CRLF files and stray CRs before a newline read like LF files.
    constexpr std::string_view kSpace = " \t\r\v\f";
    while (true) {
      position = line.find_first_not_of(kSpace, position);
      if (position == std::string_view::npos) break;
      std::size_t wordEnd = line.find_first_of(kSpace, position);
      if (wordEnd == std::string_view::npos) wordEnd = line.size();
      tokenized.tokens.push_back(line.substr(position, wordEnd - position));
      position = wordEnd;
    }
    if (!tokenized.tokens.empty()) lines.push_back(std::move(tokenized));
  }
  return lines;
}

std::optional<double> parseFiniteDouble(std::string_view token) {
  // from_chars refuses a leading '+', which some writers emit.
  if (token.size() > 1 && token.front() == '+' && token[1] != '-' && token[1] != '+') token.remove_prefix(1);
  if (token.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (end != token.data() + token.size()) return std::nullopt;
  if (error == std::errc::result_out_of_range) {
    // Out of range is either an overflow (refused) or an underflow towards zero, which strtod rounds correctly.
    const std::string copy(token);
    value = std::strtod(copy.c_str(), nullptr);
    if (!std::isfinite(value)) return std::nullopt;
    return value;
  }
  if (error != std::errc() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<std::int64_t> parseInteger(std::string_view token) {
  if (token.size() > 1 && token.front() == '+' && token[1] != '-' && token[1] != '+') token.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size() || token.empty()) return std::nullopt;
  return value;
}

std::string counted(std::int64_t count, const std::string& singular, const std::string& plural) {
  return std::to_string(count) + " " + (count == 1 ? singular : plural);
}

std::string quoteTokens(const std::vector<std::string_view>& tokens) {
  constexpr std::size_t kMaxQuoted = 60;
  std::string joined;
  for (const auto token : tokens) {
    if (!joined.empty()) joined += ' ';
    joined += token;
    if (joined.size() > kMaxQuoted) {
      joined.resize(kMaxQuoted);
      joined += "...";
      break;
    }
  }
  // Binary junk must not reach the terminal raw, and a NUL would end the message at what().
  for (char& c : joined) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return "'" + joined + "'";
}

}  // namespace arap
