// The region of interest and the solve's domain: vertices outside the region never move, a region is the same
// problem as its outside written as fixed, and the solver's work follows the part of the mesh that can move.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "arap/errors.h"
#include "arap/primitive_meshes.h"
#include "arap/solver.h"
#include "solver_domain.h"
#include "test_meshes.h"

namespace arap {
namespace {

using test::largestDistance;

// A 1 × 5 × 1 bar whose region is its top `share` (along y): the region's lowest tenth is pinned where it is and its
// top cap turned about y and pushed along x.
struct BarProblem {
  MeshData mesh;
  Constraints constraints;  // With the region.
  std::vector<int> outside;
};

BarProblem topOfBar(int cells, double share) {
  BarProblem problem{makeBox({1, 5, 1}, {cells, 5 * cells, cells}), {}, {}};
  const Positions& p = problem.mesh.positions;
  const double bottom = 5 * (1 - share);
  std::vector<int> region;
  HandleGroup top;
  for (int v = 0; v < p.rows(); ++v) {
    if (p(v, 1) < bottom - 1e-9) {
      problem.outside.push_back(v);
      continue;
    }
    region.push_back(v);
    if (p(v, 1) <= bottom + 0.1 * 5 * share) problem.constraints.stable.push_back(v);
    if (p(v, 1) >= 5 - 1e-9) top.vertices.push_back(v);
  }
  top.motion.linear = HandleMotion::rotationAboutAxis({0, 1, 0}, 40);
  top.motion.translation = {0.6, 0, 0};
  problem.constraints.handles.push_back(top);
  problem.constraints.region = region;
  return problem;
}

SolverOptions fixedIterations(int iterations, Acceleration acceleration) {
  SolverOptions options;
  options.maxIterations = iterations;
  options.tolerance = 0;
  options.acceleration = acceleration;
  return options;
}

TEST(Region, VerticesOutsideItStayBitForBitWhereTheyWere) {
  BarProblem problem = topOfBar(6, 0.3);
  // A deformation first, with the whole bar free, so that "where they were" is not the rest pose.
  Constraints whole;
  whole.stable = problem.constraints.stable;
  for (const int v : problem.outside) {
    if (problem.mesh.positions(v, 1) < 0.1) whole.stable.push_back(v);
  }
  whole.handles = problem.constraints.handles;
  ArapSolver solver(problem.mesh.positions, problem.mesh.triangles, fixedIterations(20, Acceleration::Lbfgs));
  solver.setConstraints(whole);
  solver.solve();
  const Positions before = solver.positions();

  problem.constraints.stable.clear();  // Pins are no longer needed: the outside holds the region's bottom.
  problem.constraints.handles[0].motion.translation = {1.2, 0, 0};
  problem.constraints.handles[0].startPositions.clear();
  solver.setConstraints(problem.constraints);
  solver.solve();
  const Positions& after = solver.positions();
  for (const int v : problem.outside) {
    ASSERT_TRUE(after.row(v) == before.row(v)) << "vertex " << v << " is outside the region but moved";
  }
  // And the region did move.
  EXPECT_GT(largestDistance(after, before), 0.1);
}

TEST(Region, IsTheSameProblemAsItsOutsideWrittenAsFixed) {
  for (const Acceleration acceleration : {Acceleration::None, Acceleration::Lbfgs}) {
    for (const Energy energy : {Energy::Spokes, Energy::SpokesAndRims, Energy::Elements}) {
      const BarProblem problem = topOfBar(6, 0.3);
      Constraints fixedOutside = problem.constraints;
      fixedOutside.region.reset();
      fixedOutside.stable.insert(fixedOutside.stable.end(), problem.outside.begin(), problem.outside.end());
      SolverOptions options = fixedIterations(25, acceleration);
      options.energy = energy;
      ArapSolver withRegion(problem.mesh.positions, problem.mesh.triangles, options);
      withRegion.setConstraints(problem.constraints);
      const SolveReport regionReport = withRegion.solve();
      ArapSolver withFixed(problem.mesh.positions, problem.mesh.triangles, options);
      withFixed.setConstraints(fixedOutside);
      const SolveReport fixedReport = withFixed.solve();
      const std::string what = std::string(toString(acceleration)) + " " + std::string(toString(energy));
      const double diagonal = boundingBoxDiagonal(problem.mesh.positions);
      EXPECT_LE(largestDistance(withRegion.positions(), withFixed.positions()), 1e-9 * diagonal) << what;
      EXPECT_GT(largestDistance(withRegion.positions(), problem.mesh.positions), 0.05 * diagonal) << what;
      // Both spellings work on the same part of the mesh: the fixed vertices away from the region cost nothing.
      EXPECT_EQ(withRegion.domainVertexCount(), withFixed.domainVertexCount()) << what;
      EXPECT_EQ(withRegion.freeVertexCount(), withFixed.freeVertexCount()) << what;
      ASSERT_EQ(regionReport.perIteration.size(), fixedReport.perIteration.size()) << what;
      for (std::size_t k = 0; k < regionReport.perIteration.size(); ++k) {
        EXPECT_NEAR(regionReport.perIteration[k].energy, fixedReport.perIteration[k].energy,
                    1e-9 * fixedReport.perIteration[k].energy)
            << what << " iteration " << k + 1;
      }
    }
  }
}

TEST(Region, TheSolveWorksOnTheRegionAndOneRingAroundItOnly) {
  const BarProblem problem = topOfBar(10, 0.2);
  ArapSolver solver(problem.mesh.positions, problem.mesh.triangles);
  solver.setConstraints(problem.constraints);
  const auto regionSize = static_cast<int>(problem.constraints.region->size());
  const auto vertexCount = static_cast<int>(problem.mesh.positions.rows());
  // The cells of the region's vertices and their neighbours, and those cells' corners: at most two rings of the box's
  // cross-section (4 × 10 vertices around) past the region (less inside the handle's cap, whose cells are fixed).
  EXPECT_GT(solver.domainVertexCount(), solver.freeVertexCount() + 40);
  EXPECT_LE(solver.domainVertexCount(), regionSize + 2 * 40);
  EXPECT_LT(solver.domainVertexCount(), vertexCount / 3);
}

// The domain, found by sorting what a few movable vertices reach or by scanning the mesh when they are many, is by
// definition: the cells are the movable vertices and the corners of their triangles, the triangles every one with a
// corner among the cells, the ring their other corners; each sorted.
TEST(SolveDomain, IsTheMovableVerticesCellsTheirTrianglesAndTheirRing) {
  const MeshData bar = makeBox({1, 5, 1}, {6, 30, 6});
  const Positions& p = bar.positions;
  const auto vertexCount = static_cast<int>(p.rows());
  const Elements elements = bar.triangles;
  const CompressedRows vertexElements = incidentElements(elements, vertexCount);
  std::vector<char> mark(static_cast<std::size_t>(vertexCount), 0);
  for (const double share : {0.0, 0.02, 0.1, 0.3, 0.6, 1.0}) {
    std::vector<int> movable;
    for (int v = 0; v < vertexCount; ++v) {
      if (p(v, 1) >= 5 * (1 - share) - 1e-9 && share > 0) movable.push_back(v);
    }
    std::vector<char> isCell(static_cast<std::size_t>(vertexCount), 0);
    for (Eigen::Index f = 0; f < bar.triangles.rows(); ++f) {
      for (int k = 0; k < 3; ++k) {
        if (!std::binary_search(movable.begin(), movable.end(), bar.triangles(f, k))) continue;
        for (int m = 0; m < 3; ++m) isCell[bar.triangles(f, m)] = 1;
      }
    }
    for (const int v : movable) isCell[v] = 1;
    SolveDomain expected;
    std::vector<char> isRing(static_cast<std::size_t>(vertexCount), 0);
    for (Eigen::Index f = 0; f < bar.triangles.rows(); ++f) {
      if (!isCell[bar.triangles(f, 0)] && !isCell[bar.triangles(f, 1)] && !isCell[bar.triangles(f, 2)]) continue;
      expected.elements.push_back(static_cast<int>(f));
      for (int k = 0; k < 3; ++k) {
        if (!isCell[bar.triangles(f, k)]) isRing[bar.triangles(f, k)] = 1;
      }
    }
    for (int v = 0; v < vertexCount; ++v) {
      if (isCell[v]) expected.cells.push_back(v);
      if (isRing[v]) expected.ring.push_back(v);
    }
    const SolveDomain domain = findSolveDomain(movable, elements, vertexElements, mark);
    EXPECT_EQ(domain.cells, expected.cells) << "share " << share;
    EXPECT_EQ(domain.elements, expected.elements) << "share " << share;
    EXPECT_EQ(domain.ring, expected.ring) << "share " << share;
    EXPECT_EQ(std::count(mark.begin(), mark.end(), 0), vertexCount) << "share " << share << ": the marks are left set";
  }
}

// With the constrained vertices at a rigid motion of their rest positions (here: at rest, or all moved by one
// motion), the cells the solver leaves out have zero energy, so its energy is the whole mesh's.
TEST(Region, TheEnergyOfTheCellsLeftOutIsZeroWhenTheConstrainedVerticesMoveRigidly) {
  for (const Energy energy : {Energy::Spokes, Energy::SpokesAndRims, Energy::Elements}) {
    MeshData bar = makeBox({1, 5, 1}, {4, 20, 4});
    Constraints constraints;
    HandleGroup top;
    for (int v = 0; v < bar.positions.rows(); ++v) {
      if (bar.positions(v, 1) <= 1.0) constraints.stable.push_back(v);  // Many cells wholly stable.
      if (bar.positions(v, 1) >= 4.0) top.vertices.push_back(v);        // Many cells wholly in the handle.
    }
    top.motion.linear = HandleMotion::rotationAboutAxis({0, 0, 1}, 30);
    top.motion.translation = {1, 0, 0};
    constraints.handles.push_back(top);
    SolverOptions options = fixedIterations(8, Acceleration::None);
    options.energy = energy;
    ArapSolver solver(bar.positions, bar.triangles, options);
    solver.setConstraints(constraints);
    EXPECT_LT(solver.domainVertexCount(), bar.positions.rows()) << "no cell was left out";
    const SolveReport report = solver.solve();
    const double whole = solver.energy(solver.positions());
    EXPECT_NEAR(report.perIteration.back().energy, whole, 1e-9 * whole) << toString(energy);
  }
}

TEST(Region, RefusesAConstrainedVertexOutsideItAndAnIdOutOfRange) {
  BarProblem problem = topOfBar(4, 0.3);
  ArapSolver solver(problem.mesh.positions, problem.mesh.triangles);
  Constraints outsidePin = problem.constraints;
  outsidePin.stable.push_back(problem.outside.front());
  try {
    solver.setConstraints(outsidePin, "scene.json");
    FAIL() << "a stable vertex outside the region was accepted";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("scene.json: the stable set lists vertex " + std::to_string(problem.outside.front()) +
                           ", which is outside the region"),
              std::string::npos)
        << message;
  }
  Constraints outsideHandle = problem.constraints;
  outsideHandle.handles[0].vertices.push_back(problem.outside.back());
  EXPECT_THROW(solver.setConstraints(outsideHandle), InputError);
  Constraints outOfRange = problem.constraints;
  outOfRange.region->push_back(static_cast<int>(problem.mesh.positions.rows()));
  EXPECT_THROW(solver.setConstraints(outOfRange), InputError);
  // The refusals changed nothing: the region's problem still solves.
  solver.setConstraints(problem.constraints);
  EXPECT_GT(solver.solve().iterations, 0);
}

TEST(Region, AHandleDraggedInsideARegionOnlyChangesTargets) {
  BarProblem problem = topOfBar(6, 0.3);
  ArapSolver solver(problem.mesh.positions, problem.mesh.triangles);
  solver.setConstraints(problem.constraints);
  solver.solve();
  const double weightsMs = solver.precomputeTimings().weightsMs;
  problem.constraints.handles[0].motion.translation = {0.9, 0, 0};
  solver.setConstraints(problem.constraints);
  solver.solve();
  EXPECT_EQ(solver.precomputeTimings().factorizations, 1) << "moving a handle must not refactor";
  EXPECT_EQ(solver.precomputeTimings().weightsMs, weightsMs) << "moving a handle must not rebuild the domain";
}

}  // namespace
}  // namespace arap
