#pragma once
/// What every fuzz target shares: a per-process scratch folder for the files the readers (which take paths) are
/// given, and the rule that decides whether a reader's reaction to an input is acceptable.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <typeinfo>

#include "arap/errors.h"

namespace arap::fuzz {

/// The scratch folder of this process ($TMPDIR/arap-fuzz-<pid>), created on first use and removed at exit. Each
/// libFuzzer job is its own process, so parallel jobs (-jobs=N) never share a file.
inline const std::filesystem::path& scratchFolder() {
  static const std::filesystem::path folder = [] {
    const auto path = std::filesystem::temp_directory_path() / ("arap-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    return path;
  }();
  // Removed when libFuzzer exits normally; after a crash it is left for inspection.
  static const bool cleanup = std::atexit([] {
    std::error_code ignored;
    std::filesystem::remove_all(folder, ignored);
  }) == 0;
  (void)cleanup;
  return folder;
}

/// Writes `bytes` to `name` in the scratch folder (replacing what an earlier input left) and returns its path.
inline std::filesystem::path writeScratchFile(const std::string& name, std::string_view bytes) {
  const auto path = scratchFolder() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz harness: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

/// Removes `name` from the scratch folder, so that an input that does not provide it does not see an earlier one's.
inline void removeScratchFile(const std::string& name) {
  std::error_code ignored;
  std::filesystem::remove(scratchFolder() / name, ignored);
}

/// Runs `read`. Returning, or throwing InputError or OutputError, is the documented behaviour for any input; any
/// other exception is a finding: it is printed and the process aborts, so libFuzzer saves the reproducer. Crashes,
/// sanitizer reports, time-outs and huge allocations are caught by libFuzzer itself.
template <typename Read>
void expectReturnOrInputError(Read read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const OutputError&) {
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fuzz finding: the reader threw %s (not InputError/OutputError): %s\n", typeid(error).name(),
                 error.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz finding: the reader threw a non-std exception\n");
    std::abort();
  }
}

/// The part of `data` before the first `separator` byte, and the rest after it (empty when there is none).
inline std::pair<std::string_view, std::string_view> splitAt(std::string_view data, char separator) {
  const auto at = data.find(separator);
  if (at == std::string_view::npos) return {data, {}};
  return {data.substr(0, at), data.substr(at + 1)};
}

}  // namespace arap::fuzz
