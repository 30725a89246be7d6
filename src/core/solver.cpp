#include "arap/solver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "arap/cotan_weights.h"
#include "arap/errors.h"
#include "arap/rotations.h"
#include "solver_state.h"
#include "vector_clones.h"
#include "vertex_order.h"

namespace arap {
namespace {

// Vertices whose covariances the local step gathers, then fits at once.
constexpr int kRotationBlock = 64;

// Connected components of the triangle graph; an unreferenced vertex is a component of its own.
std::vector<int> connectedComponents(const Triangles& triangles, int vertexCount, int& componentCount) {
  std::vector<int> parent(static_cast<std::size_t>(vertexCount));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    for (int k = 1; k < 3; ++k) {
      const int a = find(triangles(f, 0));
      const int b = find(triangles(f, k));
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<int> component(static_cast<std::size_t>(vertexCount), -1);
  componentCount = 0;
  for (int v = 0; v < vertexCount; ++v) {
    const int root = find(v);
    if (component[root] < 0) component[root] = componentCount++;
    component[v] = component[root];
  }
  return component;
}

CompressedRows incidentFaces(const Triangles& triangles, int vertexCount) {
  CompressedRows rows;
  rows.offsets.assign(static_cast<std::size_t>(vertexCount) + 1, 0);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) ++rows.offsets[triangles(f, k) + 1];
  }
  std::partial_sum(rows.offsets.begin(), rows.offsets.end(), rows.offsets.begin());
  rows.items.resize(static_cast<std::size_t>(rows.offsets.back()));
  std::vector<int> next(rows.offsets.begin(), rows.offsets.end() - 1);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) rows.items[next[triangles(f, k)]++] = static_cast<int>(f);
  }
  return rows;
}

void checkOptions(const SolverOptions& options) {
  if (options.maxIterations < 0) {
    throw InputError("The iteration cap must not be negative; found " + std::to_string(options.maxIterations) + ".");
  }
  if (!(options.tolerance >= 0) || !std::isfinite(options.tolerance)) {
    throw InputError("The tolerance must be a finite number that is not negative; found " +
                     std::to_string(options.tolerance) + ".");
  }
}

}  // namespace

// `positions` (#V by 3, the caller's numbering) in ours.
PointRows ArapSolver::Impl::inOurNumbering(const Positions& positions) const {
  PointRows rows(positions.rows(), 3);
  for (Eigen::Index k = 0; k < positions.rows(); ++k) rows.row(k) = positions.row(external[k]);
  return rows;
}

void ArapSolver::Impl::computeWeights(const PointRows& rest, const Triangles& triangles, Weighting weighting) {
  const int vertexCount = static_cast<int>(rest.rows());
  corner = cornerWeights(Positions(rest), triangles, weighting);
  L = laplacian(triangles, corner, vertexCount);
  neighbours.offsets.assign(static_cast<std::size_t>(vertexCount) + 1, 0);
  neighbours.items.clear();
  neighbourWeights.clear();
  neighbours.items.reserve(static_cast<std::size_t>(L.nonZeros()));
  neighbourWeights.reserve(static_cast<std::size_t>(L.nonZeros()));
  // L is symmetric, so column i holds the neighbours of vertex i.
  for (int i = 0; i < vertexCount; ++i) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, i); it; ++it) {
      if (it.row() == i) continue;
      neighbours.items.push_back(static_cast<int>(it.row()));
      neighbourWeights.push_back(-it.value());
    }
    neighbours.offsets[static_cast<std::size_t>(i) + 1] = static_cast<int>(neighbours.items.size());
  }
  restLaplacian = L * rest;
  negativeEdges = 0;
  for (const double w : neighbourWeights) negativeEdges += w < 0 ? 1 : 0;
  negativeEdges /= 2;  // Each edge is listed by both its vertices.
  edgeCount = static_cast<long>(neighbourWeights.size() / 2);
}

