#pragma once
/// Checks of STL files for what OpenMesh 9.0 reads silently or wrongly: done on the file's bytes before OpenMesh
/// sees them.

#include <filesystem>
#include <string_view>

namespace arap {

/// Refuses an STL that is neither a binary STL of exactly 84 + 50·n bytes nor a complete ASCII STL: in ASCII every
/// `vertex` has 3 finite numbers, every facet one `outer loop` followed by its 3 vertices, no other line holds "outer"
/// (OpenMesh reads the 3 lines after any such line as corners), and the file ends with `endsolid` (OpenMesh drops a
/// cut facet and reads "nan" or "1x" as some number); in both, no corner has a coordinate that is not 0 but smaller
/// than 2^-100 (OpenMesh merges points closer than FLT_MIN in an order-dependent way there). `text` is the whole
/// file. Throws InputError naming `path`.
void precheckStl(const std::filesystem::path& path, std::string_view text);

}  // namespace arap
