#pragma once
/// The interactive viewer: a GLFW window with OpenGL 3.3, the side panel, picking and the solver thread.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "arap/constraints.h"
#include "arap/deformable_mesh.h"
#include "arap/solver_options.h"

namespace arap::viewer {

/// The viewer cannot run here: no display, no OpenGL 3.3 core context, or no usable shaders. `arap view` prints
/// the sentence and exits with code 4.
class ViewerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Everything a viewer session starts from.
struct ViewerSession {
  std::filesystem::path input;          ///< The mesh file (for the window title and refusing to overwrite it).
  DeformableMesh mesh;                  ///< The mesh as read: a surface, or a volume (drawn by its boundary).
  std::filesystem::path meshOutput;     ///< Where Ctrl+S writes the deformed mesh.
  std::filesystem::path sceneOutput;    ///< Where Ctrl+Shift+S writes the scene.
  bool overwriteInput = false;          ///< --force: a save may replace the input file.
  Constraints constraints;              ///< Initial constraints (from --scene), already validated.
  std::vector<Constraints> bakedEdits;  ///< The scene's earlier edits ("baked"), oldest first ...
  std::vector<Positions> bakedRests;    ///< ... and the rest pose each left (bakeStages): the last is the session's.
  SolverOptions options;                ///< Initial solver settings.
  std::vector<std::string> messages;    ///< Loader warnings and notices to show in the panel.
  bool printStats = false;              ///< --stats: print solver iterations/s and frames/s every second of work.
};

/// The session for the mesh file `input`, as `arap view INPUT` starts it: the mesh read whole, a surface or (when
/// isVolumeMeshPath) a volume of tetrahedra (its warnings and notices as messages), Ctrl+S writing `<stem>_deformed` in
/// its own format beside it and Ctrl+Shift+S
/// `<stem>_scene.json`, no constraints, default solver settings. Throws InputError naming the file and the problem.
ViewerSession sessionFor(const std::filesystem::path& input);

/// Opens the window and runs until it is closed. Returns the exit code (0, or 4 when the window opened but the
/// shaders could not be built, after showing why). Throws ViewerError when no window can be opened. Closed while
/// the solver computes weights or factors, which cannot be interrupted, it hides the window and ends the process
/// at once with std::quick_exit (output flushed; nothing is unsaved then, since every save completes before the
/// next event).
int runViewer(ViewerSession session);

}  // namespace arap::viewer
