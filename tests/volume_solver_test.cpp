// The solver on tetrahedral meshes: the volume's cotangent weights, each energy's iteration against a dense
// reference written from its definition, and the shapes a solver must hold.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "arap/cotan_weights.h"
#include "arap/errors.h"
#include "arap/primitive_meshes.h"
#include "arap/solver.h"
#include "dense_global_step.h"
#include "test_meshes.h"

namespace arap {
namespace {

// Relative agreement expected between two exact solvers of the same well-conditioned system.
constexpr double kSolverAgreement = 1e-9;

// A solid bar of 3 × 8 × 3 cubes, six tetrahedra each, its inner vertices moved at random by up to a fifth of a
// cube, so that no weight is special.
VolumeData jitteredBar() {
  VolumeData bar = makeTetrahedralBox({3, 8, 3}, {3, 8, 3});
  std::mt19937 random(11);
  std::uniform_real_distribution<double> offset(-0.2, 0.2);
  for (Eigen::Index v = 0; v < bar.positions.rows(); ++v) {
    const Eigen::RowVector3d p = bar.positions.row(v);
    const bool inside = p.x() > 0 && p.x() < 3 && p.y() > 0 && p.y() < 8 && p.z() > 0 && p.z() < 3;
    if (!inside) continue;
    for (int axis = 0; axis < 3; ++axis) bar.positions(v, axis) += offset(random);
  }
  return bar;
}

// The bar as a MeshData for DenseGlobalStep, which reads its positions only.
MeshData positionsOf(const VolumeData& volume) { return {volume.positions, Triangles()}; }

SolverOptions plain(Energy energy, int iterations) {
  SolverOptions options;
  options.energy = energy;
  options.acceleration = Acceleration::None;
  options.tolerance = 0;
  options.maxIterations = iterations;
  return options;
}

double signedVolume(const Positions& p, const Eigen::RowVector4i& t) {
  const Eigen::RowVector3d a = p.row(t(1)) - p.row(t(0)), b = p.row(t(2)) - p.row(t(0)), c = p.row(t(3)) - p.row(t(0));
  return a.cross(b).dot(c) / 6;
}

TEST(TetrahedronWeights, AreLibiglsCotangentEntriesOnTwoKnownTetrahedra) {
  // libigl 2.6.3's cotmatrix_entries of these two tetrahedra: the corner one has three right dihedral angles.
  Positions p(5, 3);
  p << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1;
  Tetrahedra t(2, 4);
  t << 0, 1, 2, 3, 1, 2, 3, 4;
  ASSERT_GT(signedVolume(p, t.row(1)), 0);
  const Eigen::MatrixXd w = tetrahedronEdgeWeights(p, t, Weighting::Cotangent);
  Eigen::Matrix<double, 2, 6> expected;
  expected << 0, 1.0 / 6, 1.0 / 6, 1.0 / 6, 0, 0, 1.0 / 12, 1.0 / 12, 1.0 / 12, 1.0 / 12, 1.0 / 12, 1.0 / 12;
  EXPECT_LT((w - expected).cwiseAbs().maxCoeff(), 1e-15) << w;
  // Turned over (two corners swapped, the edges renumbered with them), the weights are the same edges'.
  Tetrahedra turned = t;
  turned.row(0) << 0, 2, 1, 3;
  const Eigen::MatrixXd u = tetrahedronEdgeWeights(p, turned, Weighting::Cotangent);
  EXPECT_NEAR(u(0, 2), w(0, 2), 1e-15);  // Edge (0, 1) is (0, 2) turned.
  EXPECT_NEAR(u(0, 1), w(0, 2), 1e-15);  // Edge (2, 0) of the turned one is (1, 0).
}

TEST(TetrahedronWeights, ScaleWithTheMeshAndClampAndUniformAsForTriangles) {
  const VolumeData bar = jitteredBar();
  const Eigen::MatrixXd w = tetrahedronEdgeWeights(bar.positions, bar.tetrahedra, Weighting::Cotangent);
  ASSERT_TRUE(w.allFinite());
  EXPECT_LT(w.minCoeff(), 0);  // Obtuse dihedral angles: the cotangent weights keep their sign, as libigl's.
  const Eigen::MatrixXd scaled = tetrahedronEdgeWeights(bar.positions * 1e3, bar.tetrahedra, Weighting::Cotangent);
  EXPECT_LT((scaled / 1e3 - w).cwiseAbs().maxCoeff(), 1e-12 * w.cwiseAbs().maxCoeff());
  EXPECT_EQ(tetrahedronEdgeWeights(bar.positions, bar.tetrahedra, Weighting::Clamped), w.cwiseMax(0.0));
  const Eigen::MatrixXd uniform = tetrahedronEdgeWeights(bar.positions, bar.tetrahedra, Weighting::Uniform);
  const Eigen::MatrixXd L(laplacian(Eigen::MatrixXi(bar.tetrahedra), uniform, static_cast<int>(bar.positions.rows())));
  for (Eigen::Index i = 0; i < L.rows(); ++i) {
    for (Eigen::Index j = 0; j < L.cols(); ++j) {
      if (i != j) EXPECT_TRUE(L(i, j) == 0 || std::abs(L(i, j) + 1) < 1e-12) << i << " " << j;
    }
  }
}

TEST(TetrahedronWeights, AFlatTetrahedronStaysFiniteAndItsStiffnessSemidefinite) {
  Positions p(4, 3);
  p << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, 0;  // All four in the plane z = 0.
  Tetrahedra t(1, 4);
  t << 0, 1, 2, 3;
  const Eigen::MatrixXd w = tetrahedronEdgeWeights(p, t, Weighting::Cotangent);
  ASSERT_TRUE(w.allFinite());
  const Eigen::MatrixXd L(laplacian(Eigen::MatrixXi(t), w, 4));
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(L).eigenvalues().minCoeff(), -1e-9 * L.norm());
}

// The volume's cotangent Laplacian is the linear finite-element one: it is symmetric, positive semidefinite, and
// a linear function has no Laplacian at an inner vertex, however the tetrahedra are shaped.
TEST(TetrahedronWeights, GiveALaplacianExactOnLinearFunctions) {
  const VolumeData bar = jitteredBar();
  const auto n = static_cast<int>(bar.positions.rows());
  const Eigen::MatrixXd L(laplacian(Eigen::MatrixXi(bar.tetrahedra),
                                    tetrahedronEdgeWeights(bar.positions, bar.tetrahedra, Weighting::Cotangent), n));
  EXPECT_LT((L - L.transpose()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((L * Eigen::VectorXd::Ones(n)).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(L).eigenvalues().minCoeff(), -1e-12);
  const Eigen::VectorXd linear = bar.positions * Eigen::Vector3d(0.3, -1.2, 2.0);
  const Eigen::VectorXd Lx = L * linear;
  int inner = 0;
  for (int v = 0; v < n; ++v) {
    const Eigen::RowVector3d p = bar.positions.row(v);
    if (p.x() <= 0 || p.x() >= 3 || p.y() <= 0 || p.y() >= 8 || p.z() <= 0 || p.z() >= 3) continue;
    EXPECT_LT(std::abs(Lx(v)), 1e-12) << "vertex " << v;
    ++inner;
  }
  EXPECT_GT(inner, 20);
}

// Each energy's iteration on tetrahedra written out densely, from its definition, with the weights c_e of each
// tetrahedron's six edges: the local step fits R_t to S_t = Σ_e c_e e e'ᵀ (elements), R_i to Σ_{t ∋ i} S_t
// (spokes-and-rims) or to Σ_j w_ij e_ij e'_ijᵀ (spokes); the global step solves L x = b, with
// b_i = Σ_t Σ_{e ∋ i} c_e R (p_i − p_j) for R the tetrahedron's rotation (elements) or its corners' mean
// (spokes-and-rims), and b_i = Σ_j ½ w_ij (R_i + R_j)(p_i − p_j) (spokes).
class DenseVolumeReference {
 public:
  DenseVolumeReference(const VolumeData& volume, const Constraints& c, Energy energy)
      : volume_(volume),
        energy_(energy),
        weights_(tetrahedronEdgeWeights(volume.positions, volume.tetrahedra, Weighting::Cotangent)),
        L_(laplacian(Eigen::MatrixXi(volume.tetrahedra), weights_, static_cast<int>(volume.positions.rows()))),
        mesh_(positionsOf(volume)),
        step_(L_, mesh_, c),
        current_(step_.start()) {}

  const Positions& iterate() {
    const Positions& p = volume_.positions;
    const Tetrahedra& T = volume_.tetrahedra;
    const auto n = p.rows();
    const auto edge = [&](Eigen::Index t, int e, int end) { return T(t, kSimplexEdges[e][end]); };
    std::vector<Eigen::Matrix3d> S(static_cast<std::size_t>(energy_ == Energy::Elements ? T.rows() : n),
                                   Eigen::Matrix3d::Zero());
    if (energy_ == Energy::Spokes) {
      for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index j = 0; j < n; ++j) {
          if (i == j || L_(i, j) == 0) continue;
          S[i] += -L_(i, j) * (p.row(i) - p.row(j)).transpose() * (current_.row(i) - current_.row(j));
        }
      }
    } else {
      for (Eigen::Index t = 0; t < T.rows(); ++t) {
        Eigen::Matrix3d St = Eigen::Matrix3d::Zero();
        for (int e = 0; e < 6; ++e) {
          const int a = edge(t, e, 0), b = edge(t, e, 1);
          St += weights_(t, e) * (p.row(a) - p.row(b)).transpose() * (current_.row(a) - current_.row(b));
        }
        if (energy_ == Energy::Elements) S[t] = St;
        for (int m = 0; m < 4 && energy_ == Energy::SpokesAndRims; ++m) S[T(t, m)] += St;
      }
    }
    std::vector<Eigen::Matrix3d> R;
    for (const Eigen::Matrix3d& s : S) R.push_back(test::closestRotation(s, false));

    const std::vector<int>& free = step_.freeVertices();
    std::map<int, Eigen::Index> row;
    for (std::size_t a = 0; a < free.size(); ++a) row[free[a]] = static_cast<Eigen::Index>(a);
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(free.size()), 3);
    if (energy_ == Energy::Spokes) {
      for (const auto& [i, r] : row) {
        for (Eigen::Index j = 0; j < n; ++j) {
          if (i == j || L_(i, j) == 0) continue;
          b.row(r) += (-0.5 * L_(i, j) * (R[i] + R[j]) * (p.row(i) - p.row(j)).transpose()).transpose();
        }
      }
    } else {
      for (Eigen::Index t = 0; t < T.rows(); ++t) {
        const Eigen::Matrix3d Rt =
            energy_ == Energy::Elements ? R[t] : (R[T(t, 0)] + R[T(t, 1)] + R[T(t, 2)] + R[T(t, 3)]) / 4;
        for (int e = 0; e < 6; ++e) {
          const int a = edge(t, e, 0), c = edge(t, e, 1);
          const Eigen::RowVector3d fitted = weights_(t, e) * (Rt * (p.row(a) - p.row(c)).transpose()).transpose();
          if (row.count(a)) b.row(row[a]) += fitted;
          if (row.count(c)) b.row(row[c]) -= fitted;
        }
      }
    }
    step_.solve(b, current_);
    return current_;
  }

