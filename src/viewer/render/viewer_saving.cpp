// Saving from the viewer: the deformed mesh, the whole input file (a surface or a volume) with its vertices (and
// normals) moved, and the scene. A failed save changes nothing on disk or on screen.

#include <filesystem>

#include "arap/atomic_file.h"
#include "arap/errors.h"
#include "arap/scene.h"
#include "viewer_app_parts.h"

namespace arap::viewer {

bool ViewerApp::saveMesh() {
  try {
    const std::filesystem::path path = requireSavePath(savePaths_.mesh, "mesh");
    refuseToOverwriteInput(path, session_.input, session_.overwriteInput);
    const std::vector<std::string> dropped = session_.mesh.write(path, positions_, options_);
    error_.clear();
    report("saved the deformed mesh to " + path.string());
    for (const std::string& line : dropped) log(line);
    savedEdits_.markSeen(state_.revision());
    savedShape_.markSeen(positionsVersion_);
    return true;
  } catch (const std::exception& error) {
    reportError(std::string("The mesh was not saved: ") + error.what() + kKeptAfterFailedSave);
    savePaths_.focusMesh = true;
    return false;
  }
}

std::filesystem::path ViewerApp::requireSavePath(const std::string& path, const std::string& what) {
  if (path.empty()) throw OutputError("There is no " + what + " file to save to: type one under \"Save to\".");
  return path;
}

void ViewerApp::saveScene() {
  try {
    Scene scene;
    scene.mesh = std::filesystem::absolute(session_.input);
    scene.constraints = state_.constraints();
    scene.baked = state_.bakedConstraints();
    scene.solver = SolverOverrides::allOf(options_);
    const std::filesystem::path path = requireSavePath(savePaths_.scene, "scene");
    refuseToOverwriteInput(path, session_.input, session_.overwriteInput);
    writeScene(path, scene);
    error_.clear();
    report("saved the scene to " + path.string());
  } catch (const std::exception& error) {
    reportError(std::string("The scene was not saved: ") + error.what() + kKeptAfterFailedSave);
    savePaths_.focusScene = true;
  }
}

}  // namespace arap::viewer