// S_i = Σ_j w_ij e_ij e'_ijᵀ of vertex i for the positions `current`.
Eigen::Matrix3d ArapSolver::Impl::spokesCovariance(int i, const PointRows& rest, const PointRows& current) const {
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (int k = neighbours.offsets[i]; k < neighbours.offsets[i + 1]; ++k) {
    const int j = neighbours.items[k];
    const Eigen::Vector3d e = (rest.row(i) - rest.row(j)).transpose();
    const Eigen::Vector3d eDeformed = (current.row(i) - current.row(j)).transpose();
    S.noalias() += neighbourWeights[k] * e * eDeformed.transpose();
  }
  return S;
}

// Vertex i's share Σ_j w_ij |e'_ij − R e_ij|² of the spokes energy of `current` under its rotation R.
double ArapSolver::Impl::spokesEnergy(int i, const PointRows& rest, const PointRows& current, const Eigen::Matrix3d& R) const {
  double energy = 0;
  for (int k = neighbours.offsets[i]; k < neighbours.offsets[i + 1]; ++k) {
    const int j = neighbours.items[k];
    const Eigen::Vector3d e = (rest.row(i) - rest.row(j)).transpose();
    const Eigen::Vector3d eDeformed = (current.row(i) - current.row(j)).transpose();
    energy += neighbourWeights[k] * (eDeformed - R * e).squaredNorm();
  }
  return energy;
}

// Σ_k c_k e_k e'_kᵀ over the three edges of triangle f (edge k is opposite corner k).
Eigen::Matrix3d ArapSolver::Impl::triangleCovariance(Eigen::Index f, const Triangles& T, const PointRows& rest,
                                   const PointRows& current) const {
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k) {
    const int a = T(f, (k + 1) % 3);
    const int b = T(f, (k + 2) % 3);
    const Eigen::Vector3d e = (rest.row(a) - rest.row(b)).transpose();
    const Eigen::Vector3d eDeformed = (current.row(a) - current.row(b)).transpose();
    S.noalias() += corner(f, k) * e * eDeformed.transpose();
  }
  return S;
}

// Triangle f's share Σ_k c_k Σ_m |e'_k − R_m e_k|² (m its three corners) of the spokes-and-rims energy.
double ArapSolver::Impl::triangleEnergy(Eigen::Index f, const Triangles& T, const PointRows& rest, const PointRows& current,
                      const std::vector<Eigen::Matrix3d>& R) const {
  double energy = 0;
  for (int k = 0; k < 3; ++k) {
    const int a = T(f, (k + 1) % 3);
    const int b = T(f, (k + 2) % 3);
    const Eigen::Vector3d e = (rest.row(a) - rest.row(b)).transpose();
    const Eigen::Vector3d eDeformed = (current.row(a) - current.row(b)).transpose();
    for (int m = 0; m < 3; ++m) energy += corner(f, k) * (eDeformed - R[T(f, m)] * e).squaredNorm();
  }
  return energy;
}