 private:
  const VolumeData& volume_;
  Energy energy_;
  Eigen::MatrixXd weights_;
  Eigen::MatrixXd L_;
  MeshData mesh_;
  test::DenseGlobalStep step_;
  Positions current_;
};

const Energy kVolumeEnergies[] = {Energy::SpokesAndRims, Energy::Spokes, Energy::Elements};

TEST(VolumeSolver, MatchesADenseReferenceIterationByIterationForEachEnergy) {
  const VolumeData bar = jitteredBar();
  const double scale = boundingBoxDiagonal(bar.positions);
  const Constraints c = test::bottomAndTurnedTop(bar.positions, 50, Eigen::Vector3d(2, -0.5, 1));
  for (const Energy energy : kVolumeEnergies) {
    DenseVolumeReference reference(bar, c, energy);
    ArapSolver solver(bar.positions, bar.tetrahedra, plain(energy, 8));
    solver.setConstraints(c);
    double moved = 0;
    solver.solve([&](int iteration, const IterationStats&, const Positions& positions) {
      EXPECT_LT((positions - reference.iterate()).cwiseAbs().maxCoeff(), kSolverAgreement * scale)
          << toString(energy) << " iteration " << iteration;
      moved = (positions - bar.positions).cwiseAbs().maxCoeff();
      return true;
    });
    EXPECT_GT(moved, 0.1 * scale) << toString(energy);
  }
}

