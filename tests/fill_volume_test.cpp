// Filling a closed surface with tetrahedra through TetGen's program: the surface kept exactly, the inside filled,
// and the refusals. Skipped, with a message, where tetgen is not installed.

#include "arap/fill_volume.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "arap/errors.h"
#include "arap/primitive_meshes.h"
#include "arap/volume_mesh.h"

namespace arap {
namespace {

// The fill of `mesh`, or nullopt (the test then skips) when tetgen cannot be run here.
std::optional<FilledSurface> fillOrSkip(const MeshData& mesh) {
  try {
    return fillWithTetrahedra(mesh.positions, mesh.triangles, "mesh.off");
  } catch (const InputError& error) {
    if (std::string(error.what()).find("could not be run") != std::string::npos) return std::nullopt;
    throw;
  }
}

// The triangles as sorted rows, each turned to start at its smallest corner (orientation kept).
std::vector<std::array<int, 3>> canonical(const Triangles& triangles) {
  std::vector<std::array<int, 3>> rows;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    int k = 0;
    for (int c = 1; c < 3; ++c) k = triangles(f, c) < triangles(f, k) ? c : k;
    rows.push_back({triangles(f, k), triangles(f, (k + 1) % 3), triangles(f, (k + 2) % 3)});
  }
  std::sort(rows.begin(), rows.end());
  return rows;
}

TEST(FillWithTetrahedra, KeepsTheSurfaceExactlyAndFillsItsWholeInside) {
  const MeshData sphere = makeIcosphere(2);
  const std::optional<FilledSurface> fill = fillOrSkip(sphere);
  if (!fill) GTEST_SKIP() << "TetGen's tetgen program is not installed (sudo apt-get install tetgen).";
  const auto n = sphere.positions.rows();
  ASSERT_EQ(fill->surfaceVertices, n);
  ASSERT_GT(fill->positions.rows(), n);                     // Vertices inside, for well-shaped tetrahedra.
  EXPECT_EQ(fill->positions.topRows(n), sphere.positions);  // Bit for bit.
  EXPECT_EQ(canonical(boundaryTriangles(fill->tetrahedra)), canonical(sphere.triangles));
  double filled = 0, enclosed = 0;
  for (Eigen::Index t = 0; t < fill->tetrahedra.rows(); ++t) {
    const auto p = [&](int k) { return Eigen::Vector3d(fill->positions.row(fill->tetrahedra(t, k))); };
    const double volume = (p(1) - p(0)).cross(p(2) - p(0)).dot(p(3) - p(0)) / 6;
    EXPECT_GT(volume, 0) << "tetrahedron " << t;
    filled += volume;
  }
  for (Eigen::Index f = 0; f < sphere.triangles.rows(); ++f) {
    const auto p = [&](int k) { return Eigen::Vector3d(sphere.positions.row(sphere.triangles(f, k))); };
    enclosed += p(0).dot(p(1).cross(p(2))) / 6;
  }
  EXPECT_NEAR(filled, enclosed, 1e-12 * enclosed);
}

TEST(FillWithTetrahedra, RefusesASurfaceWithAHole) {
  const MeshData grid = makeGrid(1.0, 4);
  try {
    fillWithTetrahedra(grid.positions, grid.triangles, "grid.off");
    FAIL() << "an open surface was filled";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("grid.off: the surface has 16 edges on a hole"), std::string::npos)
        << error.what();
  }
}

TEST(FillWithTetrahedra, SaysHowToInstallTetgenWhenItCannotBeRun) {
  const char* saved = std::getenv("ARAP_TETGEN");
  const std::optional<std::string> previous = saved ? std::optional<std::string>(saved) : std::nullopt;
  ::setenv("ARAP_TETGEN", "/nonexistent/tetgen", 1);
  const MeshData box = makeBox({1, 1, 1}, {1, 1, 1});
  try {
    fillWithTetrahedra(box.positions, box.triangles, "box.off");
    ADD_FAILURE() << "a missing tetgen filled the box";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("box.off: filling it with tetrahedra needs TetGen's program "
                        "/nonexistent/tetgen, which could not be run; install it (sudo "
                        "apt-get install tetgen)"),
              std::string::npos)
        << error.what();
  }
  if (previous) {
    ::setenv("ARAP_TETGEN", previous->c_str(), 1);
  } else {
    ::unsetenv("ARAP_TETGEN");
  }
}

}  // namespace
}  // namespace arap
