// The input queue's batches: nothing lost, nothing reordered, one state change per batch.

#include "input_queue.h"

#include <gtest/gtest.h>

#include <string>

namespace arap::viewer {
namespace {

InputEvent key(int code, int action) {
  InputEvent e;
  e.kind = InputEvent::Kind::Key;
  e.code = code;
  e.action = action;
  return e;
}
InputEvent character(char c) {
  InputEvent e;
  e.kind = InputEvent::Kind::Char;
  e.codepoint = static_cast<unsigned>(c);
  return e;
}
InputEvent cursor(double x, double y) {
  InputEvent e;
  e.kind = InputEvent::Kind::Cursor;
  e.x = x;
  e.y = y;
  return e;
}
InputEvent button(int action) {
  InputEvent e;
  e.kind = InputEvent::Kind::MouseButton;
  e.action = action;
  return e;
}

// One letter per event: K/k key press/release, a character as itself, C a cursor move, B/b button press/release.
std::string describe(const std::vector<InputEvent>& batch) {
  std::string text;
  for (const InputEvent& e : batch) {
    switch (e.kind) {
      case InputEvent::Kind::Key:
        text += e.action == 0 ? 'k' : 'K';
        break;
      case InputEvent::Kind::Char:
        text += static_cast<char>(e.codepoint);
        break;
      case InputEvent::Kind::Cursor:
        text += 'C';
        break;
      case InputEvent::Kind::MouseButton:
        text += e.action == 0 ? 'b' : 'B';
        break;
      case InputEvent::Kind::Scroll:
        text += 'S';
        break;
    }
  }
  return text;
}

std::vector<std::string> drain(InputQueue& queue) {
  std::vector<std::string> batches;
  while (!queue.empty()) batches.push_back(describe(queue.takeBatch()));
  return batches;
}

TEST(InputQueue, TypingWithABackspaceKeepsEveryEventInOrderOneStateChangePerBatch) {
  // "ab", Backspace, "c", as GLFW sends it: a key press, its character, its release, for each letter.
  InputQueue queue;
  for (const char c : std::string("ab")) {
    queue.push(key(c, 1));
    queue.push(character(c));
    queue.push(key(c, 0));
  }
  queue.push(key(259, 1));  // Backspace: no character.
  queue.push(key(259, 0));
  queue.push(key('c', 1));
  queue.push(character('c'));
  queue.push(key('c', 0));
  EXPECT_EQ(drain(queue), (std::vector<std::string>{"K", "a", "k", "K", "b", "k", "K", "k", "K", "c", "k"}));
  EXPECT_TRUE(queue.takeBatch().empty());
}

TEST(InputQueue, AClickIsTakenWhereThePointerWasAndMotionRunsTogether) {
  InputQueue queue;
  queue.push(cursor(1, 1));
  queue.push(cursor(2, 2));
  queue.push(button(1));
  queue.push(button(0));
  queue.push(cursor(3, 3));
  queue.push(character('x'));
  ASSERT_EQ(queue.size(), 6u);
  const auto first = queue.takeBatch();
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first.back().x, 2);  // The pointer reaches the button before it is pressed.
  EXPECT_EQ(drain(queue), (std::vector<std::string>{"B", "b", "Cx"}));
}

}  // namespace
}  // namespace arap::viewer
