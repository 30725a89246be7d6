#pragma once
/// The library's version and the commit it was built from.

namespace arap {

/// The version, "MAJOR.MINOR.PATCH" (CMake's project version).
const char* version();

/// The git commit the library was built from (its short hash, with "+" when tracked files had changes), or
/// "unknown" when it was built outside a git checkout.
const char* buildCommit();

}  // namespace arap
