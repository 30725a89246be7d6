#!/usr/bin/env python3
"""The libigl peer of the benchmark: libigl 2.6.3's arap_precomputation / arap_solve (PyPI package `libigl`) on a
case written by `arap_bench export` (mesh.off, constraints.txt), with the spokes energy and a fixed iteration count.
A volume case (mesh.mesh, MEDIT) is read with igl.readMESH and solved on its tetrahedra: libigl's ARAP takes #T by 4
elements as it takes #F by 3, a vertex's cell then being its tetrahedra's edges, with the volume's cotangent weights.

Times load, precompute (cotangent weights, covariance scatter and right-hand-side matrices, min_quad_with_fixed's
SimplicialLLT factorization) and the solve (per iteration = solve time / K), repeats R times and reports medians and
the peak RSS of this process. Before its numbers count, the result of the first repeat is compared with ours
(ours_cotangent.txt: our solver with libigl's weights, cotangent with negatives kept, after the same K iterations).

libigl's conventions, from igl/arap.cpp: the initial guess is the U passed in (here the rest positions with the
handles at their targets, as ours); each iteration first writes bc into U, fits rotations to U (local step, a float
3x3 SVD after scaling the covariances by their largest entry), then solves the three columns (global step). So one
libigl iteration is one of ours, and K iterations of each should agree to the float precision of the rotations.
"""

import argparse
import json
import os
import resource
import statistics
import sys
import tempfile
import time

import igl
import numpy as np

# Beyond this maximum vertex distance (relative to the bounding-box diagonal) a result does not match ours; the float
# rotation fit alone gives ~1e-6..1e-5.
AGREEMENT_TOLERANCE = 1e-4


def read_rows(path):
    """The rows of a file written by case_files.cpp: a count, then that many rows of numbers."""
    with open(path) as stream:
        count = int(stream.readline())
        rows = np.loadtxt(stream, ndmin=2) if count > 0 else np.zeros((0, 3))
    if rows.shape[0] != count:
        raise ValueError(f"{path}: the header declares {count} rows but the file holds {rows.shape[0]}.")
    return rows


def max_relative_distance(a, b):
    """Largest row distance between a and b (#V by 3) over the bounding-box diagonal of b."""
    diagonal = np.linalg.norm(b.max(axis=0) - b.min(axis=0))
    return float(np.linalg.norm(a - b, axis=1).max() / diagonal)


def peak_megabytes():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # Linux: KiB


def write_atomically(path, text):
    folder = os.path.dirname(os.path.abspath(path))
    handle, temporary = tempfile.mkstemp(dir=folder, prefix=".tmp-")
    try:
        with os.fdopen(handle, "w") as stream:
            stream.write(text)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("case_dir", help="folder written by arap_bench export")
    parser.add_argument("-k", "--iterations", type=int, default=10)
    parser.add_argument("-r", "--repeats", type=int, default=3)
    parser.add_argument("--json", help="where to write every raw number")
    args = parser.parse_args()

    with open(os.path.join(args.case_dir, "case.json")) as stream:
        case = json.load(stream)
    constraints = read_rows(os.path.join(args.case_dir, "constraints.txt"))
    b = constraints[:, 0].astype(np.int32)
    bc = np.ascontiguousarray(constraints[:, 1:4])
    reference = read_rows(os.path.join(args.case_dir, "ours_cotangent.txt"))
    volume_path = os.path.join(args.case_dir, "mesh.mesh")
    volume = os.path.exists(volume_path)

    raw = []
    agreement = None
    for repeat in range(args.repeats):
        start = time.perf_counter()
        if volume:
            V, F, _ = igl.readMESH(volume_path)  # F: the tetrahedra (#T by 4); the file's boundary faces unused
        else:
            V, F = igl.read_triangle_mesh(os.path.join(args.case_dir, "mesh.off"))
        V = np.ascontiguousarray(V, dtype=np.float64)
        F = np.ascontiguousarray(F, dtype=np.int64)
        load_ms = 1e3 * (time.perf_counter() - start)

        data = igl.ARAPData()
        data.energy = igl.ARAP_ENERGY_TYPE_SPOKES
        data.max_iter = args.iterations
        start = time.perf_counter()
        igl.arap_precomputation(V, F, 3, b, data)
        precompute_ms = 1e3 * (time.perf_counter() - start)

        initial = V.copy()
        initial[b] = bc
        start = time.perf_counter()
        U = igl.arap_solve(bc, data, initial)
        solve_ms = 1e3 * (time.perf_counter() - start)
        raw.append({"load_ms": load_ms, "precompute_ms": precompute_ms, "solve_ms": solve_ms})
        if agreement is None:
            distance = max_relative_distance(U, reference)
            agreement = {"reference": "ours_cotangent.txt", "max_relative_distance": distance,
                         "agrees": distance <= AGREEMENT_TOLERANCE, "tolerance": AGREEMENT_TOLERANCE}
            verdict = "agrees" if agreement["agrees"] else "DISAGREES"
            print(f"libigl {case['case']:<14} {verdict} with ours after {args.iterations} iterations: "
                  f"max distance {distance:.2e} of the bounding-box diagonal", flush=True)
        del data, U

    median = {
        "load": statistics.median(r["load_ms"] for r in raw),
        "precompute": statistics.median(r["precompute_ms"] for r in raw),
        "iteration": statistics.median(r["solve_ms"] / args.iterations for r in raw),
    }
    result = {"tool": "libigl", "version": "2.6.3 (PyPI)", "case": case["case"], "vertices": int(V.shape[0]),
              "faces": 0 if volume else int(F.shape[0]), "tetrahedra": int(F.shape[0]) if volume else 0,
              "iterations": args.iterations, "repeats": args.repeats,
              "weights": "cotangent", "peak_mb": peak_megabytes(), "median_ms": median, "agreement": agreement,
              "raw": raw}
    print(f"libigl {case['case']:<14} {V.shape[0]:8d} vertices  load {median['load']:9.1f} ms  precompute "
          f"{median['precompute']:9.1f} ms  per iteration {median['iteration']:8.2f} ms  peak "
          f"{result['peak_mb']:7.1f} MB  [median of {args.repeats}]", flush=True)
    if args.json:
        write_atomically(args.json, json.dumps(result, indent=1) + "\n")


if __name__ == "__main__":
    sys.exit(main())
