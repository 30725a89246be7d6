// `arap view MESH [-o OUT] [--scene SCENE.json]`: loads the mesh (and a scene), then runs the interactive viewer.

#include <filesystem>
#include <iostream>
#include <string>

#include "arap/atomic_file.h"
#include "arap/mesh_io.h"
#include "arap/scene.h"
#include "commands.h"
#include "viewer_app.h"

namespace arap::app {
namespace {

namespace fs = std::filesystem;

struct ViewArguments {
  std::string input;
  std::string output;
  std::string scene;
  bool force = false;
  bool stats = false;
};

// Beside the input: `<stem><suffix>`.
fs::path besideInput(const fs::path& input, const std::string& suffix) {
  return input.parent_path() / (input.stem().string() + suffix);
}

int runView(const ViewArguments& args) {
  viewer::ViewerSession session;
  session.input = args.input;
  LoadedMesh loaded = readMesh(session.input);  // Throws InputError; main prints it and exits 2.
  session.mesh = std::move(loaded.mesh);
  session.messages = loaded.warnings;
  session.messages.insert(session.messages.end(), loaded.notices.begin(), loaded.notices.end());
  // The input's own format, so that the saved file is the input with the vertices moved.
  const std::string format = extensionOf(session.mesh.format);
  session.meshOutput = args.output.empty() ? besideInput(session.input, "_deformed" + format) : fs::path(args.output);
  session.sceneOutput = besideInput(session.input, "_scene.json");
  session.overwriteInput = args.force;
  session.printStats = args.stats;
  refuseToOverwriteInput(session.meshOutput, session.input, args.force);  // Throws OutputError before any work.
  checkMeshOutputPath(session.meshOutput);

  if (!args.scene.empty()) {
    const Scene scene = readScene(args.scene);
    scene.validate(static_cast<int>(session.mesh.positions.rows()), args.scene);
    session.constraints = scene.constraints;
    scene.solver.applyTo(session.options);
    session.messages.push_back("Loaded the scene " + args.scene + ".");
  }

  try {
    return viewer::runViewer(session);
  } catch (const viewer::ViewerError& error) {
    std::cerr << "arap: " << error.what() << "\n";
    return 4;
  }
}

}  // namespace

Command addViewCommand(CLI::App& app) {
  auto args = std::make_shared<ViewArguments>();
  CLI::App* command = app.add_subcommand("view", "Deform a mesh interactively (needs a display with OpenGL 3.3).");
  command->add_option("mesh", args->input, "The mesh to deform (.off, .obj, .ply, .stl).")->required();
  command->add_option("-o,--output", args->output,
                      "Where Ctrl+S saves the deformed mesh (.off, .obj, .ply, .stl; default <mesh stem>_deformed beside "
                      "the mesh, in its format; never the mesh itself unless --force).");
  command->add_option("--scene", args->scene,
                      "A scene JSON to start from (Ctrl+Shift+S saves the session to <mesh stem>_scene.json "
                      "beside the mesh).");
  command->add_flag("-f,--force", args->force, "Allow Ctrl+S to replace the input mesh.");
  command->add_flag("--stats", args->stats,
                    "Print the solver thread's iterations per second and the frames drawn per second, once a "
                    "second while it works.");
  return {command, [args] { return runView(*args); }};
}

}  // namespace arap::app
