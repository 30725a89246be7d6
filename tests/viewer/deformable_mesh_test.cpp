// The mesh a viewer session edits: a surface, or a volume drawn, picked and solved through its boundary and
// tetrahedra, and grown by rings through its inside.

#include "arap/deformable_mesh.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <set>

#include "arap/errors.h"
#include "arap/primitive_meshes.h"
#include "vertex_selection.h"

namespace arap::viewer {
namespace {

constexpr double kRoundTripTolerance = 1e-12;  // The writer prints the shortest digits that read back exactly.

// An n x n x n block of unit cubes, six tetrahedra each: (n + 1)^3 vertices, the inner ones in no boundary face.
VolumeDocument cubeBlock(int n) {
  const VolumeData block = makeTetrahedralBox(Eigen::Vector3d::Constant(n), Eigen::Vector3i::Constant(n));
  VolumeDocument volume;
  volume.positions = block.positions;
  volume.tetrahedra = block.tetrahedra;
  return volume;
}

std::filesystem::path scratch(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() / "arap_deformable_mesh_test";
  std::filesystem::create_directories(folder);
  return folder / name;
}

TEST(DeformableMesh, DrawsAVolumeByItsBoundaryOverTheWholePositionArray) {
  for (const int n : {1, 2, 3}) {
    const VolumeDocument volume = cubeBlock(n);
    const DeformableMesh mesh(volume);
    EXPECT_TRUE(mesh.isVolume());
    EXPECT_EQ(mesh.positions(), volume.positions);
    EXPECT_EQ(mesh.triangles(), boundaryTriangles(volume.tetrahedra));
    EXPECT_EQ(mesh.triangles().rows(), 12 * n * n);  // Two triangles per unit square of the six sides.
    std::set<int> drawn(mesh.triangles().data(), mesh.triangles().data() + mesh.triangles().size());
    const int side = n + 1;
    EXPECT_EQ(static_cast<int>(drawn.size()), side * side * side - (n - 1) * (n - 1) * (n - 1));
    EXPECT_EQ(mesh.statistics(),
              "vertices " + std::to_string(side * side * side) + ", tetrahedra " + std::to_string(6 * n * n * n));
    ASSERT_TRUE(std::holds_alternative<Tetrahedra>(mesh.elements()));
    EXPECT_EQ(std::get<Tetrahedra>(mesh.elements()), volume.tetrahedra);
    EXPECT_EQ(mesh.outputExtension(), ".mesh");
  }
}

TEST(DeformableMesh, ARegionGrownByRingsReachesAVolumesInterior) {
  const DeformableMesh mesh(cubeBlock(2));
  const int centre = 1 + 3 * (1 + 3 * 1);
  const int vertexCount = static_cast<int>(mesh.positions().rows());
  const VertexAdjacency surface = VertexAdjacency::fromTriangles(mesh.triangles(), vertexCount);
  const VertexAdjacency edges = VertexAdjacency::fromTriangles(mesh.edgeTriangles(), vertexCount);
  EXPECT_TRUE(surface.neighbours[centre].empty());             // Not drawn.
  const std::vector<int> grown = grownByRings({0}, edges, 3);  // Three edges reach the opposite corner.
  EXPECT_EQ(static_cast<int>(grown.size()), vertexCount);
  EXPECT_TRUE(std::binary_search(grown.begin(), grown.end(), centre));
}

TEST(DeformableMesh, DescribesASurfaceByItsFaces) {
  const MeshData box = makeBox({1, 4, 1}, {1, 2, 1});
  const DeformableMesh mesh(fromTriangles(box.positions, box.triangles));
  EXPECT_FALSE(mesh.isVolume());
  EXPECT_EQ(mesh.volume(), nullptr);
  EXPECT_EQ(mesh.triangles(), box.triangles);
  EXPECT_EQ(mesh.edgeTriangles(), box.triangles);
  EXPECT_EQ(mesh.statistics(),
            "vertices " + std::to_string(box.positions.rows()) + ", faces " + std::to_string(box.triangles.rows()));
  ASSERT_TRUE(std::holds_alternative<Triangles>(mesh.elements()));
  EXPECT_FALSE(mesh.makeSolver(box.positions, SolverOptions{}).isVolume());
}

TEST(DeformableMesh, SolvesAVolumeOnItsTetrahedraAndRefusesTheSmoothedRotations) {
  const VolumeDocument volume = cubeBlock(2);
  const DeformableMesh mesh(volume);
  const ArapSolver solver = mesh.makeSolver(volume.positions, SolverOptions{});
  EXPECT_TRUE(solver.isVolume());
  EXPECT_EQ(solver.tetrahedra(), volume.tetrahedra);
  SolverOptions smoothed;
  smoothed.energy = Energy::SmoothedRotations;
  EXPECT_THROW(mesh.makeSolver(volume.positions, smoothed), InputError);
}

TEST(DeformableMesh, SavesAVolumeAsAVolumeAndRefusesASurfaceFormat) {
  const VolumeDocument volume = cubeBlock(2);
  const DeformableMesh mesh(volume);
  Positions deformed = volume.positions;
  deformed.col(0) *= 1.5;
  deformed(13, 1) += 0.25;  // The centre, which is not drawn, is saved too.
  const std::filesystem::path path = scratch("block.mesh");
  EXPECT_TRUE(mesh.write(path, deformed, SolverOptions{}).empty());
  const LoadedVolume back = readVolumeMesh(path);
  EXPECT_LT((back.mesh.positions - deformed).cwiseAbs().maxCoeff(), kRoundTripTolerance);
  EXPECT_EQ(back.mesh.tetrahedra, volume.tetrahedra);

  const std::filesystem::path surface = scratch("block.off");
  std::filesystem::remove(surface);
  try {
    mesh.write(surface, deformed, SolverOptions{});
    FAIL() << "a volume was written to " << surface;
  } catch (const OutputError& error) {
    EXPECT_NE(std::string(error.what()).find(surface.string()), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find(".mesh, .msh, .node or .ele"), std::string::npos) << error.what();
  }
  EXPECT_FALSE(std::filesystem::exists(surface));
  EXPECT_THROW(mesh.checkOutputPath(surface), OutputError);
  EXPECT_NO_THROW(mesh.checkOutputPath(scratch("block.msh")));
}

TEST(DeformableMesh, ReadsAVolumeByItsExtension) {
  std::vector<std::string> messages;
  const DeformableMesh bar =
      DeformableMesh::read(std::string(ARAP_TEST_DATA_DIR) + "/../../data/bar_volume.mesh", messages, messages);
  ASSERT_TRUE(bar.isVolume());
  EXPECT_EQ(bar.positions().rows(), 525);
  EXPECT_EQ(bar.volume()->tetrahedronCount(), 1920);
  EXPECT_EQ(bar.statistics(), "vertices 525, tetrahedra 1920");
  // 30 x 150 x 30 in 5 x 21 x 5 vertices: 2 (4 x 20 x 2 + 4 x 4) squares of two triangles each.
  EXPECT_EQ(bar.triangles().rows(), 2 * 2 * (4 * 20 * 2 + 4 * 4));
}

}  // namespace
}  // namespace arap::viewer
