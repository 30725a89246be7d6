#include "mesh_builder.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <tuple>

#include "arap/errors.h"
#include "text_file.h"

namespace arap {
namespace {

/// A triangle counts as zero-area when twice its area is below this fraction of its longest edge squared: rounding in
/// the cross product of a truly degenerate triangle stays near 1e-16 of it, while the worst real shared mesh
/// (koala_50k, min angle 0.013 degrees) is near 2e-4.
constexpr double kZeroAreaRelative = 1e-12;

/// How many vertex or face numbers a warning lists as examples.
constexpr std::size_t kExamples = 3;

class UnionFind {
 public:
  explicit UnionFind(std::size_t size) : parent_(size) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int node) {
    while (parent_[node] != node) node = parent_[node] = parent_[parent_[node]];
    return node;
  }
  void unite(int a, int b) { parent_[find(a)] = find(b); }

 private:
  std::vector<int> parent_;
};

/// The triangles of the polygons, each fanned from its first corner, and the polygon each comes from.
struct TriangleView {
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangleFaces;
  int splitPolygonCount = 0;  // Polygons with more than 3 corners.
};

TriangleView fanTriangles(const PolygonSoup& soup) {
  TriangleView view;
  const Triangles corners = fanCorners(soup.faceStarts);
  view.triangles.resize(static_cast<std::size_t>(corners.rows()));
  for (Eigen::Index t = 0; t < corners.rows(); ++t) {
    for (int k = 0; k < 3; ++k) view.triangles[t][k] = soup.cornerVertices[corners(t, k)];
  }
  const int faceCount = static_cast<int>(soup.faceStarts.size()) - 1;
  view.triangleFaces.reserve(view.triangles.size());
  for (int f = 0; f < faceCount; ++f) {
    const int size = soup.faceStarts[f + 1] - soup.faceStarts[f];
    view.triangleFaces.insert(view.triangleFaces.end(), static_cast<std::size_t>(size - 2), f);
    if (size > 3) ++view.splitPolygonCount;
  }
  return view;
}

/// Names faces, vertices and lines the way the file numbers them.
class Places {
 public:
  Places(const PolygonSoup& soup, const TriangleView& view) : soup_(soup), view_(view) {}

  int faceLine(int triangle) const {
    const int face = view_.triangleFaces[triangle];
    return soup_.faceLines.empty() ? 0 : soup_.faceLines[face];
  }
  std::string face(int triangle) const {
    const int line = faceLine(triangle);
    return "face " + std::to_string(view_.triangleFaces[triangle] + soup_.indexBase) +
           (line > 0 ? " on line " + std::to_string(line) : "");
  }
  const std::string& fileName() const { return soup_.fileName; }
  std::string vertex(int index) const { return std::to_string(index + soup_.indexBase); }
  /// "name: line L: " for a problem at a triangle, or "name: " when lines are unknown.
  std::string at(int triangle) const {
    const int line = faceLine(triangle);
    return soup_.fileName + ": " + (line > 0 ? "line " + std::to_string(line) + ": " : "");
  }

 private:
  const PolygonSoup& soup_;
  const TriangleView& view_;
};

std::string examples(const std::vector<std::string>& names) {
  std::string joined;
  for (std::size_t i = 0; i < names.size() && i < kExamples; ++i) joined += (i ? ", " : "") + names[i];
  return joined;
}

void checkPoints(const PolygonSoup& soup) {
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    const auto& p = soup.points[v];
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) continue;
    const std::string line = soup.pointLines.empty() ? "" : "line " + std::to_string(soup.pointLines[v]) + ": ";
    throw InputError(soup.fileName + ": " + line + "vertex " + std::to_string(v + soup.indexBase) +
                     " has a coordinate that is not a finite number (" + std::to_string(p[0]) + ", " +
                     std::to_string(p[1]) + ", " + std::to_string(p[2]) + ").");
  }
}

