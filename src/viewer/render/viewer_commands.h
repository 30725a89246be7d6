#pragma once
// The viewer's one dispatch seen from outside the window: which commands its action table covers. GL-free, so a
// unit test checks it against the key table without a display.

#include <vector>

#include "key_bindings.h"

namespace arap::viewer {

/// The command of each row of the viewer's action table (render/viewer_commands.cpp), in its order: a command listed
/// twice has two actions, one not listed has none. Needs no window.
std::vector<Command> commandsWithActions();

}  // namespace arap::viewer
