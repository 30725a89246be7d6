// The viewer's one dispatch: every command of the key table has exactly one action, however it is asked for.

#include "viewer_commands.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "key_bindings.h"

namespace arap::viewer {
namespace {

TEST(ViewerCommands, EveryCommandOfTheKeyTableHasOneAction) {
  const std::vector<Command> withActions = commandsWithActions();
  for (const KeyBinding& binding : keyBindings()) {
    const auto actions = std::count(withActions.begin(), withActions.end(), binding.command);
    if (binding.command == Command::Mouse) {
      EXPECT_EQ(actions, 0) << "a mouse gesture is the mouse callbacks' (" << binding.description << ")";
    } else {
      EXPECT_EQ(actions, 1) << "command " << static_cast<int>(binding.command) << " (" << binding.keys << " "
                            << binding.description << ")";
    }
  }
  for (const Command command : withActions) {
    const auto inTable = std::count_if(keyBindings().begin(), keyBindings().end(),
                                       [&](const KeyBinding& binding) { return binding.command == command; });
    EXPECT_GE(inTable, 1) << "command " << static_cast<int>(command) << " has an action but no line in the key table";
  }
}

}  // namespace
}  // namespace arap::viewer
