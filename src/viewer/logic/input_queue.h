#pragma once
/// The window's input events in arrival order, handed out in batches the panel can take one frame each without
/// losing or reordering any: Dear ImGui 1.86 keeps keys and mouse buttons as up/down state, so a key pressed and
/// released between two frames, or a character typed after a Backspace in the same frame, would be lost or
/// reordered. GL-free so it is unit-tested.

#include <deque>
#include <vector>

namespace arap::viewer {

/// One input event as GLFW reported it.
struct InputEvent {
  enum class Kind {
    Key,          ///< `code` is the GLFW key, with `scancode`, `action` (press, release, repeat) and `mods`.
    Char,         ///< `codepoint` is a Unicode character typed.
    MouseButton,  ///< `code` is the GLFW button, with `action` and `mods`.
    Cursor,       ///< The pointer moved to (x, y), window coordinates.
    Scroll,       ///< Scrolled by (x, y) steps.
  };
  Kind kind = Kind::Cursor;
  int code = 0;
  int scancode = 0;
  int action = 0;
  int mods = 0;
  unsigned codepoint = 0;
  double x = 0;
  double y = 0;

  /// A key or a mouse button changing state: each needs a frame of its own.
  bool changesState() const { return kind == Kind::Key || kind == Kind::MouseButton; }
};

/// A first-in first-out queue of input events with a batching rule for frames.
class InputQueue {
 public:
  void push(const InputEvent& event) { events_.push_back(event); }
  bool empty() const { return events_.empty(); }
  std::size_t size() const { return events_.size(); }

  /// Removes and returns the next batch: either the run of characters, pointer motion and scrolling up to the next
  /// key or button event, or that key or button event alone. Taking one batch per frame, each key and button
  /// change gets a frame after everything typed before it, and the pointer is where it was when a button changed.
  /// Empty when the queue is. Cost: O(batch).
  std::vector<InputEvent> takeBatch();

 private:
  std::deque<InputEvent> events_;
};

}  // namespace arap::viewer
