// The smoothed-rotations energy (CGAL's SRE_ARAP): against a dense reference of its iteration, the shapes it must
// hold, and what it is for: smoother rotations where a small handle bends the surface.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "arap/cotan_weights.h"
#include "arap/primitive_meshes.h"
#include "arap/solver.h"
#include "dense_global_step.h"
#include "test_meshes.h"

namespace arap {
namespace {

// Relative agreement expected between two exact solvers of the same well-conditioned system.
constexpr double kSolverAgreement = 1e-9;

SolverOptions smoothed(int iterations, double alpha = 0.02) {
  SolverOptions options;
  options.energy = Energy::SmoothedRotations;
  options.rotationSmoothness = alpha;
  options.acceleration = Acceleration::None;
  options.tolerance = 0;
  options.maxIterations = iterations;
  return options;
}

double areaOf(const MeshData& mesh) {
  double area = 0;
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    const Eigen::RowVector3d a = mesh.positions.row(mesh.triangles(f, 1)) - mesh.positions.row(mesh.triangles(f, 0));
    const Eigen::RowVector3d b = mesh.positions.row(mesh.triangles(f, 2)) - mesh.positions.row(mesh.triangles(f, 0));
    area += 0.5 * a.cross(b).norm();
  }
  return area;
}

// The smoothed-rotations iteration written out densely, from CGAL's SRE_ARAP: one Gauss–Seidel sweep over the
// vertices in order, R_i = the rotation closest to S_i = Σ_j w_ij e_ij e'_ijᵀ + (α·A/deg_i) Σ_j R_jᵀ with the latest
// R_j (the identity before the first sweep; in the plane for a flat mesh moved in its plane), then L x = b with
// b_i = Σ_j ½ w_ij (R_i + R_j)(p_i − p_j) and the constrained rows eliminated.
class DenseSmoothedReference {
 public:
  DenseSmoothedReference(const MeshData& mesh, const Constraints& c, double alpha)
      : mesh_(mesh),
        L_(laplacian(mesh.triangles, cornerWeights(mesh.positions, mesh.triangles, Weighting::Cotangent),
                     static_cast<int>(mesh.positions.rows()))),
        step_(L_, mesh, c),
        current_(step_.start()) {
    const auto n = static_cast<std::size_t>(mesh.positions.rows());
    neighbours_.resize(n);
    for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
      for (int k = 0; k < 3; ++k) {
        const int i = mesh.triangles(f, k), j = mesh.triangles(f, (k + 1) % 3);
        neighbours_[i].insert(j);
        neighbours_[j].insert(i);
      }
    }
    const double area = areaOf(mesh);
    for (std::size_t i = 0; i < n; ++i) pull_.push_back(alpha * area / static_cast<double>(neighbours_[i].size()));
    rotations_.assign(n, Eigen::Matrix3d::Identity());
  }

  const Positions& iterate() {
    const Positions& p = mesh_.positions;
    for (std::size_t i = 0; i < neighbours_.size(); ++i) {
      Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
      for (const int j : neighbours_[i]) {
        S += -L_(static_cast<Eigen::Index>(i), j) * (p.row(i) - p.row(j)).transpose() *
             (current_.row(i) - current_.row(j));
        S += pull_[i] * rotations_[j].transpose();
      }
      rotations_[i] = test::closestRotation(S, step_.inThePlaneZ());
    }
    const std::vector<int>& free = step_.freeVertices();
    Eigen::MatrixXd b(static_cast<Eigen::Index>(free.size()), 3);
    for (std::size_t a = 0; a < free.size(); ++a) {
      const int i = free[a];
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (const int j : neighbours_[i]) {
        sum += -0.5 * L_(i, j) * (rotations_[i] + rotations_[j]) * (p.row(i) - p.row(j)).transpose();
      }
      b.row(static_cast<Eigen::Index>(a)) = sum.transpose();
    }
    step_.solve(b, current_);
    return current_;
  }

 private:
  const MeshData& mesh_;
  Eigen::MatrixXd L_;
  test::DenseGlobalStep step_;
  std::vector<std::set<int>> neighbours_;
  std::vector<double> pull_;
  std::vector<Eigen::Matrix3d> rotations_;
  Positions current_;
};

TEST(SmoothedRotations, MatchesADenseReferenceIterationByIteration) {
  for (const auto& [name, mesh] : test::meshFamily()) {
    for (const double alpha : {0.02, 0.5}) {
      const double scale = boundingBoxDiagonal(mesh.positions);
      const Constraints c = test::bottomAndTurnedTop(mesh.positions, 70, Eigen::Vector3d(0.2, -0.1, 0) * scale);
      DenseSmoothedReference reference(mesh, c, alpha);
      ArapSolver solver(mesh.positions, mesh.triangles, smoothed(8, alpha));
      solver.setConstraints(c);
      solver.solve([&](int iteration, const IterationStats&, const Positions& positions) {
        EXPECT_LT((positions - reference.iterate()).cwiseAbs().maxCoeff(), kSolverAgreement * scale)
            << name << " alpha " << alpha << " iteration " << iteration;
        return true;
      });
    }
  }
}