TEST(VolumeSolver, KeepsTheRestPoseAndARigidMotionWithZeroEnergy) {
  const VolumeData bar = jitteredBar();
  const double scale = boundingBoxDiagonal(bar.positions);
  HandleMotion motion;
  motion.linear = HandleMotion::rotationAboutAxis(Eigen::Vector3d(1, 2, 3).normalized(), 40);
  motion.center = Eigen::Vector3d::Zero();
  motion.translation = Eigen::Vector3d(1, -2, 0.5) * scale;
  const Positions moved = (bar.positions * motion.linear.transpose()).rowwise() + motion.translation.transpose();
  for (const Energy energy : kVolumeEnergies) {
    for (const Acceleration acceleration : {Acceleration::None, Acceleration::Lbfgs}) {
      for (const bool atRest : {true, false}) {
        Constraints c = test::bottomAndTurnedTop(bar.positions, 0, Eigen::Vector3d::Zero());
        if (!atRest) {
          c.handles[0].motion = motion;
          c.handles[0].vertices.insert(c.handles[0].vertices.end(), c.stable.begin(), c.stable.end());
          c.stable.clear();
        }
        const Positions& expected = atRest ? bar.positions : moved;
        SolverOptions options = plain(energy, 5);
        options.acceleration = acceleration;
        ArapSolver solver(bar.positions, bar.tetrahedra, options);
        solver.setConstraints(c);
        solver.setPositions(expected);
        const SolveReport report = solver.solve();
        const std::string what = std::string(toString(energy)) + " " + std::string(toString(acceleration));
        EXPECT_LT((solver.positions() - expected).cwiseAbs().maxCoeff(), 1e-12 * scale) << what;
        EXPECT_LT(report.perIteration.back().energy, 1e-20 * scale * scale) << what;
        EXPECT_LT(solver.energy(expected), 1e-20 * scale * scale) << what;
      }
    }
  }
}

