#pragma once
// The limited-memory BFGS direction (Nocedal 1980) for the ARAP energy, with the factored Laplacian as the initial
// inverse Hessian, as Liu, Bouaziz & Kavan ("Quasi-Newton Methods for Real-time Simulation of Hyperelastic
// Materials", 2017) precondition L-BFGS with the projective-dynamics matrix. With no history the direction is the
// plain local/global step; each remembered pair bends it towards the energy's curvature seen along the last steps.

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace arap {

class LbfgsHistory {
 public:
  // Remembers up to `capacity` (>= 1) pairs of vectors of length `size`.
  LbfgsHistory(int capacity, Eigen::Index size);

  // Forgets every pair (the energy changed: new constraints, or the iterate was replaced).
  void clear();

  // Pairs remembered.
  int size() const { return stored_; }

  // After an accepted step s = x_new − x_old: records it with the gradient change y = ∇_new − ∇_old when sᵀy is
  // positive enough to keep the inverse Hessian positive definite (returns whether it did), and prepares the inner
  // products that direction() needs for `gradient` = ∇_new. `laplacianStep` is L·s, for rayleighRitzRate().
  // Cost: one pass over the remembered vectors.
  bool update(const Eigen::Ref<const Eigen::VectorXd>& s, const Eigen::Ref<const Eigen::VectorXd>& y,
              const Eigen::Ref<const Eigen::VectorXd>& laplacianStep, const Eigen::Ref<const Eigen::VectorXd>& gradient);

  // Writes z = H·gradient into `z` (the step is −z), where H is the L-BFGS inverse Hessian built on H0 =
  // `applyH0` (which maps its first argument into its second) and `gradient` is the one given to the latest
  // update() (or any gradient when nothing is remembered). Cost: one H0, and 3·size() + 3 passes over vectors.
  void direction(const Eigen::Ref<const Eigen::VectorXd>& gradient,
                 const std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>& applyH0, Eigen::VectorXd& z);

  // The largest eigenvalue of the plain map's Jacobian J = I − L⁻¹·H seen from the remembered steps: 1 − the
  // smallest Rayleigh–Ritz value of L⁻¹·H on their span (H·s_i taken as y_i). The steps follow the error, so their
  // span holds its slowest parts. NaN with nothing remembered.
  double rayleighRitzRate() const;

 private:
  int slot(int age) const;  // Ring slot of the age-th oldest pair.

  int capacity_;
  int stored_ = 0;
  int newest_ = -1;                  // Ring slot of the newest pair.
  Eigen::MatrixXd steps_, changes_;  // size by capacity: s_i and y_i, in ring slots.
  Eigen::MatrixXd sy_;               // sy_(i, j) = s_iᵀ y_j, by ring slot.
  Eigen::MatrixXd sls_;              // sls_(i, j) = s_iᵀ L s_j, by ring slot.
  std::vector<double> gradientDots_;  // s_iᵀ ∇ by ring slot, for the gradient of the latest update().
  Eigen::VectorXd q_;                // Work vector.
};

}  // namespace arap
