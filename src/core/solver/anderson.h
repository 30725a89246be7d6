#pragma once
// Anderson acceleration (Anderson 1965; Walker & Ni 2011) of a fixed-point map z -> G(z), as Peng et al.
// ("Anderson Acceleration for Geometry Optimization and Physics Simulation", 2018) speed up local/global solvers:
// the next input is the map's latest output corrected by the differences of its recent outputs, with the weights
// that make the combination of their residuals f = G(z) − z smallest. No gradient is needed, only the map.
//
// The history keeps the differences ΔF and ΔG of successive residuals and outputs, each computed in double
// precision from the latest evaluation and then kept in single precision (the iteration streams them several times
// per step; the combination needs no more, and a safeguard in the caller judges every proposal). The latest
// residual and output are kept exactly. Every inner product is a fixed-order sum: the same bits for any number of
// threads.

#include <Eigen/Core>
#include <vector>

namespace arap {

class AndersonMixing {
 public:
  // Remembers up to `capacity` (>= 1) differences of vectors of `size` values.
  AndersonMixing(int capacity, Eigen::Index size);

  // Forgets every evaluation (the map changed, or a proposal was refused).
  void clear();

  // Differences remembered (one fewer than the evaluations recorded since clear(), at most the capacity).
  int size() const { return static_cast<int>(order_.size()); }

  // The map took `input` to `output` (`size` values each).
  void record(const double* input, const double* output);

  // |output − input|² (`size` values each): the squared residual of a map's evaluation.
  double residualSquared(const double* input, const double* output);

  // The squared residual of the latest record().
  double latestResidualSquared() const { return latestResidualSquared_; }

  // Writes the latest output into `out` (`size` values). Needs one record() since construction.
  void latestOutput(double* out) const;

  // Writes the next input into `next`: the latest output minus Σ γ_i ΔG_i, with γ the least-squares weights of the
  // latest residual on the ΔF_i (Tikhonov-regularized by a relative 1e-10, against a history that has become nearly
  // dependent). With nothing remembered, the latest output. Needs one record() first.
  void propose(double* next);

  // The largest modulus of an eigenvalue of the map's Jacobian J seen from the remembered differences: the
  // Rayleigh–Ritz values of J on the span of the input differences ΔZ = ΔG − ΔF (the errors' slowest parts, as
  // the steps follow them). NaN with nothing remembered.
  double contractionRate() const;

 private:
  int capacity_;
  Eigen::Index size_;
  bool hasLatest_ = false;
  double latestResidualSquared_ = 0;
  Eigen::VectorXd latestResidual_, latestOutput_;    // f and G(z) of the latest record().
  std::vector<int> order_;                           // The slots of the remembered differences, oldest first.
  Eigen::MatrixXf residualChanges_, outputChanges_;  // size by capacity: ΔF_i and ΔG_i, by slot.
  std::vector<const float*> residualColumns_, outputColumns_;  // Their columns, in order_'s order.
  // By slot: ff_(i, j) = ΔF_iᵀΔF_j, gf_(i, j) = ΔG_iᵀΔF_j, gg_(i, j) = ΔG_iᵀΔG_j, all of the rounded vectors.
  Eigen::MatrixXd ff_, gf_, gg_;
  std::vector<double> parts_, sums_;  // fixedOrderSums' scratch, and record()'s sums.
};

}  // namespace arap
