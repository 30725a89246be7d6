/// libFuzzer target for the project's own mesh parsers through readMesh (parsing and validation, as `arap deform`
/// runs them). Built twice: ARAP_FUZZ_EXTENSION ".off" (the OFF parser) and ".obj" (the OBJ parser).

#include <cstddef>
#include <cstdint>

#include "arap/mesh_io.h"
#include "fuzz_input.h"

#ifndef ARAP_FUZZ_EXTENSION
#error "define ARAP_FUZZ_EXTENSION as \".off\" or \".obj\""
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = arap::fuzz::writeScratchFile(std::string("input") + ARAP_FUZZ_EXTENSION,
                                                 {reinterpret_cast<const char*>(data), size});
  arap::fuzz::expectReturnOrInputError([&] { arap::readMesh(path); });
  return 0;
}