/// Sorts `items` as std::sort would, when the first part of their order is a vertex index in [0, vertexCount) that
/// `vertexOf` gives: a counting sort on the vertex, then each vertex's few items sorted. Linear in the mesh, where a
/// sort of every edge of a million-vertex mesh took most of the time of reading it.
template <typename T, typename VertexOf>
void sortByVertex(std::vector<T>& items, std::size_t vertexCount, VertexOf vertexOf) {
  std::vector<std::size_t> starts(vertexCount + 1, 0);
  for (const T& item : items) ++starts[static_cast<std::size_t>(vertexOf(item)) + 1];
  for (std::size_t v = 0; v < vertexCount; ++v) starts[v + 1] += starts[v];
  std::vector<T> sorted(items.size());
  std::vector<std::size_t> next(starts.begin(), starts.end() - 1);
  for (const T& item : items) sorted[next[static_cast<std::size_t>(vertexOf(item))]++] = item;
  for (std::size_t v = 0; v < vertexCount; ++v) {
    if (starts[v + 1] - starts[v] > 1) {
      std::sort(sorted.begin() + static_cast<std::ptrdiff_t>(starts[v]),
                sorted.begin() + static_cast<std::ptrdiff_t>(starts[v + 1]));
    }
  }
  items = std::move(sorted);
}

void checkFaces(const TriangleView& view, std::size_t pointCount, const Places& places) {
  if (view.triangles.empty()) {
    throw InputError(places.fileName() + ": the file contains no faces; a mesh to deform needs at least one triangle.");
  }
  const int count = static_cast<int>(view.triangles.size());
  std::vector<std::pair<std::array<int, 3>, int>> sorted(count);
  for (int t = 0; t < count; ++t) {
    auto key = view.triangles[t];
    std::sort(key.begin(), key.end());
    if (key[0] == key[1] || key[1] == key[2]) {
      throw InputError(places.at(t) + places.face(t) + " uses vertex " + places.vertex(key[1]) +
                       " more than once; remove the repeated vertex or the face.");
    }
    sorted[t] = {key, t};
  }
  sortByVertex(sorted, pointCount, [](const std::pair<std::array<int, 3>, int>& item) { return item.first[0]; });
  for (int i = 1; i < count; ++i) {
    if (sorted[i].first != sorted[i - 1].first) continue;
    const auto& key = sorted[i].first;
    throw InputError(places.at(sorted[i].second) + places.face(sorted[i].second) + " duplicates " +
                     places.face(sorted[i - 1].second) + ": both use vertices " + places.vertex(key[0]) + ", " +
                     places.vertex(key[1]) + " and " + places.vertex(key[2]) + "; remove one of them.");
  }
}

/// One side of a triangle: its vertices in sorted order, the triangle, and whether it runs from low to high.
struct EdgeUse {
  int low, high, triangle;
  bool forward;
  bool operator<(const EdgeUse& other) const {
    return std::tie(low, high, triangle) < std::tie(other.low, other.high, other.triangle);
  }
};

int cornerOf(const TriangleView& view, int triangle, int vertex) {
  const auto& tri = view.triangles[triangle];
  return 3 * triangle + (tri[0] == vertex ? 0 : tri[1] == vertex ? 1 : 2);
}