TEST(VolumeSolver, ThePlainIterationNeverRaisesTheEnergyAndLbfgsSettlesOnItsShape) {
  const VolumeData bar = jitteredBar();
  const Constraints c = test::bottomAndTurnedTop(bar.positions, 60, Eigen::Vector3d(2, 0, 0));
  for (const Energy energy : kVolumeEnergies) {
    Positions shapes[2];
    for (const Acceleration acceleration : {Acceleration::None, Acceleration::Lbfgs}) {
      SolverOptions options = plain(energy, 20000);
      options.acceleration = acceleration;
      options.tolerance = 1e-9;
      ArapSolver solver(bar.positions, bar.tetrahedra, options);
      solver.setConstraints(c);
      const SolveReport report = solver.solve();
      const std::string what = std::string(toString(energy)) + " " + std::string(toString(acceleration));
      ASSERT_TRUE(report.converged) << what;
      for (std::size_t k = 1; acceleration == Acceleration::None && k < report.perIteration.size(); ++k) {
        const double before = report.perIteration[k - 1].energy, after = report.perIteration[k].energy;
        ASSERT_LE(after, before * (1 + 1e-12)) << what << " iteration " << k + 1;
      }
      shapes[acceleration == Acceleration::None ? 0 : 1] = solver.positions();
    }
    EXPECT_LT(test::largestDistance(shapes[0], shapes[1]), 1e-6 * boundingBoxDiagonal(bar.positions))
        << toString(energy);
  }
}

