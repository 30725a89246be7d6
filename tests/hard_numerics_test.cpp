// The solver on meshes and motions that break naive implementations: needle triangles with many negative
// cotangent weights, extreme scales, and a handle turned halfway round.

#include <gtest/gtest.h>

#include <cmath>

#include "arap/mesh_io.h"
#include "arap/solver.h"
#include "test_support.h"

namespace arap {
namespace {

// Energies are sums of about 10^5 terms; a rise below this relative size is round-off, not a failure.
constexpr double kEnergyRelativeRoundOff = 1e-12;
// A scaled mesh must give the scaled result to round-off amplified over a few iterations.
constexpr double kScaleAgreement = 1e-9;
// The same with L-BFGS, whose step pairs are kept in single precision (rounded differently at each scale, each
// rounding 6e-8 of a pair); a scale-dependent constant in the solver would show as a difference of order one.
constexpr double kSinglePrecisionScaleAgreement = 1e-6;

// The lowest 10% of the vertices along y stable, the highest 10% one handle group turned by `degrees` about y.
Constraints bottomFixedTopTurned(const Positions& rest, double degrees, const Eigen::Vector3d& translation) {
  const double lo = rest.col(1).minCoeff();
  const double hi = rest.col(1).maxCoeff();
  Constraints constraints;
  HandleGroup top;
  for (int v = 0; v < rest.rows(); ++v) {
    if (rest(v, 1) < lo + 0.1 * (hi - lo)) constraints.stable.push_back(v);
    if (rest(v, 1) > hi - 0.1 * (hi - lo)) top.vertices.push_back(v);
  }
  top.motion.linear = HandleMotion::rotationAboutAxis({0, 1, 0}, degrees);
  top.motion.translation = translation;
  constraints.handles.push_back(top);
  return constraints;
}

void expectSoundSolve(const SolveReport& report, const Positions& result, const Constraints& constraints,
                      const Positions& rest, const std::string& what) {
  EXPECT_TRUE(result.allFinite()) << what;
  for (std::size_t k = 0; k < report.perIteration.size(); ++k) {
    const double energy = report.perIteration[k].energy;
    ASSERT_TRUE(std::isfinite(energy)) << what << " iteration " << k + 1;
    if (k > 0) {
      const double previous = report.perIteration[k - 1].energy;
      EXPECT_LE(energy, previous + kEnergyRelativeRoundOff * std::abs(previous)) << what << " iteration " << k + 1;
    }
  }
  const Positions targets = constraints.targets(rest);
  const auto ids = constraints.constrainedVertices();
  for (std::size_t r = 0; r < ids.size(); ++r) {
    ASSERT_EQ(result.row(ids[r]), targets.row(static_cast<Eigen::Index>(r))) << what << " vertex " << ids[r];
  }
}

TEST(HardNumerics, NeedleTrianglesAndAHalfTurnGiveNoNaNAndNeverRaiseTheEnergy) {
  ARAP_REQUIRE_SHARED_MESH(koala, "koala_50k.obj");  // Angles down to 0.013°, 21.6K negative-cotangent edges.
  const LoadedMesh loaded = readMesh(koala);
  const Positions rest = loaded.mesh.positions;
  const Triangles triangles = loaded.mesh.triangles;
  const double height = rest.col(1).maxCoeff() - rest.col(1).minCoeff();
  for (const Weighting weights : {Weighting::Cotangent, Weighting::Clamped}) {
    SolverOptions options;
    options.weights = weights;
    options.tolerance = 0;
    options.maxIterations = 15;
    const Constraints constraints = bottomFixedTopTurned(rest, 180, Eigen::Vector3d(0, 0.2 * height, 0));
    Positions result;
    const SolveReport report = deform(rest, triangles, constraints, options, result);
    expectSoundSolve(report, result, constraints, rest, "koala, " + std::string(toString(weights)));
  }
}

TEST(HardNumerics, AScaledMeshGivesTheScaledResult) {
  ARAP_REQUIRE_SHARED_MESH(armadillo, "armadillo_15k.obj");
  const LoadedMesh loaded = readMesh(armadillo);
  const Positions rest = loaded.mesh.positions;
  const Triangles triangles = loaded.mesh.triangles;
  const double height = rest.col(1).maxCoeff() - rest.col(1).minCoeff();
  for (const Acceleration acceleration : {Acceleration::None, Acceleration::Lbfgs}) {
    SolverOptions options;
    options.acceleration = acceleration;
    options.tolerance = 0;
    options.maxIterations = 10;
    const Constraints unit = bottomFixedTopTurned(rest, 60, Eigen::Vector3d(0.1 * height, 0, 0));
    Positions reference;
    deform(rest, triangles, unit, options, reference);
    // L-BFGS keeps its step pairs in single precision, whose rounding differs from scale to scale.
    const double agreement = acceleration == Acceleration::None ? kScaleAgreement : kSinglePrecisionScaleAgreement;
    for (const double scale : {1e-6, 1e6}) {
      Constraints scaled = unit;
      scaled.handles[0].motion.translation *= scale;
      Positions result;
      const SolveReport report = deform(rest * scale, triangles, scaled, options, result);
      const std::string what = std::string(toString(acceleration)) + " at scale " + std::to_string(scale);
      expectSoundSolve(report, result, scaled, rest * scale, what);
      EXPECT_LT((result / scale - reference).cwiseAbs().maxCoeff(), agreement * height) << what;
    }
  }
}

}  // namespace
}  // namespace arap
