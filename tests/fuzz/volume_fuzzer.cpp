/// libFuzzer target for the volume mesh readers and writers through readVolumeMesh and writeVolumeMesh. Built once
/// per ARAP_FUZZ_EXTENSION: ".mesh" (MEDIT), ".msh" (gmsh) and ".node" (TetGen), whose input is `NODE` `\0` `ELE`
/// [`\0` `FACE`]: the bytes before the first NUL are the .node file, those after it the .ele file, and those after a
/// second NUL a .face file beside them. Whatever is read is written back in its own format, which must read again
/// with the same positions and tetrahedra: a file the tool accepts never turns into one it refuses.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

#include "arap/volume_mesh.h"
#include "fuzz_input.h"

#ifndef ARAP_FUZZ_EXTENSION
#error "define ARAP_FUZZ_EXTENSION as \".mesh\", \".msh\" or \".node\""
#endif

namespace {

/// Writes the input as the file(s) the reader is given and returns the path to read.
std::filesystem::path writeInput(std::string_view data) {
  const std::string extension = ARAP_FUZZ_EXTENSION;
  if (extension != ".node") return arap::fuzz::writeScratchFile("input" + extension, data);
  const auto [node, rest] = arap::fuzz::splitAt(data, '\0');
  const auto [ele, face] = arap::fuzz::splitAt(rest, '\0');
  arap::fuzz::writeScratchFile("input.ele", ele);
  if (face.empty()) {
    arap::fuzz::removeScratchFile("input.face");
  } else {
    arap::fuzz::writeScratchFile("input.face", face);
  }
  return arap::fuzz::writeScratchFile("input.node", node);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = writeInput({reinterpret_cast<const char*>(data), size});
  std::optional<arap::LoadedVolume> loaded;
  arap::fuzz::expectReturnOrInputError([&] { loaded = arap::readVolumeMesh(path); });
  if (!loaded) return 0;
  arap::fuzz::removeScratchFile("copy.face");  // Written again when the input has one.
  const auto copy = path.parent_path() / (std::string("copy") + ARAP_FUZZ_EXTENSION);
  arap::writeVolumeMesh(copy, loaded->mesh);  // Any exception escapes: libFuzzer reports it.
  const arap::LoadedVolume again = arap::readVolumeMesh(copy);
  if (again.mesh.tetrahedra != loaded->mesh.tetrahedra || again.mesh.positions != loaded->mesh.positions) {
    std::fprintf(stderr, "the volume mesh written back has other tetrahedra or positions than the one read\n");
    std::abort();
  }
  return 0;
}
