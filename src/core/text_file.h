#pragma once
/// Reading whole text files and cutting them into numbered, tokenized lines; shared by the OFF and OBJ parsers and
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
