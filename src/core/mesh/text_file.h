#pragma once
/// Reading whole text files and cutting them into numbered, tokenized lines or words; shared by the mesh parsers and
/// the scene and selection readers.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace arap {

/// One non-blank line of a text file after removing its `#` comment: its 1-based number and its tokens.
struct TextLine {
  int number = 0;                       ///< 1-based line number in the file.
  std::vector<std::string_view> tokens;  ///< Words separated by spaces, tabs or a trailing CR; views into the text.
};

/// Size of the regular file at `path` in bytes; throws InputError (naming the file) when it is missing, a
/// directory, not a regular file, or empty.
std::uintmax_t checkedFileSize(const std::filesystem::path& path);

/// The whole content of the file at `path` (checked as in checkedFileSize); throws InputError when unreadable.
std::string readWholeFile(const std::filesystem::path& path);

/// The whole content of the regular file at `path`, read as the `what` file ("scene", ".sel", …) that messages
/// name; throws InputError when it is missing, a folder, not a regular file (a device or a pipe, which could be
/// endless), or unreadable. An empty file is returned as "", for the caller to judge.
std::string readTextFile(const std::filesystem::path& path, const std::string& what);

/// Walks the whitespace-separated words of a text from a byte offset, counting lines, without keeping them (for
/// formats whose values are words, not lines: PLY bodies, STL).
class WordCursor {
 public:
  /// Starts at byte `start` of `text`, which is on line `firstLine`.
  explicit WordCursor(std::string_view text, std::size_t start = 0, int firstLine = 1)
      : text_(text), at_(start), line_(firstLine) {}
  /// The next word, or nullopt at the end of the text.
  std::optional<std::string_view> next();
  /// The line of the last word read (the line before the first one until then).
  int line() const { return wordLine_; }

 private:
  std::string_view text_;
  std::size_t at_;
  int line_;
  int wordLine_ = line_ - 1;
};

/// The words of the line that starts at byte `at` of `text`, which then moves to the start of the next line.
std::vector<std::string_view> nextLineWords(std::string_view text, std::size_t& at);

/// The non-blank lines of `text` with `#` comments removed; LF and CRLF line endings both work.
std::vector<TextLine> tokenizedLines(std::string_view text);

/// The token as a finite double, read exactly with std::from_chars; nullopt for nan, inf, overflow or garbage.
std::optional<double> parseFiniteDouble(std::string_view token);

/// The token as a whole decimal integer (an optional sign, then digits only); nullopt otherwise or on overflow.
std::optional<std::int64_t> parseInteger(std::string_view token);

/// `count` and the noun, singular or plural as the count needs: "1 face", "2 faces", "3 vertices".
std::string counted(std::int64_t count, const std::string& singular, const std::string& plural);

/// The tokens joined by single spaces, cut to about 60 characters, control bytes shown as '?', for quoting a line
/// in a message.
std::string quoteTokens(const std::vector<std::string_view>& tokens);

}  // namespace arap
