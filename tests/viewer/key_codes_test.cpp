// The window's key codes reach every key the table binds.

#include "key_codes.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "key_bindings.h"

namespace arap::viewer {
namespace {

TEST(KeyOfGlfwKey, ProducesEveryKeyTheTableBindsWithAShiftItAccepts) {
  // Every GLFW key code, Shift up and down: what the window can hand the table.
  std::set<std::pair<Key, bool>> produced;  // The key and whether Shift was down.
  for (int code = GLFW_KEY_SPACE; code <= GLFW_KEY_LAST; ++code) {
    for (const bool shift : {false, true}) {
      if (const std::optional<Key> key = keyOfGlfwKey(code, shift)) produced.insert({*key, shift});
    }
  }
  for (const KeyBinding& binding : keyBindings()) {
    for (const Chord& chord : binding.chords) {
      const bool up = produced.count({chord.key, false}) > 0, down = produced.count({chord.key, true}) > 0;
      const bool reachable = chord.shift == ShiftUse::Up ? up : chord.shift == ShiftUse::Down ? down : up || down;
      EXPECT_TRUE(reachable) << "no key code gives key " << static_cast<int>(chord.key) << " of \""
                             << binding.description << "\"";
    }
  }
}

TEST(KeyOfGlfwKey, LeavesKeysTheTableDoesNotBindUnnamed) {
  EXPECT_FALSE(keyOfGlfwKey(GLFW_KEY_UNKNOWN, false).has_value());
  EXPECT_FALSE(keyOfGlfwKey(GLFW_KEY_F12, false).has_value());
  EXPECT_FALSE(keyOfGlfwKey(GLFW_KEY_EQUAL, false).has_value());  // '=' is not '+' without Shift.
  EXPECT_EQ(keyOfGlfwKey(GLFW_KEY_EQUAL, true), Key::Plus);
}

}  // namespace
}  // namespace arap::viewer
