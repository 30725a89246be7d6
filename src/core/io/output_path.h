#pragma once
// What the surface and volume writers check of a path before they write: shared by mesh_io.cpp and volume_io.cpp.

#include <filesystem>
#include <string>

namespace arap {

// The extension of `path` in lower case, with its dot (".off"), or "" without one.
std::string lowercaseExtension(const std::filesystem::path& path);

// Throws OutputError: "Could not write PATH: WHY; no file was changed."
[[noreturn]] void refuseToWrite(const std::filesystem::path& path, const std::string& why);

// Throws OutputError (refuseToWrite) when `path` is a directory or its folder does not exist.
void checkOutputFolder(const std::filesystem::path& path);

}  // namespace arap
