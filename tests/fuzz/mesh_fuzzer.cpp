/// libFuzzer target for the mesh readers through readMesh (parsing and validation, as `arap deform` runs them).
/// Built once per ARAP_FUZZ_EXTENSION: ".off" and ".obj" (the project's parsers), ".ply" and ".stl" (the byte
/// pre-check, then OpenMesh's readers).

#include <cstddef>
#include <cstdint>

#include "arap/mesh_io.h"
#include "fuzz_input.h"

#ifndef ARAP_FUZZ_EXTENSION
#error "define ARAP_FUZZ_EXTENSION as \".off\", \".obj\", \".ply\" or \".stl\""
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = arap::fuzz::writeScratchFile(std::string("input") + ARAP_FUZZ_EXTENSION,
                                                 {reinterpret_cast<const char*>(data), size});
  arap::fuzz::expectReturnOrInputError([&] { arap::readMesh(path); });
  return 0;
}