// With no pull the rotations are the spokes' own.
TEST(SmoothedRotations, WithoutSmoothnessIsTheSpokesEnergy) {
  for (const auto& [name, mesh] : test::meshFamily()) {
    const double scale = boundingBoxDiagonal(mesh.positions);
    const Constraints c = test::bottomAndTurnedTop(mesh.positions, 50, Eigen::Vector3d(0.1, 0.1, 0) * scale);
    Positions shapes[2];
    for (const Energy energy : {Energy::SmoothedRotations, Energy::Spokes}) {
      SolverOptions options = smoothed(12, 0.0);
      options.energy = energy;
      deform(mesh.positions, mesh.triangles, c, options, shapes[energy == Energy::Spokes ? 1 : 0]);
    }
    EXPECT_LT((shapes[0] - shapes[1]).cwiseAbs().maxCoeff(), 1e-12 * scale) << name;
  }
}

TEST(SmoothedRotations, HoldsTheRestPoseAndATranslationWithZeroEnergy) {
  for (const auto& [name, mesh] : test::meshFamily()) {
    const double scale = boundingBoxDiagonal(mesh.positions);
    for (const bool atRest : {true, false}) {
      Constraints c = test::bottomAndTurnedTop(mesh.positions, 0, Eigen::Vector3d::Zero());
      const Eigen::Vector3d shift =
          atRest ? Eigen::Vector3d(0, 0, 0) : Eigen::Vector3d(Eigen::Vector3d(1, -2, 0.5) * scale);
      if (!atRest) {
        c.handles[0].motion.translation = shift;
        c.handles[0].vertices.insert(c.handles[0].vertices.end(), c.stable.begin(), c.stable.end());
        c.stable.clear();
      }
      const Positions expected = mesh.positions.rowwise() + shift.transpose();
      const test::HeldShape held = test::solveFrom(mesh, c, smoothed(5), expected);
      EXPECT_LT(held.largestMove, 1e-12 * scale) << name;
      EXPECT_LT(held.lastEnergy, 1e-20 * scale * scale) << name;
      EXPECT_LT(held.energyOfShape, 1e-20 * scale * scale) << name;
    }
  }
}

// A rigid motion of the whole shape is its minimum too: energy() settles the rotations on it.
TEST(SmoothedRotations, TheEnergyOfARigidMotionIsZero) {
  for (const auto& [name, mesh] : test::meshFamily()) {
    const double scale = boundingBoxDiagonal(mesh.positions);
    const Eigen::Matrix3d R = HandleMotion::rotationAboutAxis(Eigen::Vector3d(1, 2, 3).normalized(), 40);
    const Positions moved = mesh.positions * R.transpose();
    ArapSolver solver(mesh.positions, mesh.triangles, smoothed(1));
    EXPECT_LT(solver.energy(moved), 1e-16 * scale * scale) << name;
    for (const Eigen::Matrix3d& fitted : solver.fittedRotations(moved)) {
      EXPECT_LT((fitted - R).cwiseAbs().maxCoeff(), 1e-6) << name;
    }
  }
}

TEST(SmoothedRotations, ScaledMeshGivesTheScaledResult) {
  const MeshData box = makeBox({1, 2, 1}, {3, 6, 3});
  Positions reference;
  const Constraints unit = test::bottomAndTurnedTop(box.positions, 60, {0.5, -0.5, 0.2});
  deform(box.positions, box.triangles, unit, smoothed(20), reference);
  for (const double scale : {1e-6, 1e6}) {
    Constraints scaled = unit;
    scaled.handles[0].motion.translation *= scale;
    Positions result;
    deform(box.positions * scale, box.triangles, scaled, smoothed(20), result);
    EXPECT_LT((result / scale - reference).cwiseAbs().maxCoeff(), 1e-9) << "scale " << scale;
  }
}