// The local step for the positions `current`: the rotation R_i that best fits each vertex's cell into `R` (#V),
// and the ARAP energy of `current` under those rotations, which is the energy of the shape (the minimum over
// rotations), returned. Spokes: in blocks, each gathering its covariances, fitting them at once (fitRotations is
// faster per rotation on many) and summing its energy while the block's neighbours are still in cache.
// Spokes-and-rims: per-triangle covariances, summed per vertex and fitted, then the energy per triangle.
ARAP_VECTOR_CLONES double ArapSolver::Impl::localStep(Energy energy, const Triangles& T, const PointRows& rest,
                                    const PointRows& current, std::vector<Eigen::Matrix3d>& R,
                                    std::vector<Eigen::Matrix3d>& triangleS) const {
  const int vertexCount = static_cast<int>(rest.rows());
  R.resize(static_cast<std::size_t>(vertexCount));
  const int blockCount = (vertexCount + kRotationBlock - 1) / kRotationBlock;
  double total = 0;
  if (energy == Energy::Spokes) {
#pragma omp parallel for schedule(static) reduction(+ : total) if (vertexCount >= kParallelThreshold)
    for (int block = 0; block < blockCount; ++block) {
      const int first = block * kRotationBlock;
      const int count = std::min(kRotationBlock, vertexCount - first);
      std::array<Eigen::Matrix3d, kRotationBlock> S;
      for (int k = 0; k < count; ++k) S[k] = spokesCovariance(first + k, rest, current);
      arap::fitRotations(S.data(), R.data() + first, count);
      for (int k = 0; k < count; ++k) total += spokesEnergy(first + k, rest, current, R[first + k]);
    }
    return total;
  }
  const auto faceCount = static_cast<int>(T.rows());
  triangleS.resize(static_cast<std::size_t>(faceCount));
#pragma omp parallel for schedule(static) if (faceCount >= kParallelThreshold)
  for (int f = 0; f < faceCount; ++f) triangleS[f] = triangleCovariance(f, T, rest, current);
#pragma omp parallel for schedule(static) if (vertexCount >= kParallelThreshold)
  for (int block = 0; block < blockCount; ++block) {
    const int first = block * kRotationBlock;
    const int count = std::min(kRotationBlock, vertexCount - first);
    std::array<Eigen::Matrix3d, kRotationBlock> S;
    for (int k = 0; k < count; ++k) {
      S[k].setZero();
      const int i = first + k;
      for (int p = faces.offsets[i]; p < faces.offsets[i + 1]; ++p) S[k] += triangleS[faces.items[p]];
    }
    arap::fitRotations(S.data(), R.data() + first, count);
  }
#pragma omp parallel for schedule(static) reduction(+ : total) if (faceCount >= kParallelThreshold)
  for (int f = 0; f < faceCount; ++f) total += triangleEnergy(f, T, rest, current, R);
  return total;
}

// b_i for the free vertices, minus the eliminated columns (rhsConstant).
ARAP_VECTOR_CLONES void ArapSolver::Impl::formRightHandSide(Energy energy, const Triangles& T, const PointRows& rest) {
  const int freeCount = static_cast<int>(freeVertices.size());
  rhs.resize(freeCount, 3);
#pragma omp parallel for schedule(static) if (freeCount >= kParallelThreshold)
  for (int r = 0; r < freeCount; ++r) {
    const int i = freeVertices[r];
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    if (energy == Energy::Spokes) {
      // b_i = Σ_j ½ w_ij (R_i + R_j)(p_i − p_j)   (Sorkine & Alexa 2007, eq. 8)
      //     = ½ R_i (L p)_i + Σ_j ½ w_ij R_j (p_i − p_j), with the rest Laplacian coordinates L p fixed.
      for (int k = neighbours.offsets[i]; k < neighbours.offsets[i + 1]; ++k) {
        const int j = neighbours.items[k];
        b.noalias() += (0.5 * neighbourWeights[k]) * rotations[j] * (rest.row(i) - rest.row(j)).transpose();
      }
      b.noalias() += rotations[i] * (0.5 * restLaplacian.row(i).transpose());
    } else {
      // Each edge ij of a triangle (i, j, m) is fitted by all three of its vertices' rotations:
      // b_i = Σ_f Σ_j (c^f_ij / 3)(R_i + R_j + R_m)(p_i − p_j).
      for (int k = faces.offsets[i]; k < faces.offsets[i + 1]; ++k) {
        const int f = faces.items[k];
        const Eigen::Matrix3d Rsum = rotations[T(f, 0)] + rotations[T(f, 1)] + rotations[T(f, 2)];
        int cornerOfI = 0;
        while (T(f, cornerOfI) != i) ++cornerOfI;
        for (int side = 1; side <= 2; ++side) {
          const int j = T(f, (cornerOfI + side) % 3);
          const int opposite = (cornerOfI + 3 - side) % 3;  // The corner facing edge ij.
          b.noalias() += (corner(f, opposite) / 3.0) * Rsum * (rest.row(i) - rest.row(j)).transpose();
        }
      }
    }
    rhs.row(r) = b.transpose();
  }
  rhs -= rhsConstant;
}

