#!/usr/bin/env python3
"""Where libigl's ARAP result departs from ours: a one-iteration decomposition on a case written by
`arap_bench export CASE --dir DIR --iterations 1`.

It forms the covariances S_i = sum_j w_ij e_ij e'_ij^T of the initial guess (rest positions, handles at their
targets) with libigl's cotangent weights, fits rotations twice, with a double SVD (numpy) and with libigl's own
`fit_rotations(S, single_precision=True)` (what arap_solve calls, after dividing S by its largest entry), and takes
one global step (b_i = sum_j w_ij/2 (R_i + R_j) e_ij, constrained rows eliminated, scipy's splu) with each. Printed:
each of the two against ours (ours_cotangent.txt) and against libigl's arap_solve with max_iter = 1. When the double
path matches ours and the float path matches libigl, the difference is libigl's float rotation fit and nothing else.

    build-bench/venv/bin/python src/bench/peers/libigl_rotation_check.py DIR
"""

import argparse
import os

import igl
import numpy as np
import scipy.sparse.linalg

from libigl_arap import max_relative_distance, read_rows


def closest_rotations(S):
    """R_i = V_i U_i^T from the SVD of each S_i (n by 3 by 3), the reflection fixed on the smallest singular value."""
    u, _, vt = np.linalg.svd(S)
    u[np.linalg.det(np.einsum("nji,nkj->nik", vt, u)) < 0, :, 2] *= -1
    return np.einsum("nji,nkj->nik", vt, u)


def covariances_and_global_step(V, F, b, bc):
    """For the initial guess (the rest positions V, the vertices b at bc) with libigl's cotangent weights: the
    covariances S_i = sum_j w_ij e_ij e'_ij^T (n by 3 by 3), and the global step, a function of the rotations R
    (n by 3 by 3) giving the positions (b_i = sum_j w_ij/2 (R_i + R_j) e_ij, the rows of b eliminated, scipy's splu)."""
    n = V.shape[0]
    L = igl.cotmatrix(V, F).tocoo()  # L_ij = w_ij off the diagonal, L_ii = -sum_j w_ij
    spoke = L.row != L.col
    i, j, w = L.row[spoke], L.col[spoke], L.data[spoke]
    initial = V.copy()
    initial[b] = bc
    e = V[i] - V[j]
    S = np.zeros((n, 3, 3))
    np.add.at(S, i, w[:, None, None] * e[:, :, None] * (initial[i] - initial[j])[:, None, :])

    A = (-L).tocsr()
    free = np.ones(n, bool)
    free[b] = False
    factor = scipy.sparse.linalg.splu(A[free][:, free].tocsc())
    coupling = A[free][:, ~free]

    def global_step(R):
        rhs = np.zeros((n, 3))
        np.add.at(rhs, i, 0.5 * w[:, None] * np.einsum("nij,nj->ni", R[i] + R[j], e))
        X = np.zeros((n, 3))
        X[b] = bc
        X[free] = factor.solve(rhs[free] - coupling @ X[~free])
        return X

    return S, global_step


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("case_dir", help="folder written by arap_bench export --iterations 1")
    args = parser.parse_args()

    V, F = igl.read_triangle_mesh(os.path.join(args.case_dir, "mesh.off"))
    constraints = read_rows(os.path.join(args.case_dir, "constraints.txt"))
    b = constraints[:, 0].astype(np.int64)
    bc = np.ascontiguousarray(constraints[:, 1:4])
    ours = read_rows(os.path.join(args.case_dir, "ours_cotangent.txt"))
    n = V.shape[0]
    initial = V.copy()
    initial[b] = bc
    S, global_step = covariances_and_global_step(V, F, b, bc)

    # libigl stacks S as (3 n) by 3 with row r * n + k holding row r of S_k, and returns R as 3 by (3 n).
    stacked = np.ascontiguousarray((S / np.abs(S).max()).transpose(1, 0, 2).reshape(-1, 3))
    R_float = igl.fit_rotations(stacked, True).reshape(3, n, 3).transpose(1, 0, 2)
    R_double = closest_rotations(S)

    data = igl.ARAPData()
    data.energy = igl.ARAP_ENERGY_TYPE_SPOKES
    data.max_iter = 1
    igl.arap_precomputation(V, F.astype(np.int64), 3, b.astype(np.int32), data)
    libigl = igl.arap_solve(bc, data, initial)

    error = np.abs(R_float - R_double).max(axis=(1, 2))
    print(f"{n} vertices; libigl's float rotations differ from double ones by up to {error.max():.2e} "
          f"(median {np.median(error):.1e}, {(error > 1e-3).sum()} one-rings above 1e-3)")
    print("distances after one iteration, relative to the bounding-box diagonal:")
    for name, X in (("double rotations", global_step(R_double)), ("libigl's float rotations", global_step(R_float))):
        print(f"  {name:<26} vs ours {max_relative_distance(X, ours):.2e}   vs libigl arap_solve "
              f"{max_relative_distance(X, libigl):.2e}")
    print(f"  {'libigl arap_solve':<26} vs ours {max_relative_distance(libigl, ours):.2e}")


if __name__ == "__main__":
    main()