/// Refuses edges with more than two faces and edges whose two faces traverse them the same way, then refuses
/// vertices whose faces form more than one fan (faces joined across edges at the vertex, via union-find on corners).
void checkManifold(const TriangleView& view, std::size_t pointCount, const Places& places) {
  const int count = static_cast<int>(view.triangles.size());
  std::vector<EdgeUse> uses;
  uses.reserve(3 * static_cast<std::size_t>(count));
  for (int t = 0; t < count; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = view.triangles[t][k], b = view.triangles[t][(k + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), t, a < b});
    }
  }
  sortByVertex(uses, pointCount, [](const EdgeUse& use) { return use.low; });
  UnionFind fans(3 * static_cast<std::size_t>(count));
  for (std::size_t begin = 0; begin < uses.size();) {
    std::size_t end = begin + 1;
    while (end < uses.size() && uses[end].low == uses[begin].low && uses[end].high == uses[begin].high) ++end;
    const EdgeUse& first = uses[begin];
    if (end - begin > 2) {
      std::string faces;
      for (std::size_t i = begin; i < end; ++i) faces += (i > begin ? (i + 1 == end ? " and " : ", ") : "") +
                                                          places.face(uses[i].triangle);
      throw InputError(places.at(first.triangle) + "the edge between vertices " + places.vertex(first.low) + " and " +
                       places.vertex(first.high) + " is non-manifold: it is shared by " + std::to_string(end - begin) +
                       " faces (" + faces + "), but a manifold mesh has at most 2 faces per edge.");
    }
    if (end - begin == 2) {
      const EdgeUse& second = uses[begin + 1];
      if (first.forward == second.forward) {
        const int from = first.forward ? first.low : first.high, to = first.forward ? first.high : first.low;
        throw InputError(places.at(second.triangle) + places.face(first.triangle) + " and " +
                         places.face(second.triangle) + " are oriented inconsistently: both run from vertex " +
                         places.vertex(from) + " to vertex " + places.vertex(to) +
                         "; reverse the vertex order of one of them.");
      }
      for (const int v : {first.low, first.high}) {
        fans.unite(cornerOf(view, first.triangle, v), cornerOf(view, second.triangle, v));
      }
    }
    begin = end;
  }
  std::vector<int> fanOfVertex(pointCount, -1);
  for (int corner = 0; corner < 3 * count; ++corner) {
    const int v = view.triangles[corner / 3][corner % 3];
    const int fan = fans.find(corner);
    if (fanOfVertex[v] < 0) fanOfVertex[v] = fan;
    if (fanOfVertex[v] == fan) continue;
    int firstTriangle = -1, fanCount = 0;
    std::vector<int> seenFans;
    for (int c = 0; c < 3 * count; ++c) {
      if (view.triangles[c / 3][c % 3] != v) continue;
      if (firstTriangle < 0) firstTriangle = c / 3;
      const int f = fans.find(c);
      if (std::find(seenFans.begin(), seenFans.end(), f) == seenFans.end()) seenFans.push_back(f);
      ++fanCount;
    }
    throw InputError(places.at(corner / 3) + "vertex " + places.vertex(v) + " is non-manifold: its " +
                     std::to_string(fanCount) + " faces form " + std::to_string(seenFans.size()) +
                     " separate fans that meet only at this vertex (e.g. " + places.face(firstTriangle) + " and " +
                     places.face(corner / 3) + "); split the vertex or remove faces.");
  }
}

void warnAboutZeroArea(const PolygonSoup& soup, const TriangleView& view, const Places& places,
                       std::vector<std::string>& warnings) {
  std::vector<std::string> names;
  for (std::size_t t = 0; t < view.triangles.size(); ++t) {
    const auto& tri = view.triangles[t];
    const Eigen::Vector3d& a = soup.points[tri[0]];
    const Eigen::Vector3d e1 = soup.points[tri[1]] - a, e2 = soup.points[tri[2]] - a, e3 = e2 - e1;
    // Scaled by the largest edge component first, so that neither 1e300 nor 1e-300 coordinates overflow or underflow.
    const double scale = std::max({e1.cwiseAbs().maxCoeff(), e2.cwiseAbs().maxCoeff(), e3.cwiseAbs().maxCoeff()});
    const bool zero = scale == 0.0 || (e1 / scale).cross(e2 / scale).norm() <=
                                          kZeroAreaRelative * std::max({(e1 / scale).squaredNorm(),
                                                                        (e2 / scale).squaredNorm(),
                                                                        (e3 / scale).squaredNorm()});
    if (zero) names.push_back(places.face(static_cast<int>(t)));
  }
  if (names.empty()) return;
  warnings.push_back(soup.fileName + ": " + std::to_string(names.size()) + " of " +
                     std::to_string(view.triangles.size()) + " triangles have zero area (" + examples(names) +
                     (names.size() > kExamples ? ", ..." : "") +
                     "); they are kept, but their cotangent weights are undefined.");
}

