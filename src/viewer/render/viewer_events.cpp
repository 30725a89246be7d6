// The input queue: the GLFW callbacks queue every key, character, button, motion and scroll event; here they are
// handed, batch by batch, to the viewer's handlers and to the panel, with a panel-only frame after each batch.

#include "viewer_app_parts.h"

// GLFW after epoxy (viewer_app_parts.h), which provides the GL declarations.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>

namespace arap::viewer {

namespace {
constexpr float kMinPanelDeltaSeconds = 1e-4f;  // ImGui needs time to pass between two frames.
}  // namespace

void ViewerApp::processInput() {
  while (!input_.empty()) {
    for (const InputEvent& event : input_.takeBatch()) {
      handToViewer(event);  // The handlers leave alone what the panel captured in the frame before.
      if (imguiReady_) feedPanel(event);
    }
    if (imguiReady_ && fatal_.empty()) panelOnlyFrame();
  }
  if (dropped_) {
    const std::filesystem::path mesh = std::move(*dropped_);
    dropped_.reset();
    requestOpen(mesh);
  }
}

void ViewerApp::handToViewer(const InputEvent& event) {
  switch (event.kind) {
    case InputEvent::Kind::Key:
      onKey(event.code, event.scancode, event.action, event.mods);
      break;
    case InputEvent::Kind::MouseButton:
      onMouseButton(event.code, event.action, event.mods);
      break;
    case InputEvent::Kind::Cursor:
      onCursor(event.x, event.y);
      break;
    case InputEvent::Kind::Scroll:
      onScroll(event.x, event.y);
      break;
    case InputEvent::Kind::Char:
      break;  // Text goes to the panel's fields only.
  }
}

void ViewerApp::feedPanel(const InputEvent& event) {
  switch (event.kind) {
    case InputEvent::Kind::Key:
      ImGui_ImplGlfw_KeyCallback(window_, event.code, event.scancode, event.action, event.mods);
      break;
    case InputEvent::Kind::Char:
      ImGui_ImplGlfw_CharCallback(window_, event.codepoint);
      break;
    case InputEvent::Kind::Scroll:
      ImGui_ImplGlfw_ScrollCallback(window_, event.x, event.y);
      break;
    case InputEvent::Kind::Cursor:
      panelCursor_ = {event.x, event.y};
      panelCursorKnown_ = true;
      break;
    case InputEvent::Kind::MouseButton:
      if (event.code >= 0 && event.code < static_cast<int>(panelButtons_.size())) {
        panelButtons_[static_cast<size_t>(event.code)] = event.action != GLFW_RELEASE;
      }
      break;
  }
}

void ViewerApp::beginPanelFrame() {
  ImGui_ImplOpenGL3_NewFrame();  // Builds the font texture the first time.
  ImGui_ImplGlfw_NewFrame();
  ImGuiIO& io = ImGui::GetIO();
  io.DeltaTime = std::max(io.DeltaTime, kMinPanelDeltaSeconds);
  // The backend polled the live pointer and buttons; the panel sees them as far as the queue has been handed on.
  if (panelCursorKnown_ && io.MousePos.x > -FLT_MAX) {
    io.MousePos = ImVec2(static_cast<float>(panelCursor_.x), static_cast<float>(panelCursor_.y));
  }
  for (size_t b = 0; b < panelButtons_.size(); ++b) io.MouseDown[b] = panelButtons_[b];
  ImGui::NewFrame();
}

void ViewerApp::panelOnlyFrame() {
  beginPanelFrame();
  const PanelRequests requests = drawPanels();
  ImGui::EndFrame();
  carryOutPanel(requests);
}

}  // namespace arap::viewer
