#include "surface_appearance.h"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace arap::viewer {
namespace {

/// What makes a corner look different from another corner of its vertex: its texture coordinate and, when colours
/// are per face or per material, its face's colour or material.
struct CornerKey {
  int vertex, texCoord, colourSource;
  bool operator<(const CornerKey& other) const {
    return std::tie(vertex, texCoord, colourSource) < std::tie(other.vertex, other.texCoord, other.colourSource);
  }
  bool operator==(const CornerKey& other) const {
    return vertex == other.vertex && texCoord == other.texCoord && colourSource == other.colourSource;
  }
};

}  // namespace

SurfaceAppearance SurfaceAppearance::of(const MeshDocument& document) {
  SurfaceAppearance appearance;
  const int vertexCount = document.vertexCount();
  appearance.meshVertexCount = vertexCount;
  const bool vertexColours = document.vertexColors.rows() == vertexCount && vertexCount > 0;
  const bool faceColours = !vertexColours && document.faceColors.rows() == document.faceCount();
  const bool materials = !document.faceMaterials.empty() && !document.materials.empty();
  const bool cornerTex = !document.cornerTexCoords.empty();
  const bool vertexTex = !cornerTex && document.vertexTexCoords.rows() == vertexCount;
  appearance.hasTexCoords = cornerTex || vertexTex;
  appearance.hasColors =
      vertexColours || faceColours ||
      std::any_of(document.materials.begin(), document.materials.end(), [](const Material& m) {
        return m.diffuse != Eigen::Vector3f(0.8f, 0.8f, 0.8f) && m.diffuse != Eigen::Vector3f(1, 1, 1);
      });

  const int triangleCount = document.triangleCount();
  const Triangles triangleCorners = fanCorners(document.faceStarts);
  const auto faceOf = [&](int t) { return document.triangleFaces[t]; };
  const auto materialOf = [&](int t) { return materials ? document.faceMaterials[faceOf(t)] : -1; };
  const auto keyOf = [&](int t, int k) {
    const int corner = triangleCorners(t, k);
    const int vertex = document.cornerVertices[corner];
    const int tex = cornerTex ? document.cornerTexCoords[corner] : -1;
    const int colour = faceColours ? faceOf(t) : (!vertexColours && materials) ? materialOf(t) : -1;
    return CornerKey{vertex, tex, colour};
  };

  // Drawn vertices: the distinct corner keys; when every vertex has one key they are the mesh's vertices.
  std::vector<CornerKey> keys(3 * static_cast<std::size_t>(triangleCount));
  for (int t = 0; t < triangleCount; ++t) {
    for (int k = 0; k < 3; ++k) keys[3 * t + k] = keyOf(t, k);
  }
  std::vector<CornerKey> distinct = keys;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::vector<int> firstOfVertex(static_cast<std::size_t>(vertexCount), -1);
  bool oneKeyPerVertex = true;
  for (const CornerKey& key : distinct) {
    if (firstOfVertex[key.vertex] >= 0) oneKeyPerVertex = false;
    firstOfVertex[key.vertex] = 0;
  }
  // Unreferenced vertices have no key; they are drawn nowhere, but sharing keeps them so indices stay the mesh's.
  const bool share = oneKeyPerVertex;
  if (share) {
    appearance.meshVertex.resize(static_cast<std::size_t>(vertexCount));
    std::iota(appearance.meshVertex.begin(), appearance.meshVertex.end(), 0);
    distinct.assign(static_cast<std::size_t>(vertexCount), CornerKey{-1, -1, -1});
    for (const CornerKey& key : keys) distinct[key.vertex] = key;
    for (int v = 0; v < vertexCount; ++v) {
      if (distinct[v].vertex < 0) distinct[v] = CornerKey{v, -1, -1};
    }
  } else {
    appearance.meshVertex.reserve(distinct.size());
    for (const CornerKey& key : distinct) appearance.meshVertex.push_back(key.vertex);
  }
  const auto drawnIndex = [&](const CornerKey& key) {
    if (share) return static_cast<unsigned>(key.vertex);
    return static_cast<unsigned>(std::lower_bound(distinct.begin(), distinct.end(), key) - distinct.begin());
  };

  appearance.texCoords.assign(2 * distinct.size(), 0.0f);
  appearance.colors.assign(4 * distinct.size(), 1.0f);
  for (std::size_t d = 0; d < distinct.size(); ++d) {
    const CornerKey& key = distinct[d];
    Eigen::Vector2d uv = Eigen::Vector2d::Zero();
    if (cornerTex && key.texCoord >= 0) uv = document.texCoords.row(key.texCoord).transpose();
    if (vertexTex) uv = document.vertexTexCoords.row(key.vertex).transpose();
    appearance.texCoords[2 * d] = static_cast<float>(uv[0]);
    appearance.texCoords[2 * d + 1] = static_cast<float>(uv[1]);
    Eigen::Vector4f colour(1, 1, 1, 1);
    if (vertexColours) colour = document.vertexColors.row(key.vertex).transpose();
    if (faceColours && key.colourSource >= 0) colour = document.faceColors.row(key.colourSource).transpose();
    if (!vertexColours && !faceColours && materials && key.colourSource >= 0) {
      colour.head<3>() = document.materials[key.colourSource].diffuse;
    }
    for (int k = 0; k < 4; ++k) appearance.colors[4 * d + k] = colour[k];
  }

  // Triangles by material (stable, so that within a material they keep the file's order).
  std::vector<int> order(static_cast<std::size_t>(triangleCount));
  std::iota(order.begin(), order.end(), 0);
  if (materials) {
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return materialOf(a) < materialOf(b); });
  }
  appearance.indices.reserve(3 * order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const int t = order[i];
    for (int k = 0; k < 3; ++k) appearance.indices.push_back(drawnIndex(keys[3 * t + k]));
    const int material = materialOf(t);
    if (appearance.ranges.empty() || appearance.ranges.back().material != material) {
      appearance.ranges.push_back({static_cast<int>(i), 0, material});
    }
    ++appearance.ranges.back().triangleCount;
  }
  appearance.textures.reserve(document.materials.size());
  for (const Material& material : document.materials) appearance.textures.push_back(material.diffuseTexture);
  return appearance;
}

SurfaceShading SurfaceAppearance::defaultShading() const {
  const bool textured = hasTexCoords && std::any_of(textures.begin(), textures.end(),
                                                    [](const std::filesystem::path& p) { return !p.empty(); });
  if (textured) return SurfaceShading::Texture;
  return hasColors ? SurfaceShading::Colors : SurfaceShading::Plain;
}

}  // namespace arap::viewer
