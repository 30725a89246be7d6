// The viewer's window, event handling and frame loop. The frame loop never waits for the solver: it sends the
// newest constraints when they changed, takes whatever shape the solver thread published last, and draws.

#include "viewer_app.h"

#include <epoxy/gl.h>
// GLFW after epoxy, which provides the GL declarations.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <exception>
#include <glm/gtc/matrix_transform.hpp>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "arap/atomic_file.h"
#include "arap/errors.h"
#include "arap/mesh_io.h"
#include "arap/pick/picker.h"
#include "arap/scene.h"
#include "arap/solver.h"
#include "camera.h"
#include "handle_drag.h"
#include "interaction_state.h"
#include "key_bindings.h"
#include "mesh_renderer.h"
#include "screenshot.h"
#include "side_panel.h"
#include "solver_worker.h"
#include "vertex_selection.h"

namespace arap::viewer {

namespace {

constexpr double kFrameSeconds = 1.0 / 60.0;   // Frame cap, so the render loop leaves the cores to the solver.
constexpr double kIdleWaitSeconds = 0.1;       // Event wait when nothing moves.
constexpr double kBusyRedrawSeconds = 0.25;    // Panel refresh while the solver works and nothing else changes.
constexpr double kFpsWindowSeconds = 0.5;      // Frames drawn are counted over this window.
constexpr double kBrushGrowth = 1.5;           // Factor of one `]` press.
constexpr double kFirstBrushFraction = 0.02;   // `]` from radius 0 gives 2% of the diagonal.
constexpr double kOcclusionSlack = 1e-3;       // × diagonal: how far before a vertex a box-select ray may stop.
constexpr double kClickPixels = 3.0;           // A press and release closer than this is a click, not a drag.
constexpr int kCircleSegments = 64;
constexpr size_t kLogLines = 8;
constexpr int kFramesAfterEvent = 3;          // ImGui needs a few frames to settle hover and focus after an event.
constexpr double kStatsSeconds = 1.0;          // --stats prints one line per this much wall time of work.
constexpr auto kClosePatience = std::chrono::milliseconds(500);  // Longest wait for the solver thread on close.

std::string lastGlfwError;

void onGlfwError(int code, const char* description) {
  lastGlfwError = description ? description : "unknown error";
  (void)code;
}

Eigen::Vector3d toEigen(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
glm::dvec3 toGlm(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// What a mouse button is doing between press and release.
enum class Gesture { None, Orbit, Pan, Drag, Box, Click };

class ViewerApp {
 public:
  explicit ViewerApp(const ViewerSession& session)
      : session_(session),
        state_(session.mesh.positions),
        options_(session.options),
        savePaths_{session.meshOutput.string(), session.sceneOutput.string()},
        positions_(session.mesh.positions),
        adjacency_(VertexAdjacency::fromTriangles(session.mesh.triangles, static_cast<int>(session.mesh.positions.rows()))) {
    diagonal_ = boundingBoxDiagonal(session.mesh.positions);
    if (!(diagonal_ > 0)) diagonal_ = 1;
    for (const auto& message : session.messages) log(message);
  }

  ~ViewerApp() {
    worker_.reset();
    renderer_.reset();
    if (imguiReady_) {
      ImGui_ImplOpenGL3_Shutdown();
      ImGui_ImplGlfw_Shutdown();
      ImGui::DestroyContext();
    }
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
  }

  int run() {
    openWindow();
    setUpGraphics();
    worker_ = std::make_unique<SolverWorker>(session_.mesh.positions, session_.mesh.triangles, options_);
    state_.load(session_.constraints);
    sentRevision_ = session_.constraints.empty() ? state_.revision() : 0;
    if (!session_.constraints.empty()) log("Loaded the scene's constraints; solving.");

    using Clock = std::chrono::steady_clock;
    const auto secondsSince = [](Clock::time_point t) {
      return std::chrono::duration<double>(Clock::now() - t).count();
    };
    auto lastFrame = Clock::now();
    auto lastDraw = lastFrame;
    bool solvingWhenDrawn = false;  // So the frame after the solver goes idle shows its final status.
    auto fpsWindowStart = lastFrame;
    int framesInWindow = 0;
    auto statsStart = lastFrame;
    int statsFrames = 0;
    std::uint64_t statsIterations = worker_->iterationsDone();
    while (!glfwWindowShouldClose(window_)) {
      // Idle: sleep until an event (or a slow heartbeat). Solving or interacting: wake every kFrameSeconds. Either
      // way events that arrive early do not make frames come faster than that, so drawing leaves the cores to the
      // solver.
      const bool solving = !worker_->idle();
      const bool wasInteracting = state_.revision() != sentRevision_ || gesture_ != Gesture::None;
      glfwWaitEventsTimeout(
          std::max(0.0, (solving || wasInteracting ? kFrameSeconds : kIdleWaitSeconds) - secondsSince(lastFrame)));
      for (double since = secondsSince(lastFrame); since < kFrameSeconds; since = secondsSince(lastFrame)) {
        glfwWaitEventsTimeout(kFrameSeconds - since);
      }
      lastFrame = Clock::now();
      // Draw only when something changed: an event, an edit, a new shape from the solver, or (while it works) a
      // slow heartbeat for the panel's progress. A frame of a big mesh costs hundreds of milliseconds in software
      // GL, and every frame drawn for nothing is taken from the solver's cores.
      const bool interacting = state_.revision() != sentRevision_ || gesture_ != Gesture::None;
      const bool newShape = worker_->publishedVersion() > positionsVersion_;
      const bool heartbeat = solving && secondsSince(lastDraw) >= kBusyRedrawSeconds;
      if (interacting || newShape || heartbeat || solving != solvingWhenDrawn || framesToDraw_ > 0) {
        if (framesToDraw_ > 0) --framesToDraw_;
        solvingWhenDrawn = solving;
        const auto start = Clock::now();
        frame();
        lastDraw = Clock::now();
        frameMs_ = 1000.0 * secondsSince(start);
        ++framesInWindow;
        ++statsFrames;
      }
      if (session_.printStats) {
        printStageChange();
        if (secondsSince(statsStart) >= kStatsSeconds) {
          const std::uint64_t iterations = worker_->iterationsDone();
          if (iterations != statsIterations || solving) {
            printRates(secondsSince(statsStart), statsFrames, iterations - statsIterations);
          }
          statsStart = Clock::now();
          statsFrames = 0;
          statsIterations = iterations;
        }
      }
      const double window = secondsSince(fpsWindowStart);
      if (window >= kFpsWindowSeconds) {
        // A window without frames keeps the previous figure: an idle viewer draws nothing, which is not 0 fps.
        if (framesInWindow > 0) fps_ = framesInWindow / window;
        framesInWindow = 0;
        fpsWindowStart = Clock::now();
      }
    }
    close();
    return exitCode_;
  }

 private:
  // The window goes at once. The solver thread stops after its current iteration; inside the weights or a
  // factorization, which cannot be interrupted, the process ends without waiting (every save has completed by now).
  void close() {
    glfwHideWindow(window_);
    glfwPollEvents();
    if (worker_->stop(kClosePatience)) return;
    report("closed while the solver was setting up (weights or factorization), which cannot be interrupted: "
           "exiting without waiting for it.");
    std::cout.flush();
    std::cerr.flush();
    std::quick_exit(exitCode_);
  }

  // --stats: one line per second of work, and one whenever the solver thread's stage changes.
  void printRates(double seconds, int frames, std::uint64_t iterations) const {
    std::ostringstream line;
    line << std::fixed << std::setprecision(1) << "arap view: stats: " << iterations / seconds
         << " iterations/s on the solver thread, " << frames / seconds << " frames/s drawn (last frame " << frameMs_
         << " ms)";
    std::cout << line.str() << std::endl;
  }

  void printStageChange() {
    const std::string stage = worker_->status().stage;
    if (stage == printedStage_) return;
    printedStage_ = stage;
    std::cout << "arap view: stats: solver " << stage << std::endl;
  }

  // ---- set-up ----

  void openWindow() {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) {
      throw ViewerError("The viewer cannot open a window: " + lastGlfwError +
                        ". Is a display available (DISPLAY set, an X server or Xvfb running)? "
                        "For batch work without a display use `arap deform`.");
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 4);
    const std::string title = "arap view: " + session_.input.filename().string();
    window_ = glfwCreateWindow(1280, 800, title.c_str(), nullptr, nullptr);
    if (!window_) {
      throw ViewerError("The viewer needs OpenGL 3.3 core, which this display does not provide (" + lastGlfwError +
                        "). Update the graphics driver, or try LIBGL_ALWAYS_SOFTWARE=1 for Mesa's software renderer.");
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    glfwSetWindowUserPointer(window_, this);
    // Our callbacks go in first; ImGui's backend chains to them after updating its own input state.
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
      static_cast<ViewerApp*>(glfwGetWindowUserPointer(w))->onKey(key, scancode, action, mods);
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
      static_cast<ViewerApp*>(glfwGetWindowUserPointer(w))->onMouseButton(button, action, mods);
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
      static_cast<ViewerApp*>(glfwGetWindowUserPointer(w))->onCursor(x, y);
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double dx, double dy) {
      static_cast<ViewerApp*>(glfwGetWindowUserPointer(w))->onScroll(dx, dy);
    });
    // Any other event only asks for a redraw (ImGui's backend chains to the ones it also handles).
    glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned) { redraw(w); });
    glfwSetCursorEnterCallback(window_, [](GLFWwindow* w, int) { redraw(w); });
    glfwSetWindowFocusCallback(window_, [](GLFWwindow* w, int) { redraw(w); });
    glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) { redraw(w); });
    glfwSetWindowSizeCallback(window_, [](GLFWwindow* w, int, int) { redraw(w); });
  }

  static void redraw(GLFWwindow* window) {
    static_cast<ViewerApp*>(glfwGetWindowUserPointer(window))->framesToDraw_ = kFramesAfterEvent;
  }

  void setUpGraphics() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // No imgui.ini littering the working directory.
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    imguiReady_ = true;
    if (session_.printStats) {
      const auto text = [](GLenum name) { return reinterpret_cast<const char*>(glGetString(name)); };
      std::cout << "arap view: stats: OpenGL " << text(GL_VERSION) << ", renderer " << text(GL_RENDERER) << std::endl;
    }

    updateViewport();
    const Eigen::RowVector3d lo = session_.mesh.positions.colwise().minCoeff();
    const Eigen::RowVector3d hi = session_.mesh.positions.colwise().maxCoeff();
    boxLo_ = glm::dvec3(lo.x(), lo.y(), lo.z());
    boxHi_ = glm::dvec3(hi.x(), hi.y(), hi.z());
    camera_.resetOrientation();
    camera_.frame(boxLo_, boxHi_);

    picker_ = std::make_unique<pick::Picker>(session_.mesh.positions, session_.mesh.triangles);
    try {
      SurfaceAppearance appearance = SurfaceAppearance::of(session_.mesh);
      view_.shading = appearance.defaultShading();
      canColor_ = appearance.hasColors;
      renderer_ = std::make_unique<MeshRenderer>(session_.mesh.triangles, static_cast<int>(session_.mesh.positions.rows()),
                                                 std::move(appearance));
      renderer_->updatePositions(positions_);
      for (const std::string& problem : renderer_->textureProblems()) log(problem);
      if (view_.shading == SurfaceShading::Texture && !renderer_->hasTexture()) {
        view_.shading = canColor_ ? SurfaceShading::Colors : SurfaceShading::Plain;
      }
    } catch (const std::exception& error) {
      // The window stays open to show why nothing is drawn; closing it exits non-zero.
      fatal_ = std::string("The viewer cannot draw the mesh. ") + error.what();
      std::cerr << "arap view: " << fatal_ << "\n";
      exitCode_ = 4;
    }
  }

  // The 3-D view fills the window right of the side panel; camera pixels are relative to its top-left corner.
  void updateViewport() {
    int width = 1, height = 1;
    glfwGetWindowSize(window_, &width, &height);
    camera_.setViewport(width - static_cast<int>(kSidePanelWidth), height);
  }

  static glm::dvec2 toViewPixel(double x, double y) { return {x - kSidePanelWidth, y}; }

  glm::dvec2 cursorInView() const {
    double x = 0, y = 0;
    glfwGetCursorPos(window_, &x, &y);
    return toViewPixel(x, y);
  }

  // ---- messages ----

  void log(const std::string& line) {
    log_.push_back(line);
    while (log_.size() > kLogLines) log_.pop_front();
  }

  void report(const std::string& line) {
    std::cout << "arap view: " << line << std::endl;
    log(line);
  }

  void reportError(const std::string& line) {
    std::cerr << "arap view: " << line << std::endl;
    error_ = line;
    log(line);
  }

  // ---- picking ----

  std::optional<pick::RayHit> pickAt(const glm::dvec2& pixel) const {
    const Ray ray = camera_.rayThroughPixel(pixel);
    return picker_->intersect(toEigen(ray.origin), toEigen(ray.direction));
  }

  std::vector<int> brushAt(const pick::RayHit& hit) const {
    return brushSelect(positions_, adjacency_, hit.nearestVertex, hit.point, view_.brushRadius);
  }

  void applySelection(const std::vector<int>& vertices, bool remove) {
    if (vertices.empty()) return;
    if (remove) {
      state_.removeVertices(vertices);
    } else if (state_.mode() == Mode::Pin) {
      state_.addStable(vertices, positions_);  // Held where it is on screen, not at its rest position.
    } else if (state_.mode() == Mode::Grab) {
      state_.addHandles(vertices);
    }
  }

  ScreenFrame screenFrame() const {
    return {toEigen(camera_.right()), toEigen(camera_.up()), toEigen(-camera_.forward())};
  }

  // ---- input ----

  // The viewer's name of a GLFW key (layout-independent where GLFW's codes are), or nothing for an unbound key.
  static std::optional<Key> keyOf(int key, bool shift) {
    switch (key) {
      case GLFW_KEY_0: return Key::Digit0;
      case GLFW_KEY_1: return Key::Digit1;
      case GLFW_KEY_2: return Key::Digit2;
      case GLFW_KEY_W: return Key::W;
      case GLFW_KEY_A: return Key::A;
      case GLFW_KEY_S: return Key::S;
      case GLFW_KEY_D: return Key::D;
      case GLFW_KEY_Q: return Key::Q;
      case GLFW_KEY_E: return Key::E;
      case GLFW_KEY_G: return Key::G;
      case GLFW_KEY_TAB: return Key::Tab;
      case GLFW_KEY_LEFT_BRACKET: return Key::LeftBracket;
      case GLFW_KEY_RIGHT_BRACKET: return Key::RightBracket;
      case GLFW_KEY_KP_ADD: return Key::Plus;
      case GLFW_KEY_EQUAL: return shift ? std::optional<Key>(Key::Plus) : std::nullopt;  // '+' is Shift+'=' (US).
      case GLFW_KEY_MINUS:
      case GLFW_KEY_KP_SUBTRACT: return Key::Minus;
      case GLFW_KEY_Z: return Key::Z;
      case GLFW_KEY_Y: return Key::Y;
      case GLFW_KEY_R: return Key::R;
      case GLFW_KEY_C: return Key::C;
      case GLFW_KEY_P: return Key::P;
      case GLFW_KEY_X: return Key::X;
      case GLFW_KEY_F: return Key::F;
      case GLFW_KEY_H: return Key::H;
      case GLFW_KEY_F1: return Key::F1;
      case GLFW_KEY_F5: return Key::F5;
      case GLFW_KEY_ESCAPE: return Key::Escape;
      default: return std::nullopt;
    }
  }

  // Keys are looked up in the one table of bindings (key_bindings.cpp), which the help window shows.
  void onKey(int key, int /*scancode*/, int action, int mods) {
    framesToDraw_ = kFramesAfterEvent;
    if (action == GLFW_RELEASE) return;
    if (imguiReady_ && ImGui::GetIO().WantCaptureKeyboard) return;
    const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0;
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    const std::optional<Key> named = keyOf(key, shift);
    if (!named) return;
    const std::optional<Command> command = commandFor(*named, ctrl, shift, action == GLFW_REPEAT);
    if (command) carryOut(*command, shift);
  }

  void step(StepKey key, bool large) {
    if (!state_.applyStep(key, screenFrame(), large)) log("No handle group to move: grab vertices first (2).");
  }

  void scaleTranslationStep(double factor) {
    state_.setTranslationStep(state_.translationStep() * factor);
    log("Move step: " + std::to_string(state_.translationStep()));
  }

  // What each command of the key table does; `shift` makes a step or a turn large.
  void carryOut(Command command, bool shift) {
    switch (command) {
      case Command::PinMode: state_.setMode(Mode::Pin); break;
      case Command::GrabMode: state_.setMode(Mode::Grab); break;
      case Command::CameraMode: state_.setMode(Mode::Camera); break;
      case Command::StepUp: step(StepKey::Up, shift); break;
      case Command::StepLeft: step(StepKey::Left, shift); break;
      case Command::StepDown: step(StepKey::Down, shift); break;
      case Command::StepRight: step(StepKey::Right, shift); break;
      case Command::RotateCcw: step(StepKey::RotateCcw, shift); break;
      case Command::RotateCw: step(StepKey::RotateCw, shift); break;
      case Command::GrowBrush:
        view_.brushRadius = view_.brushRadius > 0 ? view_.brushRadius * kBrushGrowth : kFirstBrushFraction * diagonal_;
        break;
      case Command::ShrinkBrush:
        view_.brushRadius /= kBrushGrowth;
        if (view_.brushRadius < 0.5 * kFirstBrushFraction * diagonal_) view_.brushRadius = 0;
        break;
      case Command::NewGroup: state_.newGroup(); break;
      case Command::NextGroup: state_.nextGroup(); break;
      case Command::DoubleStep: scaleTranslationStep(2.0); break;
      case Command::HalveStep: scaleTranslationStep(0.5); break;
      case Command::Undo: state_.undo(); break;
      case Command::Redo: state_.redo(); break;
      case Command::Reset: resetShape(); break;
      case Command::Clear: state_.clear(); break;
      case Command::SaveMesh: saveMesh(); break;
      case Command::SaveScene: saveScene(); break;
      case Command::Screenshot: screenshotRequested_ = true; break;
      case Command::ToggleWireframe: view_.wireframe = !view_.wireframe; break;
      case Command::Frame: camera_.frame(currentBoxLo(), currentBoxHi()); break;
      case Command::ReloadShaders: reloadShaders(); break;
      case Command::ToggleHelp: view_.showHelp = !view_.showHelp; break;
      case Command::Mouse: break;
    }
  }

  void onMouseButton(int button, int action, int mods) {
    framesToDraw_ = kFramesAfterEvent;
    // The position of the latest motion event, not the pointer's position now: when frames are slow, events arrive
    // in batches and the pointer may already be elsewhere.
    const glm::dvec2 cursor = cursorKnown_ ? lastCursor_ : cursorInView();
    if (action == GLFW_RELEASE) {
      if (button == gestureButton_) finishGesture(cursor);
      return;
    }
    if (gesture_ != Gesture::None) return;
    if (imguiReady_ && ImGui::GetIO().WantCaptureMouse) return;
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0;
    pressCursor_ = lastCursor_ = cursor;
    cursorKnown_ = true;
    gestureButton_ = button;
    removing_ = ctrl;
    if (button == GLFW_MOUSE_BUTTON_MIDDLE || (button == GLFW_MOUSE_BUTTON_RIGHT && shift)) {
      gesture_ = Gesture::Pan;
    } else if (button == GLFW_MOUSE_BUTTON_RIGHT) {
      gesture_ = Gesture::Orbit;
    } else if (button == GLFW_MOUSE_BUTTON_LEFT) {
      if (state_.mode() == Mode::Camera) {
        gesture_ = Gesture::Orbit;
      } else if (shift) {
        gesture_ = Gesture::Box;
      } else if (const auto hit = pickAt(cursor)) {
        const int group = state_.mode() == Mode::Grab && !ctrl ? state_.groupOf(hit->nearestVertex) : -1;
        if (group >= 0) {
          state_.beginDrag(group);
          drag_.emplace(camera_, toGlm(hit->point));
          gesture_ = Gesture::Drag;
        } else {
          applySelection(brushAt(*hit), ctrl);
          gesture_ = Gesture::Click;
        }
      } else {
        gesture_ = Gesture::Orbit;  // Left-drag on empty space orbits in every mode.
      }
    }
  }

  void finishGesture(const glm::dvec2& cursor) {
    if (gesture_ == Gesture::Drag) {
      state_.endDrag();
      drag_.reset();
    }
    if (gesture_ == Gesture::Box) {
      const PixelBox box{pressCursor_, cursor};
      if (glm::length(cursor - pressCursor_) >= kClickPixels) {
        const glm::dvec3 eye = camera_.eye();
        const double slack = kOcclusionSlack * diagonal_;
        const auto visible = [&](int v) {
          return !picker_->occluded(toEigen(eye), positions_.row(v).transpose(), slack);
        };
        applySelection(boxSelect(positions_, camera_, box, visible), removing_);
      }
    }
    gesture_ = Gesture::None;
  }

  void onCursor(double x, double y) {
    framesToDraw_ = kFramesAfterEvent;
    const glm::dvec2 cursor = toViewPixel(x, y);
    const glm::dvec2 delta = cursorKnown_ ? cursor - lastCursor_ : glm::dvec2(0.0);
    lastCursor_ = cursor;
    cursorKnown_ = true;
    switch (gesture_) {
      case Gesture::Orbit: camera_.orbit(delta.x, delta.y); break;
      case Gesture::Pan: camera_.pan(delta.x, delta.y); break;
      case Gesture::Drag: state_.translateCurrentGroup(drag_->moveTo(camera_, cursor)); break;
      default: break;
    }
  }

  void onScroll(double /*dx*/, double dy) {
    framesToDraw_ = kFramesAfterEvent;
    if (imguiReady_ && ImGui::GetIO().WantCaptureMouse) return;
    camera_.zoomTowards(cursorKnown_ ? lastCursor_ : cursorInView(), dy);
  }

  // ---- actions ----

  glm::dvec3 currentBoxLo() const {
    const Eigen::RowVector3d lo = positions_.colwise().minCoeff();
    return {lo.x(), lo.y(), lo.z()};
  }
  glm::dvec3 currentBoxHi() const {
    const Eigen::RowVector3d hi = positions_.colwise().maxCoeff();
    return {hi.x(), hi.y(), hi.z()};
  }

  // Every motion back to the identity and every pin back to rest, selections kept (one undo step). The solve starts
  // from the rest pose, which these constraints hold exactly, instead of unwinding the deformation iteratively.
  // With the constraints already at rest the solve is still restarted from rest: a shape warm-started back from a
  // deformation (e.g. after undoing every move) stops at the tolerance, a little away from the rest pose.
  void resetShape() {
    const bool changed = state_.resetPose();
    worker_->submit(state_.constraints(), /*fromRest=*/true);
    sentRevision_ = state_.revision();
    log(changed ? "Reset the shape to the rest pose (Ctrl+Z undoes it)." : "Re-solved from the rest pose.");
  }

  // A failed save changes nothing on disk or on screen; the panel's "Save to" fields let the user try elsewhere.
  static constexpr const char* kKeptAfterFailedSave =
      " Your work is kept: type another path under \"Save to\" and press Enter.";

  void saveMesh() {
    try {
      const std::filesystem::path path = requireSavePath(savePaths_.mesh, "mesh");
      refuseToOverwriteInput(path, session_.input, session_.overwriteInput);
      MeshDocument deformed = session_.mesh;
      const auto rotations = deformed.storesNormals() ? fitVertexRotations(session_.mesh.positions,
                                                                           session_.mesh.triangles, positions_,
                                                                           options_)
                                                      : std::vector<Eigen::Matrix3d>();
      applyDeformation(deformed, positions_, rotations);
      const std::vector<std::string> dropped = writeMesh(path, deformed);
      error_.clear();
      report("saved the deformed mesh to " + path.string());
      for (const std::string& line : dropped) log(line);
    } catch (const std::exception& error) {
      reportError(std::string("The mesh was not saved: ") + error.what() + kKeptAfterFailedSave);
      savePaths_.focusMesh = true;
    }
  }

  static std::filesystem::path requireSavePath(const std::string& path, const std::string& what) {
    if (path.empty()) throw OutputError("There is no " + what + " file to save to: type one under \"Save to\".");
    return path;
  }

  void saveScene() {
    try {
      Scene scene;
      scene.mesh = std::filesystem::absolute(session_.input);
      scene.constraints = state_.constraints();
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

  void reloadShaders() {
    if (!renderer_) return;
    try {
      renderer_->reloadShaders();
      error_.clear();
      log("Reloaded the shaders.");
    } catch (const std::exception& error) {
      reportError(std::string("Kept the previous shaders: ") + error.what());
    }
  }

  // ---- per frame ----

  void syncWithSolver() {
    if (state_.revision() != sentRevision_) {
      worker_->submit(state_.constraints());
      sentRevision_ = state_.revision();
    }
    if (worker_->takePositions(positions_, positionsVersion_)) {
      if (renderer_) renderer_->updatePositions(positions_);
      picker_->refit(positions_);  // Picking follows the deformed surface.
    }
    if (renderer_ && markersRevision_ != state_.revision()) {
      MarkerSets markers;
      markers.stable = state_.stable();
      for (int g = 0; g < static_cast<int>(state_.groups().size()); ++g) {
        auto& list = g == state_.currentGroup() ? markers.currentHandles : markers.handles;
        const auto& vertices = state_.groups()[g].vertices;
        list.insert(list.end(), vertices.begin(), vertices.end());
      }
      renderer_->updateMarkers(markers);
      markersRevision_ = state_.revision();
    }
  }

  void drawBrushCircle(const glm::mat4& clipFromWorld) {
    if (state_.mode() == Mode::Camera || gesture_ != Gesture::None) return;
    if (imguiReady_ && ImGui::GetIO().WantCaptureMouse) return;
    const auto hit = pickAt(lastCursor_);
    if (!hit) return;
    const glm::dvec3 center = toGlm(hit->point);
    const double radius = view_.brushRadius > 0 ? view_.brushRadius : 6.0 * camera_.worldPerPixelAt(center);
    std::vector<glm::vec3> circle;
    for (int i = 0; i < kCircleSegments; ++i) {
      const double angle = 2.0 * M_PI * i / kCircleSegments;
      circle.emplace_back(center + radius * (std::cos(angle) * camera_.right() + std::sin(angle) * camera_.up()));
    }
    const glm::vec4 color =
        state_.mode() == Mode::Pin ? glm::vec4(1.f, 0.3f, 0.25f, 1.f) : glm::vec4(1.f, 0.9f, 0.2f, 1.f);
    renderer_->drawOverlay(circle, GL_LINE_LOOP, clipFromWorld, color);
  }

  void drawSelectionBox() {
    if (gesture_ != Gesture::Box) return;
    const glm::mat4 pixels = glm::ortho(0.f, static_cast<float>(camera_.width()), static_cast<float>(camera_.height()),
                                        0.f, -1.f, 1.f);
    const glm::vec3 a(pressCursor_, 0.0);
    const glm::vec3 b(lastCursor_, 0.0);
    const std::vector<glm::vec3> box = {a, {b.x, a.y, 0.f}, b, {a.x, b.y, 0.f}};
    renderer_->drawOverlay(box, GL_LINE_LOOP, pixels,
                           removing_ ? glm::vec4(1.f, 0.4f, 0.4f, 1.f) : glm::vec4(0.9f, 0.9f, 1.f, 1.f));
  }

  void frame() {
    updateViewport();
    if (!fatal_.empty()) {
      drawFatal();
      return;
    }
    syncWithSolver();

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    PanelStats stats;
    stats.vertices = static_cast<int>(session_.mesh.positions.rows());
    stats.faces = static_cast<int>(session_.mesh.triangles.rows());
    stats.canTexture = renderer_ && renderer_->hasTexture();
    stats.canColor = canColor_;
    stats.diagonal = diagonal_;
    stats.fps = fps_;
    stats.frameMs = frameMs_;
    stats.solver = worker_->status();
    stats.log.assign(log_.begin(), log_.end());
    stats.error = error_;
    const PanelActions actions = drawSidePanel(state_, options_, view_, savePaths_, stats);
    drawHelpWindow(view_);
    ImGui::Render();

    if (actions.undo) state_.undo();
    if (actions.redo) state_.redo();
    if (actions.reset) resetShape();
    if (actions.clear) state_.clear();
    if (actions.frame) camera_.frame(currentBoxLo(), currentBoxHi());
    if (actions.saveMesh) saveMesh();
    if (actions.saveScene) saveScene();
    if (actions.screenshot) screenshotRequested_ = true;
    if (actions.optionsChanged) worker_->setOptions(options_);

    int width = 1, height = 1;
    glfwGetFramebufferSize(window_, &width, &height);
    int windowWidth = 1, windowHeight = 1;
    glfwGetWindowSize(window_, &windowWidth, &windowHeight);
    const int panelPixels = static_cast<int>(kSidePanelWidth * width / std::max(windowWidth, 1));
    glViewport(0, 0, width, height);
    glClearColor(0.16f, 0.17f, 0.20f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glViewport(panelPixels, 0, std::max(width - panelPixels, 1), height);
    renderer_->draw(camera_, view_.wireframe, view_.markerSize, view_.shading);
    drawBrushCircle(glm::mat4(camera_.projectionMatrix() * camera_.viewMatrix()));
    drawSelectionBox();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    if (screenshotRequested_) {
      screenshotRequested_ = false;
      try {
        const std::filesystem::path path =
            std::filesystem::absolute(nextScreenshotPath(std::filesystem::current_path()));
        writeScreenshot(path, width, height);
        report("wrote screenshot " + path.string());
      } catch (const std::exception& error) {
        reportError(error.what());
      }
    }
    glfwSwapBuffers(window_);
  }

  void drawFatal() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(40, 40));
    ImGui::SetNextWindowSize(ImVec2(700, 0));
    ImGui::Begin("arap view cannot continue", nullptr, ImGuiWindowFlags_NoCollapse);
    ImGui::TextWrapped("%s", fatal_.c_str());
    ImGui::TextWrapped("Close the window to exit.");
    ImGui::End();
    ImGui::Render();
    int width = 1, height = 1;
    glfwGetFramebufferSize(window_, &width, &height);
    glViewport(0, 0, width, height);
    glClearColor(0.25f, 0.08f, 0.08f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glfwSwapBuffers(window_);
  }

  const ViewerSession& session_;
  InteractionState state_;
  SolverOptions options_;
  SavePaths savePaths_;
  Positions positions_;  // The shape on screen (#V by 3), as last published by the solver thread.
  std::uint64_t positionsVersion_ = 1;
  VertexAdjacency adjacency_;
  double diagonal_ = 1;
  glm::dvec3 boxLo_{0.0}, boxHi_{1.0};

  GLFWwindow* window_ = nullptr;
  bool imguiReady_ = false;
  Camera camera_;
  std::unique_ptr<pick::Picker> picker_;
  std::unique_ptr<MeshRenderer> renderer_;
  bool canColor_ = false;  // The file has colours to show (SurfaceAppearance::hasColors).
  std::unique_ptr<SolverWorker> worker_;
  ViewSettings view_;

  std::uint64_t sentRevision_ = 0;
  std::uint64_t markersRevision_ = ~std::uint64_t{0};
  Gesture gesture_ = Gesture::None;
  int gestureButton_ = -1;
  bool removing_ = false;
  glm::dvec2 pressCursor_{0.0}, lastCursor_{0.0};
  bool cursorKnown_ = false;
  std::optional<HandleDrag> drag_;
  bool screenshotRequested_ = false;
  double fps_ = 0;
  double frameMs_ = 0;  // Wall time of the latest frame drawn.
  int framesToDraw_ = kFramesAfterEvent;
  std::deque<std::string> log_;
  std::string printedStage_;  // --stats: the solver stage printed last.
  std::string error_;
  std::string fatal_;
  int exitCode_ = 0;
};

}  // namespace

int runViewer(const ViewerSession& session) {
  ViewerApp app(session);
  return app.run();
}

}  // namespace arap::viewer
