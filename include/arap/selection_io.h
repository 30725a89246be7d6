#pragma once
/// Readers for constraint files written by other tools: the deformation-survey benchmark's `.sel`/`.def` pair
/// (Botsch & Sorkine 2008, "On Linear Variational Surface Deformation Methods") and libigl's ASCII `.dmat` vectors
/// (as used by its tutorials 401 and 405). Both are used by `arap deform --sel F --def G` and by scene files with a
/// "selection".

#include <filesystem>
#include <vector>

#include "arap/constraints.h"

namespace arap {

/// Reads a deformation-survey constraint pair for a mesh of `vertexCount` vertices.
///
/// `sel` holds one status per vertex, in vertex order: 0 fixed, 1 free (deformable region), 2 handle. `def` holds a
/// 4 by 4 row-major matrix M whose last row is 0 0 0 1; every handle vertex p goes to M·[p; 1]. In both files, lines
/// whose first non-blank character is `#` are comments; blank lines, CRLF line ends and several values on one line
/// are accepted.
///
/// Returns the status-0 vertices as `stable` (ascending) and one HandleGroup holding the status-2 vertices
/// (ascending) with linear = M's upper-left 3 by 3 block, center = (0, 0, 0) and translation = M's last column, so
/// that HandleMotion's x -> linear·(x − center) + center + translation is exactly M·[x; 1].
///
/// Throws InputError naming the file (and the line, where there is one) when a file cannot be opened; when `sel`
/// has a token that is not an integer, a status other than 0, 1 or 2, a number of statuses other than `vertexCount`
/// (the message gives expected and found), or no handle vertex; when `def` has a token that is not a finite number,
/// a number of values other than 16, or a last row other than 0 0 0 1.
Constraints readSurveyConstraints(const std::filesystem::path& sel, const std::filesystem::path& def, int vertexCount);

/// Reads a libigl ASCII `.dmat` selection vector: one entry per vertex, −1 for a free vertex and k >= 0 for a vertex
/// of handle group k.
///
/// The file starts with the header `ncols nrows` and then lists the ncols·nrows values in column-major order,
/// separated by any white space (libigl writes one per line). A selection is a vector: libigl writes a column vector
/// as `1 N`, and `N 1` (a row vector) is accepted too, as its values come in the same order. A value must be an
/// integer; it may be written as a decimal with a zero fractional part ("2.0"), as some writers do for doubles.
/// Blank lines and CRLF line ends are accepted.
///
/// Throws InputError naming the file and the line when the file cannot be opened, is a binary `.dmat` (header
/// `0 0`; unsupported, with the remedy), has a malformed header, has more than one row and more than one column,
/// holds more or fewer values than its header declares, or holds a value that is not an integer or is below −1.
std::vector<int> readDmatSelection(const std::filesystem::path& path);

}  // namespace arap
