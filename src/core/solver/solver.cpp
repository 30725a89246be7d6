#include "arap/solver.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "arap/cotan_weights.h"
#include "arap/errors.h"
#include "solver_impl.h"
#include "vertex_order.h"

namespace arap {
namespace {

// Connected components of the elements' graph; an unreferenced vertex is a component of its own.
std::vector<int> connectedComponents(const Elements& elements, int vertexCount, int& componentCount) {
  std::vector<int> parent(static_cast<std::size_t>(vertexCount));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (Eigen::Index f = 0; f < elements.rows(); ++f) {
    for (Eigen::Index k = 1; k < elements.cols(); ++k) {
      const int a = find(elements(f, 0));
      const int b = find(elements(f, k));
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

void checkOptions(const SolverOptions& options) {
  if (options.maxIterations < 0) {
    throw InputError("The iteration cap must not be negative; found " + std::to_string(options.maxIterations) + ".");
  }
  if (!(options.tolerance >= 0) || !std::isfinite(options.tolerance)) {
    throw InputError("The tolerance must be a finite number that is not negative; found " +
                     std::to_string(options.tolerance) + ".");
  }
  if (!(options.rotationSmoothness >= 0) || !std::isfinite(options.rotationSmoothness)) {
    throw InputError("The rotation smoothness must be a finite number that is not negative; found " +
                     std::to_string(options.rotationSmoothness) + ".");
  }
}

// The area of the triangles of `triangles` over `positions` (0 for tetrahedra, which have no such energy).
double surfaceArea(const Positions& positions, const Elements& triangles) {
  double area = 0;
  if (triangles.cols() != 3) return area;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    const Eigen::RowVector3d a = positions.row(triangles(f, 1)) - positions.row(triangles(f, 0));
    const Eigen::RowVector3d b = positions.row(triangles(f, 2)) - positions.row(triangles(f, 0));
    area += 0.5 * a.cross(b).norm();
  }
  return area;
}

}  // namespace

PointRows ArapSolver::Impl::inOurNumbering(const Positions& positions) const {
  const auto count = static_cast<Eigen::Index>(external.size());
  PointRows rows(count, 3);
  for (Eigen::Index k = 0; k < count; ++k) rows.row(k) = positions.row(external[k]);
  return rows;
}

void ArapSolver::Impl::buildDomain(const SolveDomain& domain, const Positions& rest, const Elements& elements,
                                   Weighting weighting) {
  for (const int v : external) internal[v] = -1;
  // Each part along its own Morton curve: the cells, then the ring.
  external.clear();
  for (const std::vector<int>* part : {&domain.cells, &domain.ring}) {
    Positions where(static_cast<Eigen::Index>(part->size()), 3);
    for (std::size_t k = 0; k < part->size(); ++k) where.row(static_cast<Eigen::Index>(k)) = rest.row((*part)[k]);
    for (const int k : spatialOrder(where)) external.push_back((*part)[k]);
  }
  const auto vertexCount = static_cast<int>(external.size());
  for (int k = 0; k < vertexCount; ++k) internal[external[k]] = k;
  cells = domain.cells;
  restRows = inOurNumbering(rest);
  orderedElements.resize(static_cast<Eigen::Index>(domain.elements.size()), elements.cols());
  for (std::size_t f = 0; f < domain.elements.size(); ++f) {
    for (Eigen::Index k = 0; k < elements.cols(); ++k) {
      orderedElements(static_cast<Eigen::Index>(f), k) = internal[elements(domain.elements[f], k)];
    }
  }
  computeWeights(restRows, orderedElements, weighting);
  vertexElements = incidentElements(orderedElements, vertexCount);
  int componentCount = 0;
  component = connectedComponents(orderedElements, vertexCount, componentCount);
  componentHasFaces.assign(static_cast<std::size_t>(componentCount), false);
  for (Eigen::Index f = 0; f < orderedElements.rows(); ++f) {
    componentHasFaces[component[orderedElements(f, 0)]] = true;
  }
  rotations.assign(static_cast<std::size_t>(vertexCount), Eigen::Matrix3d::Identity());
  freeIndex.assign(static_cast<std::size_t>(vertexCount), -1);
  eliminated.clear();
  factorValid = false;
  domainValid = true;
}

void ArapSolver::Impl::setRotationPull(Energy energy, double smoothness) {
  rotationPull.clear();
  if (energy != Energy::SmoothedRotations) return;
  rotationPull.resize(static_cast<std::size_t>(cellCount()));
  for (int i = 0; i < cellCount(); ++i) {
    const int valence = neighbours.offsets[i + 1] - neighbours.offsets[i];
    rotationPull[i] = valence > 0 ? smoothness * meshArea / valence : 0.0;
  }
}

void ArapSolver::Impl::computeWeights(const PointRows& rest, const Elements& elements, Weighting weighting) {
  const int vertexCount = static_cast<int>(rest.rows());
  edgeWeights = elements.cols() == 4 ? tetrahedronEdgeWeights(Positions(rest), Tetrahedra(elements), weighting)
                                     : Eigen::MatrixXd(cornerWeights(Positions(rest), Triangles(elements), weighting));
  L = laplacian(elements, edgeWeights, vertexCount);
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
  // Flat: no vertex farther from the plane through the centroid normal to the least principal axis than 1e-9 of
  // the diagonal.
  flat = false;
  if (rest.rows() == 0) return;
  const Eigen::RowVector3d centroid = rest.colwise().mean();
  const Eigen::MatrixX3d centred = rest.rowwise() - centroid;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axes(centred.transpose() * centred);
  const double diagonalOfRest = (rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm();
  planePoint = centroid.transpose();
  planeNormal = axes.eigenvectors().col(0);
  flat = (centred * planeNormal).cwiseAbs().maxCoeff() <= 1e-9 * diagonalOfRest;
}

namespace {

// Whether the domain is flat and every target (#constrained by 3) lies in its plane, to 1e-9 of its diagonal.
bool movesInItsPlane(const ArapSolver::Impl& impl, const Positions& targets) {
  if (!impl.flat) return false;
  if (targets.rows() == 0) return true;
  const Eigen::VectorXd offsets = (targets.rowwise() - impl.planePoint.transpose()) * impl.planeNormal;
  return offsets.cwiseAbs().maxCoeff() <= 1e-9 * impl.diagonal;
}

}  // namespace

namespace {

// Throws InputError unless every corner of `elements` (named `what`, "Triangle") is a vertex of the `vertexCount`.
void checkCorners(const Elements& elements, int vertexCount, const char* what) {
  for (Eigen::Index f = 0; f < elements.rows(); ++f) {
    for (Eigen::Index k = 0; k < elements.cols(); ++k) {
      if (elements(f, k) < 0 || elements(f, k) >= vertexCount) {
        throw InputError(std::string(what) + " " + std::to_string(f) + " refers to vertex " +
                         std::to_string(elements(f, k)) + ", but the mesh has " + std::to_string(vertexCount) +
                         " vertices.");
      }
    }
  }
}

// Throws InputError when `options` ask a tetrahedral mesh for an energy only surfaces have.
void checkVolumeEnergy(const SolverOptions& options, bool volume) {
  if (volume && options.energy == Energy::SmoothedRotations) {
    throw InputError(
        "The smoothed-rotations energy is CGAL's, for surfaces; a tetrahedral mesh takes spokes, "
        "spokes-and-rims or elements.");
  }
}

}  // namespace

ArapSolver::ArapSolver(Positions rest, Triangles triangles, SolverOptions options, ProgressCallback progress)
    : options_(options),
      progress_(std::move(progress)),
      rest_(std::move(rest)),
      triangles_(std::move(triangles)),
      positions_(rest_),
      impl_(std::make_unique<Impl>()) {
  checkCorners(triangles_, static_cast<int>(rest_.rows()), "Triangle");
  impl_->meshElements = triangles_;
  initialize();
}

ArapSolver::ArapSolver(Positions rest, Tetrahedra tetrahedra, SolverOptions options, ProgressCallback progress)
    : options_(options),
      progress_(std::move(progress)),
      rest_(std::move(rest)),
      tetrahedra_(std::move(tetrahedra)),
      positions_(rest_),
      impl_(std::make_unique<Impl>()) {
  checkCorners(tetrahedra_, static_cast<int>(rest_.rows()), "Tetrahedron");
  impl_->meshElements = tetrahedra_;
  initialize();
}

void ArapSolver::initialize() {
  checkOptions(options_);
  checkVolumeEnergy(options_, isVolume());
  if (!rest_.allFinite()) throw InputError("The mesh has a vertex position that is not a finite number.");
  const int vertexCount = static_cast<int>(rest_.rows());
  impl_->meshIncidence = incidentElements(impl_->meshElements, vertexCount);
  impl_->mark.assign(static_cast<std::size_t>(vertexCount), 0);
  impl_->internal.assign(static_cast<std::size_t>(vertexCount), -1);
  impl_->diagonal = boundingBoxDiagonal(rest_);
  impl_->meshArea = surfaceArea(rest_, impl_->meshElements);
}

ArapSolver::~ArapSolver() = default;
ArapSolver::ArapSolver(ArapSolver&&) noexcept = default;
ArapSolver& ArapSolver::operator=(ArapSolver&&) noexcept = default;

void ArapSolver::setOptions(const SolverOptions& options) {
  checkOptions(options);
  checkVolumeEnergy(options, isVolume());
  const bool weightsChanged = options.weights != options_.weights;
  const bool backendChanged = options.backend != options_.backend;
  const bool mapChanged =
      weightsChanged || options.energy != options_.energy || options.rotationSmoothness != options_.rotationSmoothness;
  // The smoothed rotations are fitted on the whole region (see placeMovable), the other energies' on the movable part.
  const bool domainChanged =
      (options.energy == Energy::SmoothedRotations) != (options_.energy == Energy::SmoothedRotations);
  options_ = options;
  if (!impl_->domainValid) return;  // The weights come with the first constraints.
  if (weightsChanged) {
    const auto start = Clock::now();
    impl_->computeWeights(impl_->restRows, impl_->orderedElements, options_.weights);
    timings_.weightsMs = millisecondsSince(start);
  }
  if (weightsChanged || backendChanged) impl_->factorValid = false;
  if (domainChanged) {
    placeMovable(impl_->movable, impl_->pinned);
    holdEliminated();
  }
  if (mapChanged) {
    impl_->setRotationPull(options_.energy, options_.rotationSmoothness);
    impl_->settling.clear();
    impl_->teams.reset(impl_->teams.maximum());
  }
  if (!impl_->factorValid) refactor();
}

namespace {

// The region of `constraints`, sorted, each once (nullopt without one).
std::optional<std::vector<int>> sortedRegion(const Constraints& constraints) {
  if (!constraints.region) return std::nullopt;
  std::vector<int> region = *constraints.region;
  if (!std::is_sorted(region.begin(), region.end())) std::sort(region.begin(), region.end());
  region.erase(std::unique(region.begin(), region.end()), region.end());
  return region;
}

// The vertices of `region` (every vertex when there is none) in order.
std::vector<int> regionVertices(const std::optional<std::vector<int>>& region, int vertexCount) {
  if (region) return *region;
  std::vector<int> all(static_cast<std::size_t>(vertexCount));
  std::iota(all.begin(), all.end(), 0);
  return all;
}

// The vertices that may move: those of `region` (sorted; every vertex's when there is none) that are not
// `constrained` (sorted). Sorted, each once.
std::vector<int> movableVertices(const std::optional<std::vector<int>>& region, const std::vector<int>& constrained,
                                 int vertexCount) {
  const std::vector<int> candidates = regionVertices(region, vertexCount);
  std::vector<int> movable;
  movable.reserve(candidates.size());
  std::set_difference(candidates.begin(), candidates.end(), constrained.begin(), constrained.end(),
                      std::back_inserter(movable));
  return movable;
}

}  // namespace

void ArapSolver::setConstraints(const Constraints& constraints, const std::string& source) {
  auto& impl = *impl_;
  const int vertexCount = static_cast<int>(rest_.rows());
  constraints.validate(vertexCount, source);
  std::vector<int> constrained = constraints.constrainedVertices();
  Positions targets = constraints.targets(rest_);
  std::optional<std::vector<int>> region = sortedRegion(constraints);
  std::vector<int> movable = movableVertices(region, constrained, vertexCount);
  // A handle dragged changes the targets only: the domain, the eliminated set and the factor stay.
  const bool pinned = !constrained.empty() || constraints.region.has_value();
  const bool regionChanged = options_.energy == Energy::SmoothedRotations && region != impl.region;
  impl.region = std::move(region);
  if (!impl.domainValid || !impl.factorValid || movable != impl.movable || pinned != impl.pinned || regionChanged) {
    placeMovable(movable, pinned);
    impl.movable = std::move(movable);
    impl.pinned = pinned;
  }
  std::vector<std::string> warnings;
  if (options_.energy == Energy::Spokes && impl.negativeEdges > 0) {
    warnings.push_back(std::to_string(impl.negativeEdges) + " of the " + std::to_string(impl.edgeCount()) +
                       " edges have a negative weight (their opposite angles add up to more than 180 degrees); with "
                       "the spokes energy such weights leave the ARAP energy unbounded below, so the shape may drift "
                       "even where no handle moves. The spokes-and-rims energy (the default) or clamped weights hold "
                       "it.");
  }
  impl.fitInPlane.reset();
  if (movesInItsPlane(impl, targets)) impl.fitInPlane = impl.planeNormal;
  if (options_.energy == Energy::Elements && !impl.fitInPlane) {
    warnings.push_back("The elements energy fits each triangle on its own, so once a surface is out of its plane "
                       "nothing resists a fold along an edge: the shape may crease, and it is not determined there. "
                       "It is meant for flat meshes moved in their plane; spokes-and-rims (the default) keeps a "
                       "curved surface smooth.");
  }
  warnings.insert(warnings.end(), impl.heldWarnings.begin(), impl.heldWarnings.end());
  impl.constrainedIds = std::move(constrained);
  impl.constrainedTargets = std::move(targets);
  holdEliminated();
  warnings_ = std::move(warnings);
}

void ArapSolver::placeMovable(const std::vector<int>& movable, bool pinned) {
  auto& impl = *impl_;
  impl.beforeSolve.mark();
  const int vertexCount = static_cast<int>(rest_.rows());
  // The smoothed rotations couple every rotation to its neighbours', so they are fitted over the whole region (the
  // mesh without one) and its ring, as CGAL's SRE_ARAP fits them, constrained vertices too.
  const bool smoothed = options_.energy == Energy::SmoothedRotations;
  const SolveDomain domain = findSolveDomain(smoothed ? regionVertices(impl.region, vertexCount) : movable,
                                             impl.meshElements, impl.meshIncidence, impl.mark);
  if (!impl.domainValid || domain.cells != impl.cells) {
    if (progress_) {
      progress_("computing weights for " + std::to_string(domain.cells.size() + domain.ring.size()) + " vertices");
    }
    const auto start = Clock::now();
    impl.buildDomain(domain, rest_, impl.meshElements, options_.weights);
    impl.setRotationPull(options_.energy, options_.rotationSmoothness);
    timings_.weightsMs = millisecondsSince(start);
  }
  const auto domainSize = static_cast<int>(impl.external.size());
  std::vector<char> isMovable(static_cast<std::size_t>(domainSize), 0);
  for (const int v : movable) isMovable[impl.internal[v]] = 1;

  // Components without a vertex that cannot move are held where they are, so the free block stays definite.
  std::vector<bool> anchored(impl.componentHasFaces.size(), false);
  for (int k = 0; k < domainSize; ++k) {
    if (!isMovable[k]) anchored[impl.component[k]] = true;
  }
  std::vector<int> componentSize(anchored.size(), 0);
  std::vector<int> componentExample(anchored.size(), vertexCount);
  std::vector<int> eliminated;  // In our numbering.
  for (int k = 0; k < domainSize; ++k) {
    const int c = impl.component[k];
    if (!isMovable[k] || !anchored[c]) eliminated.push_back(k);
    if (anchored[c]) continue;
    componentExample[c] = std::min(componentExample[c], impl.external[k]);
    ++componentSize[c];
  }
  impl.heldWarnings.clear();
  if (pinned) {
    for (std::size_t c = 0; c < anchored.size(); ++c) {
      if (anchored[c] || !impl.componentHasFaces[c]) continue;
      impl.heldWarnings.push_back("The connected component of vertex " + std::to_string(componentExample[c]) + " (" +
                                  std::to_string(componentSize[c]) +
                                  " vertices) has no constrained vertex; it is held rigidly where it is.");
    }
  }
  if (!impl.factorValid || eliminated != impl.eliminated) {
    impl.eliminated = std::move(eliminated);
    refactor();
  }
}

void ArapSolver::holdEliminated() {
  auto& impl = *impl_;
  const auto& ids = impl.constrainedIds;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    positions_.row(ids[k]) = impl.constrainedTargets.row(static_cast<Eigen::Index>(k));
  }
  // In the domain: the constrained vertices at their targets, the others where the positions have them.
  auto& E = impl.eliminatedTargets;
  E.resize(static_cast<Eigen::Index>(impl.eliminated.size()), 3);
  for (std::size_t r = 0; r < impl.eliminated.size(); ++r) {
    E.row(static_cast<Eigen::Index>(r)) = positions_.row(impl.external[impl.eliminated[r]]);
  }
  impl.rhsConstant = impl.Lfc * E;
}

void ArapSolver::refactor() {
  auto& impl = *impl_;
  const auto vertexCount = static_cast<int>(impl.external.size());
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
  const FactorPhases phases = freeCount > 0 ? impl.backend->phases() : FactorPhases{};
  timings_.analyzeMs = phases.analyzeMs;
  timings_.numericMs = phases.numericMs;
  timings_.factorSetupMs = phases.setupMs;
  timings_.ordering = phases.ordering;
  timings_.factorEntries = phases.factorEntries;
  impl.settling.clear();
  impl.teams.reset(impl.teams.maximum());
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
  holdEliminated();
}

void ArapSolver::resetToRest() {
  setPositions(rest_);
  // The rest pose's fitted rotations (what the smoothed rotations start their next sweep from).
  std::fill(impl_->rotations.begin(), impl_->rotations.end(), Eigen::Matrix3d::Identity());
}

void ArapSolver::setRestPositions(Positions rest) {
  if (rest.rows() != rest_.rows() || rest.cols() != 3) {
    throw std::invalid_argument("ArapSolver::setRestPositions: expected " + std::to_string(rest_.rows()) +
                                " rows of 3, found " + std::to_string(rest.rows()) + " of " +
                                std::to_string(rest.cols()) + ".");
  }
  if (!rest.allFinite()) throw InputError("The new rest pose has a vertex position that is not a finite number.");
  rest_ = std::move(rest);
  impl_->diagonal = boundingBoxDiagonal(rest_);
  impl_->meshArea = surfaceArea(rest_, impl_->meshElements);
  impl_->domainValid = false;  // Its weights were the old rest pose's.
  impl_->factorValid = false;
  impl_->settling.clear();
}

void ArapSolver::bake() { setRestPositions(positions_); }

namespace {

// The most Gauss–Seidel sweeps wholeMeshLocalStep spends on the smoothed rotations of one shape.
constexpr int kSmoothingSweeps = 200;

// One local step over the whole mesh (every vertex a cell) for `positions` (#V by 3): the energy of every cell,
// returned, and, unless `rotations` is null, every vertex's rotation in the caller's numbering into it (for the
// elements energy, the rotation that best fits the edges of the vertex's triangles; for the smoothed rotations,
// sweeps until the energy stops falling). Cost: the whole mesh's weights.
double wholeMeshLocalStep(const Positions& rest, const Elements& elements, const SolverOptions& options,
                          const Positions& positions, std::vector<Eigen::Matrix3d>* rotations) {
  ArapSolver::Impl whole;
  const auto vertexCount = static_cast<int>(rest.rows());
  SolveDomain domain;
  domain.cells.resize(static_cast<std::size_t>(vertexCount));
  std::iota(domain.cells.begin(), domain.cells.end(), 0);
  domain.elements.resize(static_cast<std::size_t>(elements.rows()));
  std::iota(domain.elements.begin(), domain.elements.end(), 0);
  whole.internal.assign(static_cast<std::size_t>(vertexCount), -1);
  whole.buildDomain(domain, rest, elements, options.weights);
  whole.meshArea = surfaceArea(rest, elements);
  whole.setRotationPull(options.energy, options.rotationSmoothness);
  std::vector<Eigen::Matrix3d> ours;
  const PointRows current = whole.inOurNumbering(positions);
  double energy = whole.localStep(options.energy, whole.orderedElements, whole.restRows, current, ours,
                                  whole.elementCovariances, whole.energyParts);
  // The smoothed rotations depend on one another: sweep them (from the rest pose's) until the energy stops falling.
  for (int sweep = 1; options.energy == Energy::SmoothedRotations && sweep < kSmoothingSweeps; ++sweep) {
    const double previous = energy;
    energy = whole.localStep(options.energy, whole.orderedElements, whole.restRows, current, ours,
                             whole.elementCovariances, whole.energyParts);
    if (!(energy < previous - 1e-12 * previous)) break;
  }
  if (!rotations) return energy;
  if (options.energy == Energy::Elements) {
    whole.localStep(Energy::SpokesAndRims, whole.orderedElements, whole.restRows, current, ours,
                    whole.elementCovariances, whole.energyParts);
  }
  rotations->resize(ours.size());
  for (std::size_t k = 0; k < ours.size(); ++k) (*rotations)[whole.external[k]] = ours[k];
  return energy;
}

}  // namespace

double ArapSolver::energy(const Positions& positions) const {
  return wholeMeshLocalStep(rest_, impl_->meshElements, options_, positions, nullptr);
}

std::vector<Eigen::Matrix3d> ArapSolver::fittedRotations(const Positions& positions) const {
  if (positions.rows() != rest_.rows()) {
    throw std::invalid_argument("fittedRotations: the mesh has " + std::to_string(rest_.rows()) + " vertices but " +
                                std::to_string(positions.rows()) + " positions were given.");
  }
  std::vector<Eigen::Matrix3d> rotations;
  wholeMeshLocalStep(rest_, impl_->meshElements, options_, positions, &rotations);
  return rotations;
}

int ArapSolver::freeVertexCount() const { return static_cast<int>(impl_->freeVertices.size()); }

int ArapSolver::domainVertexCount() const { return static_cast<int>(impl_->external.size()); }

std::vector<Eigen::Matrix3d> fitVertexRotations(const Positions& rest, const Triangles& triangles,
                                                const Positions& deformed, const SolverOptions& options) {
  return ArapSolver(rest, triangles, options).fittedRotations(deformed);
}

MeshDocument deformedDocument(const MeshDocument& document, const Positions& deformed, const SolverOptions& options) {
  MeshDocument moved = document;
  applyDeformation(moved, deformed,
                   document.storesNormals()
                       ? fitVertexRotations(document.positions, document.triangles, deformed, options)
                       : std::vector<Eigen::Matrix3d>{});
  return moved;
}

std::vector<Positions> bakeStages(ArapSolver& solver, const std::vector<Constraints>& stages,
                                  const std::string& source) {
  std::vector<Positions> rests;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    solver.setConstraints(stages[i], source + ": baked[" + std::to_string(i) + "]");
    solver.solve();
    solver.bake();
    rests.push_back(solver.restPositions());
  }
  return rests;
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