// What the energy is for: pulled by one vertex, a surface bends smoothly instead of in creases. Measured on the
// settled shape by its own rotations (those the spokes fit to it): at CGAL's α they vary from vertex to vertex
// markedly less than under the spokes energy (on this sphere, by a third). A very large α tends to one rotation for
// all, the identity here, that is to Laplacian editing, which is not smooth either.
TEST(SmoothedRotations, AOneVertexHandleBendsTheSurfaceWithSmootherRotations) {
  const MeshData sphere = makeIcosphere(3);
  const double scale = boundingBoxDiagonal(sphere.positions);
  Eigen::Index top = 0;
  sphere.positions.col(2).maxCoeff(&top);
  Constraints c;
  for (int v = 0; v < sphere.positions.rows(); ++v) {
    if (sphere.positions(v, 2) < -0.5 * sphere.positions.col(2).maxCoeff()) c.stable.push_back(v);
  }
  HandleGroup handle;
  handle.vertices = {static_cast<int>(top)};
  handle.motion.translation = Eigen::Vector3d(0, 0, 0.05 * scale);
  c.handles.push_back(handle);
  double roughness[2] = {0, 0};
  for (const double alpha : {0.0, 0.02}) {
    SolverOptions options = smoothed(20000, alpha);
    options.tolerance = 1e-7;
    ArapSolver solver(sphere.positions, sphere.triangles, options);
    solver.setConstraints(c);
    ASSERT_TRUE(solver.solve().converged) << "alpha " << alpha;
    SolverOptions spokes;
    spokes.energy = Energy::Spokes;
    const std::vector<Eigen::Matrix3d> R =
        fitVertexRotations(sphere.positions, sphere.triangles, solver.positions(), spokes);
    for (Eigen::Index f = 0; f < sphere.triangles.rows(); ++f) {
      for (int k = 0; k < 3; ++k) {  // Each edge twice, once from each of its triangles.
        roughness[alpha > 0] += (R[sphere.triangles(f, k)] - R[sphere.triangles(f, (k + 1) % 3)]).squaredNorm();
      }
    }
  }
  EXPECT_LT(roughness[1], 0.8 * roughness[0]);
}

// The largest change, from `rest` to `deformed`, of the angle between the two triangles of an edge one to four
// rings of edges away from `handle` (the edges whose nearer end is that far), in degrees.
double largestFoldNear(const MeshData& mesh, const Positions& deformed, const std::vector<int>& handle) {
  const auto n = static_cast<int>(mesh.positions.rows());
  std::vector<std::vector<int>> neighbours(n);
  std::map<std::pair<int, int>, std::vector<int>> edgeFaces;
  for (int f = 0; f < mesh.triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles(f, k), b = mesh.triangles(f, (k + 1) % 3);
      neighbours[a].push_back(b);
      edgeFaces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  }
  std::vector<int> ring(n, -1);
  std::vector<int> front = handle;
  for (const int v : handle) ring[v] = 0;
  for (int r = 1; !front.empty(); ++r) {
    std::vector<int> next;
    for (const int v : front) {
      for (const int w : neighbours[v]) {
        if (ring[w] < 0) {
          ring[w] = r;
          next.push_back(w);
        }
      }
    }
    front = next;
  }
  const auto normal = [&](const Positions& p, int f) {
    const Eigen::Vector3d a = p.row(mesh.triangles(f, 0)), b = p.row(mesh.triangles(f, 1)),
                          c = p.row(mesh.triangles(f, 2));
    return Eigen::Vector3d((b - a).cross(c - a).normalized());
  };
  double largest = 0;
  for (const auto& [edge, faces] : edgeFaces) {
    const int nearer = std::min(ring[edge.first], ring[edge.second]);
    if (faces.size() != 2 || nearer < 1 || nearer > 4) continue;
    const auto angle = [&](const Positions& p) {
      return std::acos(std::clamp(normal(p, faces[0]).dot(normal(p, faces[1])), -1.0, 1.0));
    };
    largest = std::max(largest, std::abs(angle(deformed) - angle(mesh.positions)) * 180 / M_PI);
  }
  return largest;
}

