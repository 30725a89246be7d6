#include "arap/selection_io.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>

#include "arap/errors.h"
#include "text_file.h"

namespace arap {
namespace {

/// A white-space separated word of a text file and the (1-based) line it is on.
struct Token {
  std::string text;
  int line = 0;
};

/// Splits `text` into tokens, skipping blank lines and, when `hashComments` is set, lines whose first non-blank
/// character is '#'. '\r' counts as white space, so CRLF files read like LF files.
std::vector<Token> tokenize(const std::string& text, bool hashComments) {
  std::vector<Token> tokens;
  int line = 1;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string_view row(text.data() + begin, end - begin);
    const std::size_t first = row.find_first_not_of(" \t\r\f\v");
    if (first != std::string_view::npos && !(hashComments && row[first] == '#')) {
      std::size_t at = first;
      while (at < row.size()) {
        const std::size_t stop = std::min(row.find_first_of(" \t\r\f\v", at), row.size());
        tokens.push_back({std::string(row.substr(at, stop - at)), line});
        at = row.find_first_not_of(" \t\r\f\v", stop);
        if (at == std::string_view::npos) break;
      }
    }
    begin = end + 1;
    ++line;
  }
  return tokens;
}

/// The number of the file's last line, for messages about a value missing at the end.
int lastLine(const std::string& text) {
  int lines = 1;
  for (char c : text) lines += c == '\n';
  // A final line end does not start another line.
  if (!text.empty() && text.back() == '\n') --lines;
  return lines;
}

/// Group numbers above this cannot be a real selection (and keep the int conversion safe).
constexpr int kLargestGroup = 1000000000;

std::string where(const std::filesystem::path& path, int line) {
  return path.string() + ": line " + std::to_string(line) + ": ";
}

/// Reads the 16 numbers of a .def file, row-major.
Eigen::Matrix4d readDefMatrix(const std::filesystem::path& def) {
  const std::string text = readTextFile(def, ".def");
  const std::vector<Token> tokens = tokenize(text, true);
  Eigen::Matrix4d M;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (i == 16) {
      throw InputError(where(def, tokens[i].line) + "a 17th value \"" + tokens[i].text +
                       "\" follows the 4 by 4 matrix; a .def file holds exactly 16 numbers.");
    }
    const auto value = parseFiniteDouble(tokens[i].text);
    if (!value) {
      throw InputError(where(def, tokens[i].line) + "\"" + tokens[i].text + "\" is not a finite number (matrix entry " +
                       std::to_string(i / 4 + 1) + "," + std::to_string(i % 4 + 1) + ").");
    }
    M(static_cast<int>(i / 4), static_cast<int>(i % 4)) = *value;
  }
  if (tokens.size() < 16) {
    throw InputError(where(def, lastLine(text)) + "the file ends after " + std::to_string(tokens.size()) +
                     " numbers, but a 4 by 4 matrix needs 16.");
  }
  // M·[p; 1] is only a point when the last row is (0 0 0 1); a projective row would need a division the survey
  // format does not define.
  if (M.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    std::ostringstream row;
    row << M(3, 0) << " " << M(3, 1) << " " << M(3, 2) << " " << M(3, 3);
    throw InputError(where(def, tokens[12].line) + "the matrix's last row is " + row.str() +
                     ", but an affine motion needs 0 0 0 1.");
  }
  return M;
}

}  // namespace

