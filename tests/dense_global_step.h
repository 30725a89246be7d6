#pragma once
// The global step of the dense references: L x = b over the free vertices, the constrained rows eliminated, for an
// independent check of the solver's iteration.

#include <Eigen/Dense>
#include <map>
#include <vector>

#include "arap/constraints.h"
#include "arap/mesh.h"

namespace arap::test {

class DenseGlobalStep {
 public:
  /// For the Laplacian `L` (#V by #V) of `mesh` under the constraints `c`.
  DenseGlobalStep(const Eigen::MatrixXd& L, const MeshData& mesh, const Constraints& c) {
    const Positions targets = c.targets(mesh.positions);
    const auto ids = c.constrainedVertices();
    std::map<int, Eigen::RowVector3d> fixed;
    for (std::size_t r = 0; r < ids.size(); ++r) fixed[ids[r]] = targets.row(static_cast<Eigen::Index>(r));
    for (int v = 0; v < mesh.positions.rows(); ++v) {
      if (!fixed.count(v)) free_.push_back(v);
    }
    Eigen::MatrixXd Lff(free_.size(), free_.size());
    coupling_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(free_.size()), 3);
    for (std::size_t a = 0; a < free_.size(); ++a) {
      for (std::size_t b = 0; b < free_.size(); ++b) Lff(a, b) = L(free_[a], free_[b]);
      for (const auto& [v, target] : fixed) coupling_.row(static_cast<Eigen::Index>(a)) += L(free_[a], v) * target;
    }
    factor_.compute(Lff);
    start_ = mesh.positions;
    for (const auto& [v, target] : fixed) start_.row(v) = target;
    inThePlaneZ_ = mesh.positions.col(2).cwiseAbs().maxCoeff() == 0 && start_.col(2).cwiseAbs().maxCoeff() == 0;
  }

  /// The free vertices, in the order of b's rows.
  const std::vector<int>& freeVertices() const { return free_; }
  /// The rest positions with the constrained vertices at their targets: where the iteration starts.
  const Positions& start() const { return start_; }
  /// A flat mesh in z = 0 moved in its plane: its rotations are fitted in the plane.
  bool inThePlaneZ() const { return inThePlaneZ_; }

  /// Solves for the free vertices with the right-hand side `b` (one row per free vertex, without the constrained
  /// columns) into `positions`.
  void solve(const Eigen::MatrixXd& b, Positions& positions) const {
    const Eigen::MatrixXd x = factor_.solve(b - coupling_);
    for (std::size_t a = 0; a < free_.size(); ++a) positions.row(free_[a]) = x.row(static_cast<Eigen::Index>(a));
  }

 private:
  std::vector<int> free_;
  Eigen::MatrixXd coupling_;  // L_fc · targets.
  Eigen::LDLT<Eigen::MatrixXd> factor_;
  Positions start_;
  bool inThePlaneZ_ = false;
};

}  // namespace arap::test
