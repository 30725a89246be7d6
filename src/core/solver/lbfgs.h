#pragma once
// The limited-memory BFGS direction (Nocedal 1980) for the ARAP energy, with the factored Laplacian as the initial
// inverse Hessian, as Liu, Bouaziz & Kavan ("Quasi-Newton Methods for Real-time Simulation of Hyperelastic
// Materials", 2017) precondition L-BFGS with the projective-dynamics matrix. With no history the direction is the
// plain local/global step; each remembered pair bends it towards the energy's curvature seen along the last steps.
//
// Vectors are the free coordinates of a solve (#free by 3, column-major, `size` = 3·#free values). The pairs are
// kept in single precision: the iteration streams them several times per step, and the direction needs no more
// (it is a descent direction whatever its rounding, and the line search judges it); every inner product is taken
// of the rounded vectors, so that the inverse Hessian is exactly the L-BFGS matrix of the pairs it holds.

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace arap {

class LbfgsHistory {
 public:
  // Remembers up to `capacity` (>= 1) pairs of vectors of `size` values (a multiple of 3).
  LbfgsHistory(int capacity, Eigen::Index size);

  // Forgets every pair (the energy changed: new constraints, or the iterate was replaced).
  void clear();

  // Pairs remembered.
  int size() const { return static_cast<int>(order_.size()); }

  // An accepted step: the new and the previous iterate, gradient (Lff·x − b) and right-hand side b.
  struct Step {
    const double* x;
    const double* previousX;
    const double* gradient;
    const double* previousGradient;
    const double* rhs;
    const double* previousRhs;
  };

  // What record() measured of a step s = x − previousX.
  struct StepSize {
    double largestMove = 0;  // max over vertices of |s_i|
    double squaredNorm = 0;  // Σ_i |s_i|²
  };

  // In one pass over the step's vectors and the remembered pairs: the step s and gradient change y, kept as a pair
  // when sᵀy is positive enough to keep the inverse Hessian positive definite; the inner products direction() needs
  // for `step.gradient`, and those rayleighRitzRate() needs (with L·s = y + b − previous b).
  StepSize record(const Step& step);

  // Writes z = H·gradient into `z` (the step is −z) and returns gradientᵀz, where H is the L-BFGS inverse Hessian
  // built on H0 = γ·`applyH0` (which maps its first argument into its second; γ from the newest pair, 1 with none)
  // and `gradient` is the one of the latest record() (or any gradient when nothing is remembered). Cost: one
  // applyH0 and three passes over the pairs.
  double direction(const double* gradient, const std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)>& applyH0,
                   Eigen::VectorXd& z);

  // The largest eigenvalue of the plain map's Jacobian J = I − L⁻¹·H seen from the remembered steps: 1 − the
  // smallest Rayleigh–Ritz value of L⁻¹·H on their span (H·s_i taken as y_i). The steps follow the error, so their
  // span holds its slowest parts. NaN with nothing remembered.
  double rayleighRitzRate() const;

 private:
  int capacity_;
  Eigen::Index size_;
  std::vector<int> order_;           // The slots of the remembered pairs, oldest first.
  int spare_ = 0;                    // The slot record() writes into; it joins order_ when the pair is kept.
  Eigen::MatrixXf steps_, changes_;  // size by capacity + 1: s_i and y_i, by slot.
  Eigen::MatrixXd sy_;               // sy_(i, j) = s_iᵀ y_j, by slot.
  Eigen::MatrixXd sls_;              // sls_(i, j) = s_iᵀ L s_j, by slot.
  std::vector<double> gradientDots_;  // s_iᵀ ∇ by slot, for the gradient of the latest record().
  Eigen::VectorXd q_;                // Work vector.
};

}  // namespace arap
