// The session a mesh file starts: used by `arap view` and by opening another mesh from the viewer.

#include <utility>

#include "arap/mesh_io.h"
#include "viewer_app.h"

namespace arap::viewer {

ViewerSession sessionFor(const std::filesystem::path& input) {
  ViewerSession session;
  session.input = input;
  LoadedMesh loaded = readMesh(input);
  session.mesh = std::move(loaded.mesh);
  session.messages = std::move(loaded.warnings);
  session.messages.insert(session.messages.end(), loaded.notices.begin(), loaded.notices.end());
  // The input's own format, so that the saved file is the input with the vertices moved.
  const auto beside = [&](const std::string& suffix) { return input.parent_path() / (input.stem().string() + suffix); };
  session.meshOutput = beside(std::string("_deformed") + extensionOf(session.mesh.format));
  session.sceneOutput = beside("_scene.json");
  return session;
}

}  // namespace arap::viewer
