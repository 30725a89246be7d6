#include <algorithm>
#include <array>
#include <tuple>
#include <vector>

#include "arap/volume_mesh.h"

namespace arap {

Triangles boundaryTriangles(const Tetrahedra& tetrahedra) {
  struct Face {
    std::array<int, 3> key;  // The corners' vertices, sorted.
    int index;               // 4 * tetrahedron + face.
  };
  const auto count = static_cast<std::size_t>(tetrahedra.rows());
  std::vector<Face> faces;
  faces.reserve(4 * count);
  for (std::size_t t = 0; t < count; ++t) {
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> key;
      for (int k = 0; k < 3; ++k) key[k] = tetrahedra(static_cast<Eigen::Index>(t), kTetrahedronFaces[f][k]);
      std::sort(key.begin(), key.end());
      faces.push_back({key, static_cast<int>(4 * t) + f});
    }
  }
  std::sort(faces.begin(), faces.end(),
            [](const Face& a, const Face& b) { return std::tie(a.key, a.index) < std::tie(b.key, b.index); });
  std::vector<int> single;
  for (std::size_t at = 0; at < faces.size();) {
    std::size_t end = at + 1;
    while (end < faces.size() && faces[end].key == faces[at].key) ++end;
    if (end == at + 1) single.push_back(faces[at].index);
    at = end;
  }
  std::sort(single.begin(), single.end());
  Triangles boundary(static_cast<Eigen::Index>(single.size()), 3);
  for (std::size_t k = 0; k < single.size(); ++k) {
    const int t = single[k] / 4, f = single[k] % 4;
    for (int c = 0; c < 3; ++c) boundary(static_cast<Eigen::Index>(k), c) = tetrahedra(t, kTetrahedronFaces[f][c]);
  }
  return boundary;
}

}  // namespace arap
