#include "arap/primitive_meshes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

namespace arap {
namespace {

// Collects vertices and triangles, then packs them into Eigen matrices.
struct MeshBuilder {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> faces;

  int addPoint(const Eigen::Vector3d& p) {
    points.push_back(p);
    return static_cast<int>(points.size()) - 1;
  }
  // The quad a, b, c, d (counter-clockwise) as two triangles.
  void addQuad(int a, int b, int c, int d) {
    faces.emplace_back(a, b, c);
    faces.emplace_back(a, c, d);
  }
  MeshData finish() const {
    MeshData mesh;
    mesh.positions.resize(static_cast<Eigen::Index>(points.size()), 3);
    for (std::size_t i = 0; i < points.size(); ++i) mesh.positions.row(static_cast<Eigen::Index>(i)) = points[i];
    mesh.triangles.resize(static_cast<Eigen::Index>(faces.size()), 3);
    for (std::size_t f = 0; f < faces.size(); ++f) mesh.triangles.row(static_cast<Eigen::Index>(f)) = faces[f];
    return mesh;
  }
};

void require(bool condition, const char* what) {
  if (!condition) throw std::invalid_argument(what);
}

}  // namespace

MeshData makeBox(const Eigen::Vector3d& size, const Eigen::Vector3i& cells) {
  require((cells.array() >= 1).all(), "makeBox needs at least one cell along each axis.");
  MeshBuilder builder;
  // Lattice points on the surface only, shared between the six sides.
  std::map<std::array<int, 3>, int> index;
  auto vertex = [&](int i, int j, int k) {
    const std::array<int, 3> key{i, j, k};
    const auto found = index.find(key);
    if (found != index.end()) return found->second;
    const Eigen::Vector3d p(size.x() * i / cells.x(), size.y() * j / cells.y(), size.z() * k / cells.z());
    return index[key] = builder.addPoint(p);
  };
  // Each side is spanned by two axes (u, v) with u × v pointing outward.
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      for (int a = 0; a < cells[u]; ++a) {
        for (int b = 0; b < cells[v]; ++b) {
          auto at = [&](int da, int db) {
            std::array<int, 3> c{};
            c[axis] = side * cells[axis];
            c[u] = a + da;
            c[v] = b + db;
            return vertex(c[0], c[1], c[2]);
          };
          if (side == 1) {
            builder.addQuad(at(0, 0), at(1, 0), at(1, 1), at(0, 1));
          } else {
            builder.addQuad(at(0, 0), at(0, 1), at(1, 1), at(1, 0));
          }
        }
      }
    }
  }
  return builder.finish();
}

VolumeData makeTetrahedralBox(const Eigen::Vector3d& size, const Eigen::Vector3i& cells) {
  require((cells.array() >= 1).all(), "makeTetrahedralBox needs at least one cell along each axis.");
  const Eigen::Vector3i points = cells.array() + 1;
  const auto vertex = [&](int i, int j, int k) { return (k * points.y() + j) * points.x() + i; };
  VolumeData volume;
  volume.positions.resize(points.prod(), 3);
  for (int k = 0; k < points.z(); ++k) {
    for (int j = 0; j < points.y(); ++j) {
      for (int i = 0; i < points.x(); ++i) {
        volume.positions.row(vertex(i, j, k)) << size.x() * i / cells.x(), size.y() * j / cells.y(),
            size.z() * k / cells.z();
      }
    }
  }
  // The six paths from the cube's lowest corner to its highest, one axis at a time: each is a tetrahedron.
  static constexpr int kAxisOrders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  volume.tetrahedra.resize(6 * cells.prod(), 4);
  Eigen::Index t = 0;
  for (int k = 0; k < cells.z(); ++k) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        for (const auto& order : kAxisOrders) {
          Eigen::Vector3i at(i, j, k);
          std::array<int, 4> corner;
          corner[0] = vertex(at.x(), at.y(), at.z());
          for (int step = 0; step < 3; ++step) {
            ++at[order[step]];
            corner[step + 1] = vertex(at.x(), at.y(), at.z());
          }
          // Half the orders of the axes give a path whose tetrahedron is turned over.
          const auto p = [&](int c) { return Eigen::Vector3d(volume.positions.row(corner[c]).transpose()); };
          if ((p(1) - p(0)).cross(p(2) - p(0)).dot(p(3) - p(0)) < 0) std::swap(corner[1], corner[2]);
          volume.tetrahedra.row(t++) << corner[0], corner[1], corner[2], corner[3];
        }
      }
    }
  }
  return volume;
}