ArapSolver::ArapSolver(Positions rest, Triangles triangles, SolverOptions options, ProgressCallback progress)
    : options_(options),
      rest_(std::move(rest)),
      triangles_(std::move(triangles)),
      positions_(rest_),
      impl_(std::make_unique<Impl>()) {
  checkOptions(options_);
  const int vertexCount = static_cast<int>(rest_.rows());
  for (Eigen::Index f = 0; f < triangles_.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (triangles_(f, k) < 0 || triangles_(f, k) >= vertexCount) {
        throw InputError("Triangle " + std::to_string(f) + " refers to vertex " + std::to_string(triangles_(f, k)) +
                         ", but the mesh has " + std::to_string(vertexCount) + " vertices.");
      }
    }
  }
  if (!rest_.allFinite()) throw InputError("The mesh has a vertex position that is not a finite number.");
  if (progress) progress("computing weights for " + std::to_string(vertexCount) + " vertices");
  const auto start = Clock::now();
  impl_->external = spatialOrder(rest_);
  impl_->internal.resize(static_cast<std::size_t>(vertexCount));
  for (int k = 0; k < vertexCount; ++k) impl_->internal[impl_->external[k]] = k;
  impl_->restRows = impl_->inOurNumbering(rest_);
  impl_->orderedTriangles = triangles_.unaryExpr([&](int v) { return impl_->internal[v]; });
  impl_->computeWeights(impl_->restRows, impl_->orderedTriangles, options_.weights);
  impl_->faces = incidentFaces(impl_->orderedTriangles, vertexCount);
  int componentCount = 0;
  impl_->component = connectedComponents(triangles_, vertexCount, componentCount);
  impl_->componentHasFaces.assign(static_cast<std::size_t>(componentCount), false);
  for (Eigen::Index f = 0; f < triangles_.rows(); ++f) impl_->componentHasFaces[impl_->component[triangles_(f, 0)]] = true;
  impl_->diagonal = boundingBoxDiagonal(rest_);
  impl_->rotations.assign(static_cast<std::size_t>(vertexCount), Eigen::Matrix3d::Identity());
  impl_->freeIndex.assign(static_cast<std::size_t>(vertexCount), -1);
  timings_.weightsMs = millisecondsSince(start);
  progress_ = std::move(progress);
}

ArapSolver::~ArapSolver() = default;
ArapSolver::ArapSolver(ArapSolver&&) noexcept = default;
ArapSolver& ArapSolver::operator=(ArapSolver&&) noexcept = default;

void ArapSolver::setOptions(const SolverOptions& options) {
  checkOptions(options);
  const bool weightsChanged = options.weights != options_.weights;
  const bool backendChanged = options.backend != options_.backend;
  const bool mapChanged = weightsChanged || options.energy != options_.energy;
  options_ = options;
  if (weightsChanged) {
    const auto start = Clock::now();
    impl_->computeWeights(impl_->restRows, impl_->orderedTriangles, options_.weights);
    timings_.weightsMs = millisecondsSince(start);
  }
  if (weightsChanged || backendChanged) impl_->factorValid = false;
  if (mapChanged) impl_->settling.clear();
  if (!impl_->factorValid && !impl_->eliminated.empty()) refactor();
}

