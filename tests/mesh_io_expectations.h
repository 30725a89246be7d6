#pragma once
/// Helpers shared by the mesh input and output tests: fixture paths and checks on refusal messages.

#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <map>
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

/// How many triangles of the mesh use each of its edges (a pair of vertices, the smaller first).
inline std::map<std::pair<int, int>, int> edgeUses(const MeshDocument& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles(t, k), b = mesh.triangles(t, (k + 1) % 3);
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  return uses;
}

/// The number of edges of the mesh's triangles.
inline int edgeCount(const MeshDocument& mesh) { return static_cast<int>(edgeUses(mesh).size()); }

/// The number of boundary edges of the mesh's triangles, those with one triangle (0 for a closed surface).
inline int boundaryHalfedgeCount(const MeshDocument& mesh) {
  int count = 0;
  for (const auto& [edge, triangles] : edgeUses(mesh)) count += triangles == 1 ? 1 : 0;
  return count;
}

}  // namespace arap::test