Constraints readSurveyConstraints(const std::filesystem::path& sel, const std::filesystem::path& def, int vertexCount) {
  const std::string text = readTextFile(sel, ".sel");
  const std::vector<Token> tokens = tokenize(text, true);
  Constraints constraints;
  HandleGroup handle;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (static_cast<long long>(i) == vertexCount) {
      throw InputError(where(sel, tokens[i].line) + "the file has more vertex statuses than the mesh has vertices "
                       "(expected " + std::to_string(vertexCount) + ", found " + std::to_string(tokens.size()) +
                       "; is it the selection of another mesh?).");
    }
    const auto status = parseInteger(tokens[i].text);
    if (!status) {
      throw InputError(where(sel, tokens[i].line) + "\"" + tokens[i].text + "\" (vertex " + std::to_string(i) +
                       ") is not an integer; expected a status 0 (fixed), 1 (free) or 2 (handle).");
    }
    const int vertex = static_cast<int>(i);
    switch (*status) {
      case 0: constraints.stable.push_back(vertex); break;
      case 1: break;
      case 2: handle.vertices.push_back(vertex); break;
      default:
        throw InputError(where(sel, tokens[i].line) + "vertex " + std::to_string(i) + " has status " + tokens[i].text +
                         "; expected 0 (fixed), 1 (free) or 2 (handle).");
    }
  }
  if (static_cast<long long>(tokens.size()) < vertexCount) {
    throw InputError(where(sel, lastLine(text)) + "the file ends with fewer vertex statuses than the mesh has "
                     "vertices (expected " + std::to_string(vertexCount) + ", found " + std::to_string(tokens.size()) +
                     "; is it the selection of another mesh?).");
  }
  if (handle.vertices.empty()) {
    throw InputError(sel.string() + ": no vertex has status 2 (handle), so the motion in " + def.string() +
                     " would move nothing.");
  }

  const Eigen::Matrix4d M = readDefMatrix(def);
  handle.motion.linear = M.topLeftCorner<3, 3>();
  handle.motion.center = Eigen::Vector3d::Zero();
  handle.motion.translation = M.topRightCorner<3, 1>();
  constraints.handles.push_back(std::move(handle));
  return constraints;
}

std::vector<int> readDmatSelection(const std::filesystem::path& path) {
  const std::string text = readTextFile(path, ".dmat");
  const std::vector<Token> tokens = tokenize(text, false);
  if (tokens.size() < 2 || tokens[0].line != tokens[1].line) {
    const int line = tokens.empty() ? 1 : tokens[0].line;
    throw InputError(where(path, line) + "expected the header \"ncols nrows\" (two integers on one line); "
                     "is this a libigl .dmat file?");
  }
  const auto columns = parseInteger(tokens[0].text);
  const auto rows = parseInteger(tokens[1].text);
  const int headerLine = tokens[0].line;
  if (!columns || !rows || *columns < 0 || *rows < 0) {
    throw InputError(where(path, headerLine) + "the header \"" + tokens[0].text + " " + tokens[1].text +
                     "\" is not two non-negative integers \"ncols nrows\".");
  }
  // libigl's writeDMAT(..., ascii = false) writes the header "0 0", then the real "ncols nrows" and raw doubles.
  if (*columns == 0 && *rows == 0) {
    throw InputError(where(path, headerLine) + "this is a binary .dmat file (header \"0 0\"), which is not "
                     "supported; write it as ASCII (igl::writeDMAT with ascii = true).");
  }
  if (*columns != 1 && *rows != 1) {
    throw InputError(where(path, headerLine) + "the header declares " + std::to_string(*columns) + " columns and " +
                     std::to_string(*rows) + " rows, but a selection is a vector with one entry per vertex "
                     "(header \"1 N\" as libigl writes it, or \"N 1\").");
  }
  const long long count = *columns * *rows;
  const long long found = static_cast<long long>(tokens.size()) - 2;
  if (found != count) {
    const int line = found > count ? tokens[static_cast<std::size_t>(count) + 2].line : lastLine(text);
    throw InputError(where(path, line) + "the header declares " + std::to_string(count) + " values, but the file " +
                     "holds " + std::to_string(found) + ".");
  }
  std::vector<int> selection;
  selection.reserve(static_cast<std::size_t>(count));
  for (std::size_t i = 2; i < tokens.size(); ++i) {
    const Token& token = tokens[i];
    const std::string entry = "entry " + std::to_string(i - 2);
    const auto value = parseFiniteDouble(token.text);
    if (!value || *value != std::floor(*value)) {
      throw InputError(where(path, token.line) + entry + " is \"" + token.text + "\", which is not an integer; "
                       "expected -1 (free) or a group number k >= 0.");
    }
    if (*value < -1) {
      throw InputError(where(path, token.line) + entry + " is " + token.text +
                       "; expected -1 (free) or a group number k >= 0.");
    }
    if (*value > kLargestGroup) {
      throw InputError(where(path, token.line) + entry + " is " + token.text + ", beyond the largest group number " +
                       std::to_string(kLargestGroup) + ".");
    }
    selection.push_back(static_cast<int>(*value));
  }
  return selection;
}

}  // namespace arap
