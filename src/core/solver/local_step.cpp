// The local step of ArapSolver::Impl: the best-fitting rotation of each cell and the energy of the shape under them.

#include <algorithm>
#include <array>

#include "arap/cotan_weights.h"
#include "arap/rotations.h"
#include "fixed_order_sum.h"
#include "solver_impl.h"
#include "vector_clones.h"

namespace arap {
namespace {

// Vertices whose covariances the local step gathers, then fits at once.
constexpr int kRotationBlock = 64;

// Elements whose energies one thread sums in order (spokes-and-rims, elements): a part of the energy's
// fixedOrderSum.
constexpr int kEnergyChunk = 512;

// One block of the spokes local step (see localStep), the cells [first, end): their rotations into R, their energy
// returned. A function of its own so that its vector clone is what runs on fixedOrderSum's team.
ARAP_VECTOR_CLONES double spokesBlock(const ArapSolver::Impl& impl, int first, int end, const PointRows& rest,
                                      const PointRows& current, std::vector<Eigen::Matrix3d>& R) {
  const int count = end - first;
  std::array<Eigen::Matrix3d, kRotationBlock> S;
  int k = 0;
  do {  // A part is never empty (and so the compiler sees S written before fitRotations reads it).
    S[k] = impl.spokesCovariance(first + k, rest, current);
  } while (++k < count);
  impl.keepInPlane(S.data(), count);
  arap::fitRotations(S.data(), R.data() + first, count);
  double sum = 0;
  for (k = 0; k < count; ++k) sum += impl.spokesEnergy(first + k, rest, current, R[first + k]);
  return sum;
}

// The edges of a simplex of `Corners` corners (3 or 4).
template <int Corners>
constexpr int kEdgesOf = Corners == 3 ? 3 : 6;

// The spokes-and-rims energy of the elements [first, end), summed in order. Inlined into the vector clones below,
// one per kind of element (a template's own clones are not chosen alike by every build).
template <int Corners>
[[gnu::always_inline]] inline double cellsOfElementsEnergy(const ArapSolver::Impl& impl, int first, int end,
                                                           const Elements& T, const PointRows& rest,
                                                           const PointRows& current,
                                                           const std::vector<Eigen::Matrix3d>& R) {
  double sum = 0;
  for (int f = first; f < end; ++f) sum += impl.elementEnergy<Corners>(f, T, rest, current, R);
  return sum;
}

// The elements energy of the elements [first, end), each under its own rotation R[f], summed in order (inlined as
// cellsOfElementsEnergy).
template <int Corners>
[[gnu::always_inline]] inline double elementsEnergy(const ArapSolver::Impl& impl, int first, int end, const Elements& T,
                                                    const PointRows& rest, const PointRows& current,
                                                    const std::vector<Eigen::Matrix3d>& R) {
  double sum = 0;
  for (int f = first; f < end; ++f) {
    for (int k = 0; k < kEdgesOf<Corners>; ++k) {
      const int a = T(f, kSimplexEdges[k][0]);
      const int b = T(f, kSimplexEdges[k][1]);
      const Eigen::Vector3d e = (rest.row(a) - rest.row(b)).transpose();
      const Eigen::Vector3d eDeformed = (current.row(a) - current.row(b)).transpose();
      sum += impl.edgeWeights(f, k) * (eDeformed - R[f] * e).squaredNorm();
    }
  }
  return sum;
}

// The two energies over triangles and over tetrahedra, each a vector clone (as spokesBlock).
ARAP_VECTOR_CLONES double trianglesCellsEnergy(const ArapSolver::Impl& impl, int first, int end, const Elements& T,
                                               const PointRows& rest, const PointRows& current,
                                               const std::vector<Eigen::Matrix3d>& R) {
  return cellsOfElementsEnergy<3>(impl, first, end, T, rest, current, R);
}
ARAP_VECTOR_CLONES double tetrahedraCellsEnergy(const ArapSolver::Impl& impl, int first, int end, const Elements& T,
                                                const PointRows& rest, const PointRows& current,
                                                const std::vector<Eigen::Matrix3d>& R) {
  return cellsOfElementsEnergy<4>(impl, first, end, T, rest, current, R);
}
ARAP_VECTOR_CLONES double trianglesElementsEnergy(const ArapSolver::Impl& impl, int first, int end, const Elements& T,
                                                  const PointRows& rest, const PointRows& current,
                                                  const std::vector<Eigen::Matrix3d>& R) {
  return elementsEnergy<3>(impl, first, end, T, rest, current, R);
}
ARAP_VECTOR_CLONES double tetrahedraElementsEnergy(const ArapSolver::Impl& impl, int first, int end, const Elements& T,
                                                   const PointRows& rest, const PointRows& current,
                                                   const std::vector<Eigen::Matrix3d>& R) {
  return elementsEnergy<4>(impl, first, end, T, rest, current, R);
}

// The smoothed-rotations energy of the cells [first, end): each cell's spokes under its rotation, and half its pull
// towards each neighbouring cell's rotation, pull_i/2 · |R_i − R_j|² (the other half is the neighbour's).
ARAP_VECTOR_CLONES double smoothedRotationsEnergy(const ArapSolver::Impl& impl, int first, int end,
                                                  const PointRows& rest, const PointRows& current,
                                                  const std::vector<Eigen::Matrix3d>& R) {
  const int firstRing = impl.cellCount();
  double sum = 0;
  for (int i = first; i < end; ++i) {
    sum += impl.spokesEnergy(i, rest, current, R[i]);
    double apart = 0;
    for (int k = impl.neighbours.offsets[i]; k < impl.neighbours.offsets[i + 1]; ++k) {
      const int j = impl.neighbours.items[k];
      if (j < firstRing) apart += (R[i] - R[j]).squaredNorm();
    }
    sum += 0.5 * impl.rotationPull[i] * apart;
  }
  return sum;
}

}  // namespace

void ArapSolver::Impl::smoothRotations(const PointRows& rest, const PointRows& current,
                                       std::vector<Eigen::Matrix3d>& R) const {
  const int firstRing = cellCount();
  for (const int v : cells) {
    const int i = internal[v];
    Eigen::Matrix3d S = spokesCovariance(i, rest, current);
    for (int k = neighbours.offsets[i]; k < neighbours.offsets[i + 1]; ++k) {
      const int j = neighbours.items[k];
      if (j < firstRing) S.noalias() += rotationPull[i] * R[j].transpose();
    }
    keepInPlane(&S, 1);
    R[i] = arap::fitRotation(S);
  }
}

void ArapSolver::Impl::keepInPlane(Eigen::Matrix3d* S, int count) const {
  if (!fitInPlane) return;
  const Eigen::Matrix3d normal = *fitInPlane * fitInPlane->transpose();
  for (int k = 0; k < count; ++k) S[k] += S[k].norm() * normal;
}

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

double ArapSolver::Impl::spokesEnergy(int i, const PointRows& rest, const PointRows& current,
                                      const Eigen::Matrix3d& R) const {
  double energy = 0;
  for (int k = neighbours.offsets[i]; k < neighbours.offsets[i + 1]; ++k) {
    const int j = neighbours.items[k];
    const Eigen::Vector3d e = (rest.row(i) - rest.row(j)).transpose();
    const Eigen::Vector3d eDeformed = (current.row(i) - current.row(j)).transpose();
    energy += neighbourWeights[k] * (eDeformed - R * e).squaredNorm();
  }
  return energy;
}

template <int Corners>
[[gnu::always_inline]] inline Eigen::Matrix3d ArapSolver::Impl::elementCovariance(Eigen::Index f, const Elements& T,
                                                                                  const PointRows& rest,
                                                                                  const PointRows& current) const {
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (int k = 0; k < kEdgesOf<Corners>; ++k) {
    const int a = T(f, kSimplexEdges[k][0]);
    const int b = T(f, kSimplexEdges[k][1]);
    const Eigen::Vector3d e = (rest.row(a) - rest.row(b)).transpose();
    const Eigen::Vector3d eDeformed = (current.row(a) - current.row(b)).transpose();
    S.noalias() += edgeWeights(f, k) * e * eDeformed.transpose();
  }
  return S;
}

template <int Corners>
[[gnu::always_inline]] inline double ArapSolver::Impl::elementEnergy(Eigen::Index f, const Elements& T,
                                                                     const PointRows& rest, const PointRows& current,
                                                                     const std::vector<Eigen::Matrix3d>& R) const {
  const int firstRing = cellCount();  // Read once: the loop below compares every corner with it for every edge.
  double energy = 0;
  for (int k = 0; k < kEdgesOf<Corners>; ++k) {
    const int a = T(f, kSimplexEdges[k][0]);
    const int b = T(f, kSimplexEdges[k][1]);
    const Eigen::Vector3d e = (rest.row(a) - rest.row(b)).transpose();
    const Eigen::Vector3d eDeformed = (current.row(a) - current.row(b)).transpose();
    for (int m = 0; m < Corners; ++m) {
      if (T(f, m) < firstRing) energy += edgeWeights(f, k) * (eDeformed - R[T(f, m)] * e).squaredNorm();
    }
  }
  return energy;
}

template <int Corners>
[[gnu::always_inline]] inline double ArapSolver::Impl::localStepOf(Energy energy, const Elements& T,
                                                                   const PointRows& rest, const PointRows& current,
                                                                   std::vector<Eigen::Matrix3d>& R,
                                                                   std::vector<Eigen::Matrix3d>& elementS,
                                                                   std::vector<double>& partial) const {
  const auto elementCount = static_cast<int>(T.rows());
  R.resize(static_cast<std::size_t>(energy == Energy::Elements ? elementCount : rest.rows()),
           Eigen::Matrix3d::Identity());
  if (energy == Energy::SmoothedRotations) {
    smoothRotations(rest, current, R);
    return fixedOrderSum(cellCount(), kRotationBlock, partial, [&](int, int first, int end) {
      return smoothedRotationsEnergy(*this, first, end, rest, current, R);
    });
  }
  if (energy == Energy::Spokes) {
    return fixedOrderSum(cellCount(), kRotationBlock, partial, [&](int, int first, int end) {
      return spokesBlock(*this, first, end, rest, current, R);
    });
  }
  elementS.resize(static_cast<std::size_t>(elementCount));
#pragma omp parallel for schedule(static) if (elementCount >= kParallelThreshold)
  for (int f = 0; f < elementCount; ++f) elementS[f] = elementCovariance<Corners>(f, T, rest, current);
  if (energy == Energy::Elements) {
    const int blockCount = (elementCount + kRotationBlock - 1) / kRotationBlock;
#pragma omp parallel for schedule(static) if (elementCount >= kParallelThreshold)
    for (int block = 0; block < blockCount; ++block) {
      const int first = block * kRotationBlock;
      const int count = std::min(kRotationBlock, elementCount - first);
      std::array<Eigen::Matrix3d, kRotationBlock> S;
      std::copy(elementS.begin() + first, elementS.begin() + first + count, S.begin());
      keepInPlane(S.data(), count);
      arap::fitRotations(S.data(), R.data() + first, count);
    }
    return fixedOrderSum(elementCount, kEnergyChunk, partial, [&](int, int first, int end) {
      return Corners == 3 ? trianglesElementsEnergy(*this, first, end, T, rest, current, R)
                          : tetrahedraElementsEnergy(*this, first, end, T, rest, current, R);
    });
  }
  const int blockCount = (cellCount() + kRotationBlock - 1) / kRotationBlock;
#pragma omp parallel for schedule(static) if (cellCount() >= kParallelThreshold)
  for (int block = 0; block < blockCount; ++block) {
    const int first = block * kRotationBlock;
    const int count = std::min(kRotationBlock, cellCount() - first);
    std::array<Eigen::Matrix3d, kRotationBlock> S;
    for (int k = 0; k < count; ++k) {
      S[k].setZero();
      const int i = first + k;
      for (int p = vertexElements.offsets[i]; p < vertexElements.offsets[i + 1]; ++p) {
        S[k] += elementS[vertexElements.items[p]];
      }
    }
    keepInPlane(S.data(), count);
    arap::fitRotations(S.data(), R.data() + first, count);
  }
  return fixedOrderSum(elementCount, kEnergyChunk, partial, [&](int, int first, int end) {
    return Corners == 3 ? trianglesCellsEnergy(*this, first, end, T, rest, current, R)
                        : tetrahedraCellsEnergy(*this, first, end, T, rest, current, R);
  });
}

ARAP_VECTOR_CLONES double ArapSolver::Impl::localStep(Energy energy, const Elements& T, const PointRows& rest,
                                                      const PointRows& current, std::vector<Eigen::Matrix3d>& R,
                                                      std::vector<Eigen::Matrix3d>& elementS,
                                                      std::vector<double>& partial) const {
  if (T.cols() == 4) return localStepOf<4>(energy, T, rest, current, R, elementS, partial);
  return localStepOf<3>(energy, T, rest, current, R, elementS, partial);
}

}  // namespace arap
