/// libFuzzer target for readDmatSelection (libigl ASCII .dmat selection vectors).

#include <cstddef>
#include <cstdint>

#include "arap/selection_io.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = arap::fuzz::writeScratchFile("input.dmat", {reinterpret_cast<const char*>(data), size});
  arap::fuzz::expectReturnOrInputError([&] { arap::readDmatSelection(path); });
  return 0;
}
