// The session a mesh file starts: used by `arap view` and by opening another mesh from the viewer.

#include <utility>

#include "viewer_app.h"

namespace arap::viewer {

ViewerSession sessionFor(const std::filesystem::path& input) {
  ViewerSession session;
  session.input = input;
  session.mesh = DeformableMesh::read(input, session.messages, session.messages);
  // The input's own format, so that the saved file is the input with the vertices moved.
  const auto beside = [&](const std::string& suffix) { return input.parent_path() / (input.stem().string() + suffix); };
  session.meshOutput = beside("_deformed" + session.mesh.outputExtension());
  session.sceneOutput = beside("_scene.json");
  return session;
}

}  // namespace arap::viewer