void ArapSolver::setConstraints(const Constraints& constraints, const std::string& source) {
  const int vertexCount = static_cast<int>(rest_.rows());
  constraints.validate(vertexCount, source);
  const std::vector<int> constrained = constraints.constrainedVertices();
  const Positions targets = constraints.targets(rest_);

  // Components without a constrained vertex are held where they are, so the free block stays definite.
  std::vector<bool> anchored(impl_->componentHasFaces.size(), false);
  for (const int v : constrained) anchored[impl_->component[v]] = true;
  std::vector<std::string> warnings;
  if (options_.energy == Energy::Spokes && impl_->negativeEdges > 0) {
    warnings.push_back(std::to_string(impl_->negativeEdges) + " of the " + std::to_string(impl_->edgeCount) +
                       " edges have a negative weight (their opposite angles add up to more than 180 degrees); with "
                       "the spokes energy such weights leave the ARAP energy unbounded below, so the shape may drift "
                       "even where no handle moves. The spokes-and-rims energy (the default) or clamped weights hold "
                       "it.");
  }
  std::vector<int> componentSize(anchored.size(), 0);
  std::vector<int> componentExample(anchored.size(), -1);
  std::vector<int> eliminated;  // In our numbering.
  for (const int v : constrained) eliminated.push_back(impl_->internal[v]);
  for (int v = 0; v < vertexCount; ++v) {
    const int c = impl_->component[v];
    if (anchored[c]) continue;
    eliminated.push_back(impl_->internal[v]);
    if (componentExample[c] < 0) componentExample[c] = v;
    ++componentSize[c];
  }
  std::sort(eliminated.begin(), eliminated.end());
  if (!constrained.empty()) {
    for (std::size_t c = 0; c < anchored.size(); ++c) {
      if (anchored[c] || !impl_->componentHasFaces[c]) continue;
      warnings.push_back("The connected component of vertex " + std::to_string(componentExample[c]) + " (" +
                         std::to_string(componentSize[c]) +
                         " vertices) has no constrained vertex; it is held rigidly where it is.");
    }
  }

  if (!impl_->factorValid || eliminated != impl_->eliminated) {
    impl_->eliminated = std::move(eliminated);
    refactor();
  }

  // Targets: constrained vertices from the constraints, held components at their current positions.
  auto& E = impl_->eliminatedTargets;
  E.resize(static_cast<Eigen::Index>(impl_->eliminated.size()), 3);
  for (std::size_t r = 0; r < impl_->eliminated.size(); ++r) {
    const int v = impl_->external[impl_->eliminated[r]];
    const auto row = static_cast<Eigen::Index>(r);
    // `constrained` is sorted, in the caller's numbering.
    const auto found = std::lower_bound(constrained.begin(), constrained.end(), v);
    if (found != constrained.end() && *found == v) {
      E.row(row) = targets.row(found - constrained.begin());
    } else {
      E.row(row) = positions_.row(v);
    }
    positions_.row(v) = E.row(row);
  }
  impl_->rhsConstant = impl_->Lfc * E;
  warnings_ = std::move(warnings);
}

void ArapSolver::refactor() {
  auto& impl = *impl_;
  const int vertexCount = static_cast<int>(rest_.rows());
  std::vector<int> eliminatedIndex(static_cast<std::size_t>(vertexCount), -1);
  for (std::size_t r = 0; r < impl.eliminated.size(); ++r) eliminatedIndex[impl.eliminated[r]] = static_cast<int>(r);
  impl.freeVertices.clear();
  for (int v = 0; v < vertexCount; ++v) {
    impl.freeIndex[v] = eliminatedIndex[v] < 0 ? static_cast<int>(impl.freeVertices.size()) : -1;
    if (eliminatedIndex[v] < 0) impl.freeVertices.push_back(v);
  }
  const auto freeCount = static_cast<Eigen::Index>(impl.freeVertices.size());
  const auto eliminatedCount = static_cast<Eigen::Index>(impl.eliminated.size());

  // Split L into the free block Lff and the coupling Lfc (L p' = b  ⇒  Lff p_f = b_f − Lfc p_c). Free and eliminated
  // indices both grow with the vertex index, so walking L's columns in order fills both in order, without sorting.
  Eigen::SparseMatrix<double>& Lff = impl.Lff;
  Lff.resize(freeCount, freeCount);
  Lff.setZero();
  impl.Lfc.setZero();
  impl.Lfc.resize(freeCount, eliminatedCount);
  Lff.reserve(impl.L.nonZeros());
  impl.Lfc.reserve(impl.L.nonZeros() / std::max<Eigen::Index>(vertexCount, 1) * eliminatedCount);
  for (int column = 0; column < vertexCount; ++column) {
    const bool free = impl.freeIndex[column] >= 0;
    auto& block = free ? Lff : impl.Lfc;
    const int target = free ? impl.freeIndex[column] : eliminatedIndex[column];
    block.startVec(target);
    for (Eigen::SparseMatrix<double>::InnerIterator it(impl.L, column); it; ++it) {
      const int row = impl.freeIndex[it.row()];
      if (row >= 0) block.insertBack(row, target) = it.value();
    }
  }
  Lff.finalize();
  impl.Lfc.finalize();

  if (progress_) progress_("factoring " + std::to_string(freeCount) + " unknowns");
  const auto start = Clock::now();
  impl.backend = makeLinearBackend(options_.backend);
  if (freeCount > 0 && !impl.backend->factor(Lff)) {
    impl.factorValid = false;
    throw NumericalError("Factoring the " + std::to_string(freeCount) + " by " + std::to_string(freeCount) +
                         " free block of the Laplacian with the " + std::string(toString(options_.backend)) +
                         " backend failed; the weights may be degenerate (try --weights clamped or uniform).");
  }
  timings_.factorMs = millisecondsSince(start);
  ++timings_.factorizations;
  impl.settling.clear();
  impl.factorValid = true;
  impl.rhs.resize(freeCount, 3);
  impl.solution.resize(freeCount, 3);
}

