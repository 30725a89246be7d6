#pragma once
/// Writing a file so that it is either completely written or not changed at all.

#include <filesystem>
#include <functional>
#include <ostream>

namespace arap {

/// Writes `target` by calling `write` on a stream to a temporary file beside it, then renaming that file over
/// `target`. On any failure (the target's folder missing or not writable, a directory in the way, no space, an
/// exception from `write`) the temporary file is removed, any previous `target` is left untouched, and OutputError
/// is thrown with a sentence naming `target` (exceptions from `write` propagate unchanged after the clean-up).
void writeFileAtomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& write);

/// Throws OutputError when `target` and `input` name the same existing file, unless `force` is set: results must
/// never silently replace their input.
void refuseToOverwriteInput(const std::filesystem::path& target, const std::filesystem::path& input, bool force);

}  // namespace arap
