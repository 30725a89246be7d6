/// libFuzzer target for readScene (scene JSON, and the .dmat selection it may name).
///
/// Input layout: SCENE ['\0' DMAT]. The scene is written as scene.json; when a NUL follows, the bytes after it are
/// written beside it as selection.dmat (the seeds name it with "selection": "selection.dmat"); otherwise
/// selection.dmat is removed, so every input is read the same way whatever ran before it.

#include <cstddef>
#include <cstdint>

#include "arap/primitive_meshes.h"
#include "arap/scene.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const auto [scene, dmat] = arap::fuzz::splitAt(input, '\0');
  if (scene.size() == input.size()) {
    arap::fuzz::removeScratchFile("selection.dmat");
  } else {
    arap::fuzz::writeScratchFile("selection.dmat", dmat);
  }
  const auto path = arap::fuzz::writeScratchFile("scene.json", scene);
  arap::fuzz::expectReturnOrInputError([&] {
    arap::Scene read = arap::readScene(path);
    // Resolving and validate() are what the CLI runs next; a small mesh (a cube's 8 vertices) exercises the
    // selectors and the range checks too.
    static const arap::MeshData cube = arap::makeBox(Eigen::Vector3d::Ones(), Eigen::Vector3i::Ones());
    read.resolveSelectors(cube.positions, cube.triangles);
    read.validate(8, path);
  });
  return 0;
}
