/// libFuzzer target for the mesh readers and writers through readMesh and writeMesh, as `arap deform` runs them.
/// Built once per ARAP_FUZZ_EXTENSION: ".off", ".obj" and ".ply" (the project's parsers), ".stl" (the byte
/// pre-check, then OpenMesh's reader). Whatever is read is written back in its own format, which must read again
/// with the same polygons: a file the tool accepts never turns into one it refuses.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "arap/mesh_io.h"
#include "fuzz_input.h"

#ifndef ARAP_FUZZ_EXTENSION
#error "define ARAP_FUZZ_EXTENSION as \".off\", \".obj\", \".ply\" or \".stl\""
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = arap::fuzz::writeScratchFile(std::string("input") + ARAP_FUZZ_EXTENSION,
                                                 {reinterpret_cast<const char*>(data), size});
  std::optional<arap::LoadedMesh> loaded;
  arap::fuzz::expectReturnOrInputError([&] { loaded = arap::readMesh(path); });
  if (!loaded) return 0;
  const auto copy = path.parent_path() / (std::string("copy") + ARAP_FUZZ_EXTENSION);
  arap::writeMesh(copy, loaded->mesh);  // Any exception escapes: libFuzzer reports it.
  const arap::LoadedMesh again = arap::readMesh(copy);
  if (again.mesh.faceStarts != loaded->mesh.faceStarts || again.mesh.cornerVertices != loaded->mesh.cornerVertices) {
    std::fprintf(stderr, "the mesh written back has other polygons than the one read\n");
    std::abort();
  }
  return 0;
}
