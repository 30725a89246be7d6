#pragma once
/// Edge weights of the ARAP energy, for triangles and tetrahedra, and the Laplacian they define.

#include <Eigen/Sparse>

#include "arap/mesh.h"
#include "arap/solver_options.h"

namespace arap {

/// #F by 3 corner weights: entry (f, k) weights the edge of triangle f opposite its corner k (the edge from corner
/// k+1 to corner k+2). For Weighting::Cotangent it is ½ cot of the angle at corner k, so that summing over the one
/// or two triangles of an edge gives w_ij = ½(cot α_ij + cot β_ij); Clamped clamps each entry at 0; Uniform gives
/// each edge a total weight of 1. Degenerate triangles stay finite and keep L positive semidefinite: a triangle
/// whose |cot| would pass kMaxCotangent at some corner has its three cotangents scaled down together to that cap
/// (a zero-area triangle included), and a triangle whose corners all coincide gets 0. `positions` is #V by 3,
/// `triangles` #F by 3.
Eigen::MatrixX3d cornerWeights(const Positions& positions, const Triangles& triangles, Weighting weighting);

/// The cap on |cot| of any corner (an angle of about 1e-5 radians); dimensionless, so scaling a mesh changes nothing.
inline constexpr double kMaxCotangent = 1e5;

/// The edges of a simplex by its corners: a triangle's are the first three (edge k opposite corner k, as
/// cornerWeights numbers them), a tetrahedron's all six, in libigl's order (edge e opposite edge (e + 3) mod 6).
inline constexpr int kSimplexEdges[6][2] = {{1, 2}, {2, 0}, {0, 1}, {3, 0}, {3, 1}, {3, 2}};

/// #T by 6 edge weights: entry (t, e) weights edge kSimplexEdges[e] of tetrahedron t. For Weighting::Cotangent it
/// is the linear finite-element stiffness, (1/6) l_kl cot θ_kl for the opposite edge kl (its length and dihedral
/// angle; libigl's cotmatrix_entries), so that summing over an edge's tetrahedra gives the volume's cotangent
/// Laplacian; Clamped clamps each entry at 0; Uniform gives each edge a total of 1. As for triangles, a
/// tetrahedron whose |cot θ| would pass kMaxCotangent at some edge has its six weights scaled down together, and
/// one whose corners all coincide gets 0. `tetrahedra` is #T by 4, either orientation.
Eigen::MatrixXd tetrahedronEdgeWeights(const Positions& positions, const Tetrahedra& tetrahedra, Weighting weighting);

/// The #V by #V symmetric Laplacian of `corner` weights (#F by 3, as cornerWeights gives them): L_ij = −w_ij for
/// each edge ij, L_ii = Σ_j w_ij, so L·1 = 0 and xᵀLx = Σ_edges w_ij |x_i − x_j|².
Eigen::SparseMatrix<double> laplacian(const Triangles& triangles, const Eigen::MatrixX3d& corner, int vertexCount);

/// The Laplacian, as above, of the simplices `elements` (#E by 3 for triangles, by 4 for tetrahedra) with the
/// weights `edgeWeights` of their edges (#E by 3 or 6, numbered as kSimplexEdges).
Eigen::SparseMatrix<double> laplacian(const Eigen::MatrixXi& elements, const Eigen::MatrixXd& edgeWeights,
                                      int vertexCount);

}  // namespace arap