// Half a turn of a bar's top about its axis, its bottom held: the bar as a volume keeps its volume far better than
// its surface does, whose energy lets the inside collapse.
TEST(VolumeSolver, ATwistedBarKeepsItsVolumeBetterThanItsSurface) {
  const Eigen::Vector3d size(2, 8, 2);
  const Eigen::Vector3i cells(4, 16, 4);
  const VolumeData solid = makeTetrahedralBox(size, cells);
  const MeshData surface = makeBox(size, cells);
  const auto twist = [&](const Positions& p) {
    Constraints c;
    HandleGroup top;
    for (int v = 0; v < p.rows(); ++v) {
      if (p(v, 1) == 0) c.stable.push_back(v);
      if (p(v, 1) == size.y()) top.vertices.push_back(v);
    }
    top.motion.linear = HandleMotion::rotationAboutAxis({0, 1, 0}, 150);
    top.motion.center = Eigen::Vector3d(1, 8, 1);
    c.handles.push_back(top);
    return c;
  };
  SolverOptions options;
  options.maxIterations = 3000;
  ArapSolver volume(solid.positions, solid.tetrahedra, options);
  volume.setConstraints(twist(solid.positions));
  ASSERT_TRUE(volume.solve().converged);
  ArapSolver shell(surface.positions, surface.triangles, options);
  shell.setConstraints(twist(surface.positions));
  ASSERT_TRUE(shell.solve().converged);
  const auto enclosed = [&](const Positions& p) {  // The surface's volume, by the divergence theorem.
    double sum = 0;
    for (Eigen::Index f = 0; f < surface.triangles.rows(); ++f) {
      const Eigen::RowVector3d a = p.row(surface.triangles(f, 0)), b = p.row(surface.triangles(f, 1)),
                               c = p.row(surface.triangles(f, 2));
      sum += a.dot(b.cross(c)) / 6;
    }
    return sum;
  };
  double solidAfter = 0;
  for (Eigen::Index t = 0; t < solid.tetrahedra.rows(); ++t) {
    solidAfter += signedVolume(volume.positions(), solid.tetrahedra.row(t));
  }
  const double restVolume = size.prod();
  const double solidLoss = std::abs(1 - solidAfter / restVolume);
  const double shellLoss = std::abs(1 - enclosed(shell.positions()) / restVolume);
  EXPECT_LT(solidLoss, 0.5 * shellLoss) << "volume " << solidLoss << ", surface " << shellLoss;
}

TEST(VolumeSolver, RefusesTheSmoothedRotationsAndAnUnknownVertex) {
  const VolumeData bar = makeTetrahedralBox({1, 1, 1}, {1, 1, 1});
  SolverOptions smoothed;
  smoothed.energy = Energy::SmoothedRotations;
  EXPECT_THROW(ArapSolver(bar.positions, bar.tetrahedra, smoothed), InputError);
  ArapSolver solver(bar.positions, bar.tetrahedra);
  EXPECT_THROW(solver.setOptions(smoothed), InputError);
  EXPECT_EQ(solver.options().energy, SolverOptions().energy);
  Tetrahedra wrong = bar.tetrahedra;
  wrong(2, 3) = 99;
  try {
    ArapSolver bad(bar.positions, wrong);
    FAIL() << "a tetrahedron with an unknown vertex was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("Tetrahedron 2 refers to vertex 99"), std::string::npos) << error.what();
  }
}

TEST(VolumeSolver, FitsOneRotationPerVertexForNormals) {
  const VolumeData bar = jitteredBar();
  HandleMotion motion;
  motion.linear = HandleMotion::rotationAboutAxis({0, 1, 0}, 30);
  const Positions turned = bar.positions * motion.linear.transpose();
  for (const Energy energy : kVolumeEnergies) {
    ArapSolver solver(bar.positions, bar.tetrahedra, plain(energy, 1));
    const std::vector<Eigen::Matrix3d> rotations = solver.fittedRotations(turned);
    ASSERT_EQ(rotations.size(), static_cast<std::size_t>(bar.positions.rows()));
    for (const Eigen::Matrix3d& R : rotations) EXPECT_LT((R - motion.linear).cwiseAbs().maxCoeff(), 1e-12);
  }
}

}  // namespace
}  // namespace arap
