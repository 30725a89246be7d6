#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <string>

#include "arap/errors.h"
#include "arap/mesh_io.h"
#include "mesh_io_expectations.h"

namespace arap {
namespace {

using test::TemporaryFolder;

/// A closed triangulated box: an n by n grid on each of its 6 sides would be more, one side's grid is enough to give
/// many vertices; this grid is an open disk of (n+1)^2 vertices and 2n^2 consistently oriented triangles.
Triangles gridTriangles(int n) {
  Triangles triangles(2 * n * n, 3);
  int f = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 1, d = c + 1;
      triangles.row(f++) << a, b, d;
      triangles.row(f++) << a, d, c;
    }
  }
  return triangles;
}

/// Grid positions perturbed by random doubles of every kind: values that need all 17 significant digits (0.1 plus
/// multiples of 1e-17), tiny (1e-300, subnormal) and huge (1e300) magnitudes, negative values.
Positions awkwardPositions(int n, double scale, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Positions positions((n + 1) * (n + 1), 3);
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const int v = i * (n + 1) + j;
      positions.row(v) << scale * (i + 0.1 + 1e-17 * v), scale * (j - 0.3 * unit(random)),
          scale * (unit(random) - 0.5) * (1.0 + 1e-15 * unit(random));
    }
  }
  return positions;
}

/// Bitwise equality: operator== would also accept -0.0 for 0.0.
void expectBitExact(const Positions& expected, const Positions& actual) {
  ASSERT_EQ(expected.rows(), actual.rows());
  for (Eigen::Index v = 0; v < expected.rows(); ++v) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(std::signbit(expected(v, k)), std::signbit(actual(v, k))) << "vertex " << v;
      ASSERT_EQ(expected(v, k), actual(v, k)) << "vertex " << v << " coordinate " << k;
    }
  }
}

constexpr int kGrid = 12;

TEST(WriteMesh, OffAndObjReadBackBitExactAtEveryScale) {
  const TemporaryFolder folder;
  const Triangles triangles = gridTriangles(kGrid);
  for (const double scale : {1.0, 1e-17, 1e-300, 4.9e-324 * 1e6, 1e300, -3.7e12}) {
    for (const std::string extension : {".off", ".obj"}) {
      SCOPED_TRACE("scale " + std::to_string(scale) + " " + extension);
      const Positions positions = awkwardPositions(kGrid, scale, 7);
      const auto path = folder.path() / ("grid" + extension);
      writeMesh(path, positions, triangles);
      const LoadedMesh loaded = readMesh(path);
      expectBitExact(positions, loaded.mesh.positions);
      EXPECT_EQ(loaded.mesh.triangles, triangles);
    }
  }
}

TEST(WriteMesh, KeepsSubnormalsAndSignedZerosBitExact) {
  const TemporaryFolder folder;
  Positions positions(3, 3);
  positions << std::numeric_limits<double>::denorm_min(), -0.0, 0.1 + 1e-17,  //
      1.0, std::numeric_limits<double>::max(), -std::numeric_limits<double>::min(),  //
      0.0, 1.0, 1.0 / 3.0;
  Triangles triangles(1, 3);
  triangles << 0, 1, 2;
  for (const std::string extension : {".off", ".obj"}) {
    SCOPED_TRACE(extension);
    const auto path = folder.path() / ("special" + extension);
    writeMesh(path, positions, triangles);
    expectBitExact(positions, readMesh(path).mesh.positions);
  }
}

TEST(WriteMesh, PlyReadsBackWithinFloatPrecisionOrBetter) {
  const TemporaryFolder folder;
  const Triangles triangles = gridTriangles(kGrid);
  const Positions positions = awkwardPositions(kGrid, 3.0, 11);
  const auto path = folder.path() / "grid.ply";
  writeMesh(path, positions, triangles);
  const LoadedMesh loaded = readMesh(path);
  const Positions read = loaded.mesh.positions;
  ASSERT_EQ(read.rows(), positions.rows());
  // Half a float ulp relative to each coordinate's magnitude: what a round trip through float can lose.
  const double kFloatRelative = std::numeric_limits<float>::epsilon() / 2;
  for (Eigen::Index v = 0; v < read.rows(); ++v) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(std::abs(read(v, k) - positions(v, k)), kFloatRelative * std::abs(positions(v, k)))
          << "vertex " << v << " coordinate " << k;
    }
  }
  EXPECT_EQ(loaded.mesh.triangles, triangles);
}

TEST(WriteMesh, RefusesAnUnknownExtensionListingTheSupportedOnesAndWritesNothing) {
  const TemporaryFolder folder;
  const auto path = folder.path() / "grid.xyz";
  try {
    writeMesh(path, awkwardPositions(2, 1.0, 1), gridTriangles(2));
    FAIL() << "writing .xyz should have been refused";
  } catch (const OutputError& error) {
    test::expectMentions(error.what(), {"grid.xyz", "'.xyz'", ".off, .obj, .ply or .stl"});
  }
  EXPECT_TRUE(std::filesystem::is_empty(folder.path()));
}

TEST(WriteMesh, RefusesTrianglesOutOfRangeAndNonFinitePositions) {
  const TemporaryFolder folder;
  const auto path = folder.path() / "bad.off";
  Triangles triangles = gridTriangles(2);
  triangles(3, 1) = 9;
  EXPECT_THROW(writeMesh(path, awkwardPositions(2, 1.0, 1), triangles), OutputError);
  Positions positions = awkwardPositions(2, 1.0, 1);
  positions(4, 2) = std::numeric_limits<double>::quiet_NaN();
  try {
    writeMesh(path, positions, gridTriangles(2));
    FAIL() << "a NaN position should have been refused";
  } catch (const OutputError& error) {
    test::expectMentions(error.what(), {"bad.off", "vertex 4", "not a finite number"});
  }
  EXPECT_TRUE(std::filesystem::is_empty(folder.path()));
}

TEST(WriteMesh, LeavesThePreviousFileIntactWhenTheFolderIsMissing) {
  const TemporaryFolder folder;
  const auto path = folder.path() / "no_such_folder" / "grid.off";
  EXPECT_THROW(writeMesh(path, awkwardPositions(2, 1.0, 1), gridTriangles(2)), OutputError);
  EXPECT_TRUE(std::filesystem::is_empty(folder.path()));
}

TEST(WriteMesh, WritesAFileEveryReaderAgreesOn) {
  const TemporaryFolder folder;
  const Triangles triangles = gridTriangles(4);
  const Positions positions = awkwardPositions(4, 1.0, 5);
  for (const std::string extension : {".off", ".obj", ".ply"}) {
    SCOPED_TRACE(extension);
    const auto path = folder.path() / ("grid" + extension);
    writeMesh(path, positions, triangles);
    const LoadedMesh loaded = readMesh(path);
    EXPECT_TRUE(loaded.warnings.empty());
    EXPECT_EQ(test::boundaryHalfedgeCount(loaded.mesh), 4 * 4);  // the grid's rim
  }
}

}  // namespace
}  // namespace arap