void warnAboutUnreferenced(const PolygonSoup& soup, const Places& places, std::vector<std::string>& warnings) {
  std::vector<bool> used(soup.points.size(), false);
  for (const int v : soup.cornerVertices) used[v] = true;
  std::vector<std::string> names;
  for (std::size_t v = 0; v < used.size(); ++v) {
    if (!used[v]) names.push_back(places.vertex(static_cast<int>(v)));
  }
  if (names.empty()) return;
  warnings.push_back(soup.fileName + ": " + std::to_string(names.size()) + " of " +
                     std::to_string(soup.points.size()) + " vertices are not used by any face (" +
                     (names.size() == 1 ? "vertex " : "vertices ") + examples(names) +
                     (names.size() > kExamples ? ", ..." : "") +
                     "); they are kept with their indices and take no part in the deformation.");
}

void warnAboutComponents(const PolygonSoup& soup, const TriangleView& view, std::vector<std::string>& warnings) {
  UnionFind components(soup.points.size());
  for (const auto& tri : view.triangles) {
    components.unite(tri[0], tri[1]);
    components.unite(tri[1], tri[2]);
  }
  std::vector<int> facesPerRoot(soup.points.size(), 0);
  for (const auto& tri : view.triangles) ++facesPerRoot[components.find(tri[0])];
  std::vector<int> sizes;
  for (const int faces : facesPerRoot) {
    if (faces > 0) sizes.push_back(faces);
  }
  if (sizes.size() < 2) return;
  const auto [smallest, largest] = std::minmax_element(sizes.begin(), sizes.end());
  warnings.push_back(soup.fileName + ": the mesh has " + std::to_string(sizes.size()) +
                     " connected components (the largest has " + counted(*largest, "face", "faces") +
                     ", the smallest " + counted(*smallest, "face", "faces") +
                     "); each component needs its own constraints to be held in place.");
}

}  // namespace

PolygonSoup startSoup(const std::filesystem::path& path, MeshFormat format, int indexBase) {
  PolygonSoup soup;
  soup.fileName = path.string();
  soup.indexBase = indexBase;
  soup.document.format = format;
  soup.document.source = path;
  return soup;
}

void appendPolygon(PolygonSoup& soup, const std::vector<int>& polygon) {
  soup.cornerVertices.insert(soup.cornerVertices.end(), polygon.begin(), polygon.end());
  soup.faceStarts.push_back(static_cast<int>(soup.cornerVertices.size()));
}

LoadedMesh buildMesh(PolygonSoup soup) {
  const TriangleView view = fanTriangles(soup);
  const Places places(soup, view);
  checkPoints(soup);
  checkFaces(view, soup.points.size(), places);
  checkManifold(view, soup.points.size(), places);

  LoadedMesh loaded;
  loaded.warnings = soup.readerWarnings;
  loaded.notices = soup.readerNotices;
  warnAboutZeroArea(soup, view, places, loaded.warnings);
  warnAboutUnreferenced(soup, places, loaded.warnings);
  warnAboutComponents(soup, view, loaded.warnings);
  if (view.splitPolygonCount > 0) {
    loaded.notices.push_back(soup.fileName + ": " + counted(view.splitPolygonCount, "polygon", "polygons") +
                             " with more than 3 vertices " + (view.splitPolygonCount == 1 ? "is" : "are") +
                             " split into triangles for the solver; the output keeps the polygons.");
  }

  MeshDocument& document = loaded.mesh;
  document = std::move(soup.document);
  document.positions = stackedRows<Positions>(soup.points);
  document.faceStarts = std::move(soup.faceStarts);
  document.cornerVertices = std::move(soup.cornerVertices);
  document.triangles.resize(static_cast<Eigen::Index>(view.triangles.size()), 3);
  for (std::size_t t = 0; t < view.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) document.triangles(static_cast<Eigen::Index>(t), k) = view.triangles[t][k];
  }
  document.triangleFaces = view.triangleFaces;
  return loaded;
}

}  // namespace arap
