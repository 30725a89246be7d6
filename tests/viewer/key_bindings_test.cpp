// One table of bindings: each key does one thing, each command has a key, and docs/viewer.md lists the table.

#include "key_bindings.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace arap::viewer {
namespace {

TEST(KeyBindings, EachChordTriggersOneCommandAndEachCommandHasAKey) {
  std::set<std::tuple<Key, bool, ShiftUse>> seen;
  std::set<Command> bound;
  for (const KeyBinding& binding : keyBindings()) {
    for (const Chord& chord : binding.chords) {
      EXPECT_TRUE(seen.insert({chord.key, chord.ctrl, chord.shift}).second)
          << "a chord is bound twice (" << binding.description << ")";
      bound.insert(binding.command);
    }
  }
  for (int c = 0; c < static_cast<int>(Command::Mouse); ++c) {
    EXPECT_EQ(bound.count(static_cast<Command>(c)), 1u) << "command " << c << " has no key";
  }
}

TEST(KeyBindings, ModifiersAndRepeatsSelectTheCommand) {
  EXPECT_EQ(commandFor(Key::S, false, false, false), Command::StepDown);
  EXPECT_EQ(commandFor(Key::S, true, false, false), Command::SaveMesh);
  EXPECT_EQ(commandFor(Key::S, true, true, false), Command::SaveScene);
  EXPECT_EQ(commandFor(Key::S, true, false, true), std::nullopt) << "a held Ctrl+S saves once";
  EXPECT_EQ(commandFor(Key::Z, true, false, true), Command::Undo) << "undo repeats while held";
  EXPECT_EQ(commandFor(Key::Z, true, true, false), Command::Redo);
  EXPECT_EQ(commandFor(Key::Q, false, true, true), Command::RotateCcw) << "Shift makes the turn large";
  EXPECT_EQ(commandFor(Key::R, false, false, true), std::nullopt) << "reset acts once per press";
  EXPECT_EQ(commandFor(Key::W, true, false, false), std::nullopt);
}

/// The rows of docs/viewer.md's key table (ARAP_README_PATH): the cells of each line between "Keys and mouse" and
/// the next blank line.
std::vector<std::pair<std::string, std::string>> readmeKeyRows() {
  std::ifstream readme(ARAP_README_PATH);
  std::vector<std::pair<std::string, std::string>> rows;
  bool inTable = false;
  const auto clean = [](std::string cell) {
    std::string out;
    for (const char c : cell) {
      if (c != '`') out += c;
    }
    const auto first = out.find_first_not_of(' '), last = out.find_last_not_of(' ');
    return first == std::string::npos ? std::string() : out.substr(first, last - first + 1);
  };
  for (std::string line; std::getline(readme, line);) {
    if (line.rfind("Keys and mouse", 0) == 0) inTable = true;
    if (!inTable || line.rfind("| ", 0) != 0) {
      if (inTable && !rows.empty() && line.empty()) break;
      continue;
    }
    const auto middle = line.find(" | ", 2);
    const std::string keys = clean(line.substr(2, middle - 2));
    const std::string action = clean(line.substr(middle + 3, line.size() - middle - 5));
    if (keys == "key or mouse" || keys.find("---") != std::string::npos) continue;
    rows.emplace_back(keys, action);
  }
  return rows;
}

TEST(Readme, ListsEveryKeyAsTheViewerBindsIt) {
  std::vector<std::pair<std::string, std::string>> table;
  for (const KeyBinding& binding : keyBindings()) {
    if (!binding.keys.empty()) table.emplace_back(std::string(binding.keys), std::string(binding.description));
  }
  EXPECT_EQ(readmeKeyRows(), table);
}

}  // namespace
}  // namespace arap::viewer
