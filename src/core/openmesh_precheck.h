#pragma once
/// Checks of PLY and STL files for what OpenMesh 9.0 reads silently, wrongly or by allocating what the file
/// declares: done on the file's bytes before OpenMesh sees them.

#include <filesystem>
#include <string_view>

namespace arap {

/// Refuses a PLY whose header is malformed (an unknown keyword, a bad format, element or property line, no
/// end_header, on which OpenMesh would loop for ever) or whose elements do not fit it: a binary body shorter than
/// the declared counts need (before OpenMesh reserves them), or an ASCII body that ends early, holds more than
/// declared, has a value that is not a finite number (or a whole one, for integer properties), or a face index
/// outside the declared vertices, or whose first line is not "ply". `text` is the whole file. Throws InputError
/// naming `path` and the line.
void precheckPly(const std::filesystem::path& path, std::string_view text);

/// Refuses an STL that is neither a binary STL of exactly 84 + 50·n bytes nor a complete ASCII STL: in ASCII every
/// `vertex` has 3 finite numbers, every facet 3 vertices, and the file ends with `endsolid` (OpenMesh drops a cut
/// facet and reads "nan" or "1x" as some number). `text` is the whole file. Throws InputError naming `path`.
void precheckStl(const std::filesystem::path& path, std::string_view text);

}  // namespace arap
