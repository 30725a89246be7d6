#include "arap/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <system_error>

#include "arap/errors.h"

namespace arap {
namespace {

std::filesystem::path temporaryPathBeside(const std::filesystem::path& target) {
  std::random_device device;
  const auto suffix = std::to_string(::getpid()) + "-" + std::to_string(device());
  return target.parent_path() / ("." + target.filename().string() + ".tmp-" + suffix);
}

[[noreturn]] void fail(const std::filesystem::path& target, const std::string& why) {
  throw OutputError("Could not write " + target.string() + ": " + why + "; no file was changed.");
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& target, const std::function<void(std::ostream&)>& write) {
  std::error_code error;
  if (std::filesystem::is_directory(target, error)) fail(target, "it is a directory");
  const auto folder = target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
  if (!std::filesystem::is_directory(folder, error)) fail(target, "the folder " + folder.string() + " does not exist");

  const auto temporary = temporaryPathBeside(target);
  try {
    std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
    if (!stream) fail(target, std::string("cannot create a file in ") + folder.string() + " (" + std::strerror(errno) + ")");
    write(stream);
    stream.flush();
    if (!stream) fail(target, "writing failed (is the disk full?)");
    stream.close();
    if (stream.fail()) fail(target, "closing the file failed (is the disk full?)");
  } catch (...) {
    std::filesystem::remove(temporary, error);
    throw;
  }
  std::filesystem::rename(temporary, target, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    fail(target, "renaming the temporary file failed (" + error.message() + ")");
  }
}

void refuseToOverwriteInput(const std::filesystem::path& target, const std::filesystem::path& input, bool force) {
  if (force || input.empty()) return;
  std::error_code error;
  if (std::filesystem::exists(target, error) && std::filesystem::equivalent(target, input, error)) {
    throw OutputError("Refusing to write " + target.string() +
                      ": it is the input file; choose another output path or pass --force.");
  }
}

}  // namespace arap
