#include "smooth_shape.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <vector>

#include "arap/cotan_weights.h"
#include "arap/errors.h"

namespace arap::bench {
namespace {

// L (order 1) or L M⁻¹ L (order 2): the operator whose null space on the free vertices is the smooth displacement.
Eigen::SparseMatrix<double> smoothingOperator(const Positions& rest, const Triangles& triangles, int order) {
  const auto n = static_cast<int>(rest.rows());
  const Eigen::SparseMatrix<double> L = laplacian(triangles, cornerWeights(rest, triangles, Weighting::Cotangent), n);
  if (order == 1) return L;
  Eigen::VectorXd inverseMass = Eigen::VectorXd::Zero(n);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    const Eigen::Vector3d a = rest.row(triangles(f, 0)), b = rest.row(triangles(f, 1)), c = rest.row(triangles(f, 2));
    const double third = (b - a).cross(c - a).norm() / 6;
    for (int k = 0; k < 3; ++k) inverseMass[triangles(f, k)] += third;
  }
  for (int v = 0; v < n; ++v) inverseMass[v] = inverseMass[v] > 0 ? 1 / inverseMass[v] : 0;
  return L * inverseMass.asDiagonal() * L;
}

// The values u (#V by known's columns) with Q u = 0 on the rows not in `fixed` (sorted) and u = known there.
Eigen::MatrixXd solveWithKnown(const Eigen::SparseMatrix<double>& Q, const std::vector<int>& fixed,
                               const Eigen::MatrixXd& known) {
  const auto n = static_cast<int>(Q.rows());
  std::vector<int> freeRow(static_cast<std::size_t>(n), 0), knownRow(static_cast<std::size_t>(n), -1);
  for (std::size_t k = 0; k < fixed.size(); ++k) knownRow[fixed[k]] = static_cast<int>(k);
  int free = 0;
  for (int v = 0; v < n; ++v) freeRow[v] = knownRow[v] >= 0 ? -1 : free++;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(free, known.cols());
  for (int column = 0; column < Q.outerSize(); ++column) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(Q, column); it; ++it) {
      const int row = freeRow[it.row()];
      if (row < 0) continue;
      if (freeRow[column] >= 0) {
        entries.emplace_back(row, freeRow[column], it.value());
      } else {
        rhs.row(row) -= it.value() * known.row(knownRow[column]);
      }
    }
  }
  // A free part that reaches no constrained vertex (a loose component, a vertex in no triangle) stays where it is:
  // a diagonal far below Q's own makes its block regular and changes the rest by nothing measurable.
  double largest = 0;
  for (const auto& entry : entries) largest = std::max(largest, std::abs(entry.value()));
  for (int row = 0; row < free; ++row) entries.emplace_back(row, row, 1e-12 * largest);
  Eigen::SparseMatrix<double> A(free, free);
  A.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor(A);
  if (factor.info() != Eigen::Success) throw NumericalError("The smooth first shape's matrix is singular.");
  const Eigen::MatrixXd solved = factor.solve(rhs);
  Eigen::MatrixXd out(n, known.cols());
  for (int v = 0; v < n; ++v) out.row(v) = freeRow[v] >= 0 ? solved.row(freeRow[v]) : known.row(knownRow[v]);
  return out;
}

// The nearest rotation to a handle's linear part (its polar factor), as an angle about an axis.
Eigen::AngleAxisd rotationOf(const Eigen::Matrix3d& linear) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(linear, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d rotation = svd.matrixU() * svd.matrixV().transpose();
  if (rotation.determinant() < 0) return Eigen::AngleAxisd(0, Eigen::Vector3d::UnitZ());  // A mirror: no turn.
  return Eigen::AngleAxisd(rotation);
}

}  // namespace

Positions smoothFirstShape(const Positions& rest, const Triangles& triangles, const Constraints& constraints,
                           int order) {
  const std::vector<int> fixed = constraints.constrainedVertices();
  const Positions targets = constraints.targets(rest);
  Eigen::MatrixXd known(static_cast<Eigen::Index>(fixed.size()), 3);
  for (std::size_t k = 0; k < fixed.size(); ++k) known.row(k) = targets.row(k) - rest.row(fixed[k]);
  return rest + solveWithKnown(smoothingOperator(rest, triangles, order), fixed, known);
}

Positions blendedMotionFirstShape(const Positions& rest, const Triangles& triangles, const Constraints& constraints) {
  const std::vector<int> fixed = constraints.constrainedVertices();
  const auto groups = static_cast<Eigen::Index>(constraints.handles.size());
  std::vector<int> rowOf(static_cast<std::size_t>(rest.rows()), -1);
  for (std::size_t k = 0; k < fixed.size(); ++k) rowOf[fixed[k]] = static_cast<int>(k);
  Eigen::MatrixXd known = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(fixed.size()), groups);
  for (Eigen::Index g = 0; g < groups; ++g) {
    for (const int v : constraints.handles[g].vertices) known(rowOf[v], g) = 1;
  }
  const Eigen::MatrixXd share = solveWithKnown(smoothingOperator(rest, triangles, 1), fixed, known);
  Positions out = rest;
  for (Eigen::Index g = 0; g < groups; ++g) {
    const HandleGroup& group = constraints.handles[g];
    // The motion as a turn about the group's centroid and that centroid's displacement, whatever centre it names.
    const Eigen::Vector3d center = startCentroid(group, rest);
    const Eigen::Vector3d pivot = group.motion.center ? *group.motion.center : center;
    const Eigen::AngleAxisd turn = rotationOf(group.motion.linear);
    const Eigen::Vector3d shift = group.motion.linear * (center - pivot) + pivot + group.motion.translation - center;
    for (Eigen::Index v = 0; v < rest.rows(); ++v) {
      if (rowOf[v] >= 0) continue;
      const double s = share(v, g);
      const Eigen::Vector3d p = rest.row(v).transpose();
      const Eigen::AngleAxisd partTurn(s * turn.angle(), turn.axis());
      const Eigen::Vector3d moved = center + partTurn * (p - center) + s * shift;
      out.row(v) += (moved - p).transpose();
    }
  }
  const Positions targets = constraints.targets(rest);
  for (std::size_t k = 0; k < fixed.size(); ++k) out.row(fixed[k]) = targets.row(k);
  return out;
}

}  // namespace arap::bench