void ArapSolver::setPositions(const Positions& positions) {
  if (positions.rows() != rest_.rows()) {
    throw std::invalid_argument("ArapSolver::setPositions: expected " + std::to_string(rest_.rows()) +
                                " rows, found " + std::to_string(positions.rows()) + ".");
  }
  positions_ = positions;
  for (std::size_t r = 0; r < impl_->eliminated.size(); ++r) {
    const int v = impl_->external[impl_->eliminated[r]];
    positions_.row(v) = impl_->eliminatedTargets.row(static_cast<Eigen::Index>(r));
  }
}

void ArapSolver::resetToRest() { setPositions(rest_); }

double ArapSolver::energy(const Positions& positions) const {
  std::vector<Eigen::Matrix3d> rotations, triangleCovariances;
  const PointRows current = impl_->inOurNumbering(positions);
  return impl_->localStep(options_.energy, impl_->orderedTriangles, impl_->restRows, current, rotations,
                          triangleCovariances);
}

std::vector<Eigen::Matrix3d> ArapSolver::fittedRotations(const Positions& positions) const {
  if (positions.rows() != rest_.rows()) {
    throw std::invalid_argument("fittedRotations: the mesh has " + std::to_string(rest_.rows()) + " vertices but " +
                                std::to_string(positions.rows()) + " positions were given.");
  }
  std::vector<Eigen::Matrix3d> ours, triangleCovariances;
  const PointRows current = impl_->inOurNumbering(positions);
  impl_->localStep(options_.energy, impl_->orderedTriangles, impl_->restRows, current, ours, triangleCovariances);
  std::vector<Eigen::Matrix3d> rotations(ours.size());
  for (std::size_t k = 0; k < ours.size(); ++k) rotations[impl_->external[k]] = ours[k];
  return rotations;
}

int ArapSolver::freeVertexCount() const { return static_cast<int>(impl_->freeVertices.size()); }

std::vector<Eigen::Matrix3d> fitVertexRotations(const Positions& rest, const Triangles& triangles,
                                                const Positions& deformed, const SolverOptions& options) {
  return ArapSolver(rest, triangles, options).fittedRotations(deformed);
}

SolveReport deform(const Positions& rest, const Triangles& triangles, const Constraints& constraints,
                   const SolverOptions& options, Positions& result) {
  ArapSolver solver(rest, triangles, options);
  solver.setConstraints(constraints);
  SolveReport report = solver.solve();
  result = solver.positions();
  return report;
}

}  // namespace arap
