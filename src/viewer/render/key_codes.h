#pragma once
// The window's key codes as the key table (../logic/key_bindings.h) names them.

#include <optional>

#include "key_bindings.h"

namespace arap::viewer {

/// The Key of GLFW's key code `key` (GLFW_KEY_*: layout-independent where GLFW's codes are) pressed with `shift`
/// down or up, or nothing for a key the table does not bind. Needs no window.
std::optional<Key> keyOfGlfwKey(int key, bool shift);

}  // namespace arap::viewer
