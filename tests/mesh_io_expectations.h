#pragma once
/// Helpers shared by the mesh input and output tests: fixture paths and checks on refusal messages.

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "arap/errors.h"
#include "arap/mesh_io.h"
#include "test_support.h"

namespace arap::test {

/// Path of a mesh fixture in tests/data/meshes.
inline std::string meshFixture(const std::string& name) { return fixturePath("meshes/" + name); }

/// The message of the InputError that reading `path` throws; fails the test (and returns "") when it is accepted.
inline std::string refusalMessage(const std::string& path) {
  try {
    readMesh(path);
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << path << " was accepted, but it should have been refused.";
  return "";
}

/// Expects `message` to contain every one of `parts`.
inline void expectMentions(const std::string& message, std::initializer_list<std::string> parts) {
  for (const auto& part : parts) {
    EXPECT_NE(message.find(part), std::string::npos) << "expected '" << part << "' in: " << message;
  }
}

/// Expects reading the fixture `name` to be refused with a message naming the file and containing `parts`.
inline void expectRefused(const std::string& name, std::initializer_list<std::string> parts) {
  SCOPED_TRACE(name);
  const std::string message = refusalMessage(meshFixture(name));
  expectMentions(message, {name});
  expectMentions(message, parts);
}

/// Expects `message` to be one sentence: it ends with a full stop.
inline void expectSentence(const std::string& message) {
  ASSERT_FALSE(message.empty());
  EXPECT_EQ(message.back(), '.') << message;
}

/// The number of boundary halfedges of `mesh` (0 for a closed surface).
inline int boundaryHalfedgeCount(const TriMesh& mesh) {
  int count = 0;
  for (const auto heh : mesh.halfedges()) count += mesh.is_boundary(heh) ? 1 : 0;
  return count;
}

}  // namespace arap::test
