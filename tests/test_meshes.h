#pragma once
/// A family of small generated meshes that every numerical invariant is checked over, and how far two shapes are
/// apart.

#include <string>
#include <vector>

#include "arap/primitive_meshes.h"

namespace arap::test {

/// A generated mesh with a name for failure messages.
struct NamedMesh {
  std::string name;
  MeshData mesh;
};

/// The largest distance between corresponding rows of two shapes (#V by 3 each).
inline double largestDistance(const Positions& a, const Positions& b) { return (a - b).rowwise().norm().maxCoeff(); }

/// Closed, open, flat and curved meshes of a few hundred vertices.
inline std::vector<NamedMesh> meshFamily() {
  return {{"box", makeBox({30, 150, 30}, {3, 12, 3})},
          {"cylinder", makeCylinder(1.0, 4.0, 16, 10, 3)},
          {"grid", makeGrid(2.0, 10)},
          {"icosphere", makeIcosphere(2)}};
}

}  // namespace arap::test