MeshData makeCylinder(double radius, double height, int segments, int rings, int capRings) {
  require(segments >= 3 && rings >= 1 && capRings >= 1, "makeCylinder needs segments >= 3, rings >= 1, capRings >= 1.");
  MeshBuilder builder;
  auto circlePoint = [&](int s, double r, double y) {
    const double angle = 2 * M_PI * s / segments;
    return Eigen::Vector3d(r * std::cos(angle), y, -r * std::sin(angle));
  };
  // Side rings r = 0 .. rings; side quads face outward.
  std::vector<std::vector<int>> side(static_cast<std::size_t>(rings) + 1);
  for (int r = 0; r <= rings; ++r) {
    for (int s = 0; s < segments; ++s) side[r].push_back(builder.addPoint(circlePoint(s, radius, height * r / rings)));
  }
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const int t = (s + 1) % segments;
      builder.addQuad(side[r][s], side[r][t], side[r + 1][t], side[r + 1][s]);
    }
  }
  // Caps: concentric rings inward from the rim to a centre vertex.
  for (int cap = 0; cap < 2; ++cap) {
    const double y = cap == 0 ? 0.0 : height;
    std::vector<int> outer = side[cap == 0 ? 0 : rings];
    for (int c = 1; c < capRings; ++c) {
      std::vector<int> inner;
      for (int s = 0; s < segments; ++s) {
        inner.push_back(builder.addPoint(circlePoint(s, radius * (capRings - c) / capRings, y)));
      }
      for (int s = 0; s < segments; ++s) {
        const int t = (s + 1) % segments;
        if (cap == 0) {
          builder.addQuad(outer[s], inner[s], inner[t], outer[t]);
        } else {
          builder.addQuad(outer[s], outer[t], inner[t], inner[s]);
        }
      }
      outer = inner;
    }
    const int centre = builder.addPoint(Eigen::Vector3d(0, y, 0));
    for (int s = 0; s < segments; ++s) {
      const int t = (s + 1) % segments;
      if (cap == 0) {
        builder.faces.emplace_back(outer[s], centre, outer[t]);
      } else {
        builder.faces.emplace_back(outer[s], outer[t], centre);
      }
    }
  }
  return builder.finish();
}

MeshData makeGrid(double size, int cells) {
  require(cells >= 1, "makeGrid needs at least one cell.");
  MeshBuilder builder;
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) builder.addPoint(Eigen::Vector3d(size * i / cells, size * j / cells, 0));
  }
  const int row = cells + 1;
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      const int a = j * row + i;
      builder.addQuad(a, a + 1, a + row + 1, a + row);
    }
  }
  return builder.finish();
}

MeshData makeIcosphere(int subdivisions) {
  require(subdivisions >= 0, "makeIcosphere needs subdivisions >= 0.");
  MeshBuilder builder;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const double corners[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& c : corners) builder.addPoint(Eigen::Vector3d(c[0], c[1], c[2]).normalized());
  builder.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                   {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<int, int>, int> midpoint;
    auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoint.find(key);
      if (found != midpoint.end()) return found->second;
      return midpoint[key] = builder.addPoint((builder.points[a] + builder.points[b]).normalized());
    };
    std::vector<Eigen::Vector3i> finer;
    finer.reserve(builder.faces.size() * 4);
    for (const auto& f : builder.faces) {
      const int ab = middle(f[0], f[1]);
      const int bc = middle(f[1], f[2]);
      const int ca = middle(f[2], f[0]);
      finer.emplace_back(f[0], ab, ca);
      finer.emplace_back(f[1], bc, ab);
      finer.emplace_back(f[2], ca, bc);
      finer.emplace_back(ab, bc, ca);
    }
    builder.faces = std::move(finer);
  }
  return builder.finish();
}

}  // namespace arap