// What docs/images/crease.png shows: a small handle (a vertex and its ring) turned a quarter turn about the normal
// twists spokes-and-rims' surface around it into a spiral of creases, and the pull of the smoothed rotations keeps it
// smooth there (it folds the triangles touching the handle instead). Settled shapes, both.
TEST(SmoothedRotations, ASmallHandleTurnedFarCreasesTheSurfaceWithoutThePull) {
  const MeshData sphere = makeIcosphere(4);
  Eigen::Index top = 0;
  const double highest = sphere.positions.col(2).maxCoeff(&top);
  const double lowest = sphere.positions.col(2).minCoeff();
  Constraints c;
  HandleGroup handle;
  handle.vertices.push_back(static_cast<int>(top));
  for (int f = 0; f < sphere.triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (sphere.triangles(f, k) == top) handle.vertices.push_back(sphere.triangles(f, (k + 1) % 3));
    }
  }
  for (int v = 0; v < sphere.positions.rows(); ++v) {
    if (sphere.positions(v, 2) < lowest + 0.1 * (highest - lowest)) c.stable.push_back(v);
  }
  handle.motion.linear = HandleMotion::rotationAboutAxis(Eigen::Vector3d::UnitZ(), 90);
  c.handles.push_back(handle);
  double fold[2] = {0, 0};
  for (const bool pulled : {false, true}) {
    SolverOptions options = SolverOptions{};
    if (pulled) options.energy = Energy::SmoothedRotations;
    options.tolerance = 1e-6;
    ArapSolver solver(sphere.positions, sphere.triangles, options);
    solver.setConstraints(c);
    ASSERT_TRUE(solver.solve().converged) << (pulled ? "smoothed rotations" : "spokes-and-rims");
    fold[pulled] = largestFoldNear(sphere, solver.positions(), handle.vertices);
  }
  EXPECT_GT(fold[0], 12.0) << "spokes-and-rims";
  EXPECT_LT(fold[1], 5.0) << "smoothed rotations";
}

// The default acceleration (Anderson's, for this energy) settles where the plain iteration settles, in a fraction
// of its iterations, and says nothing about it.
TEST(SmoothedRotations, TheAccelerationSettlesOnThePlainIterationsShape) {
  const MeshData bar = makeBox({1, 5, 1}, {4, 20, 4});
  const Constraints c = test::bottomAndTurnedTop(bar.positions, 60, {0.5, 0, 0});
  const double diagonal = boundingBoxDiagonal(bar.positions);
  SolverOptions plainOptions = smoothed(100000);
  plainOptions.tolerance = 1e-9;
  ArapSolver plain(bar.positions, bar.triangles, plainOptions);
  plain.setConstraints(c);
  const SolveReport settled = plain.solve();
  ASSERT_TRUE(settled.converged);
  plainOptions.tolerance = 1e-6;
  ArapSolver plainToTolerance(bar.positions, bar.triangles, plainOptions);
  plainToTolerance.setConstraints(c);
  const int plainIterations = plainToTolerance.solve().iterations;
  for (const Acceleration acceleration : {Acceleration::Lbfgs, Acceleration::Anderson}) {
    for (const double tolerance : {1e-4, 1e-6}) {
      SCOPED_TRACE(std::string(toString(acceleration)) + " at " + std::to_string(tolerance));
      SolverOptions options = smoothed(100000);
      options.acceleration = acceleration;
      options.tolerance = tolerance;
      ArapSolver accelerated(bar.positions, bar.triangles, options);
      accelerated.setConstraints(c);
      EXPECT_TRUE(accelerated.warnings().empty());
      const SolveReport report = accelerated.solve();
      ASSERT_TRUE(report.converged);
      EXPECT_LE(test::largestDistance(accelerated.positions(), plain.positions()), 2 * tolerance * diagonal);
      const auto mixed = std::count_if(report.perIteration.begin(), report.perIteration.end(),
                                       [](const IterationStats& stats) { return !stats.plainStep; });
      EXPECT_GT(mixed, report.iterations / 2);
      if (tolerance == 1e-6) EXPECT_LE(report.iterations * 5, plainIterations) << plainIterations;
    }
  }
}

// With a region, CGAL's region of interest, the rotations are those of the region and its neighbours, and nothing
// outside the region moves.
TEST(SmoothedRotations, ARegionKeepsItsOutsideInPlace) {
  const MeshData bar = makeBox({1, 5, 1}, {4, 20, 4});
  Constraints c = test::bottomAndTurnedTop(bar.positions, 30, {0.5, 0, 0});
  c.stable.clear();
  std::vector<int> region = c.handles[0].vertices;
  for (int v = 0; v < bar.positions.rows(); ++v) {
    if (bar.positions(v, 1) > 2.5 && bar.positions(v, 1) < 4.5) region.push_back(v);
  }
  c.region = region;
  ArapSolver solver(bar.positions, bar.triangles, smoothed(30));
  solver.setConstraints(c);
  EXPECT_LT(solver.domainVertexCount(), bar.positions.rows());
  solver.solve();
  std::vector<char> inside(static_cast<std::size_t>(bar.positions.rows()), 0);
  for (const int v : region) inside[v] = 1;
  double movedInside = 0;
  for (int v = 0; v < bar.positions.rows(); ++v) {
    const double moved = (solver.positions().row(v) - bar.positions.row(v)).norm();
    if (!inside[v]) EXPECT_EQ(moved, 0.0) << "vertex " << v;
    if (inside[v]) movedInside = std::max(movedInside, moved);
  }
  EXPECT_GT(movedInside, 0.1);
}

}  // namespace
}  // namespace arap
