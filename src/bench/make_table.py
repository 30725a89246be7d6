#!/usr/bin/env python3
"""Prints the benchmark's markdown tables from the JSON files run.sh collects: one folder per case holding
TOOL.ROUND.json for TOOL in ours, libigl and cgal (a peer that did not run has no file), one per round. Standard
library only."""

import argparse
import glob
import json
import os
import re
import statistics


def load(folder, tool):
    """A tool's rounds merged: the median of each time, the largest peak, the worst agreement; 'rounds' keeps them."""
    paths = glob.glob(os.path.join(folder, tool + ".*.json"))
    paths = sorted((p for p in paths if re.fullmatch(r"\d+", p.split(".")[-2])), key=lambda p: int(p.split(".")[-2]))
    if not paths:
        return None
    rounds = []
    for path in paths:
        with open(path) as stream:
            rounds.append(json.load(stream))
    merged = dict(rounds[0])
    merged["rounds"] = rounds
    merged["median_ms"] = {key: statistics.median(r["median_ms"][key] for r in rounds)
                           for key in rounds[0]["median_ms"]}
    merged["peak_mb"] = max(r["peak_mb"] for r in rounds)
    if rounds[0].get("agreement") is not None:
        worst = max((r["agreement"] for r in rounds), key=lambda a: a["max_relative_distance"])
        merged["agreement"] = dict(worst, agrees=all(r["agreement"]["agrees"] for r in rounds))
    return merged


def load_factor_comparison(folder):
    """`arap_bench factor`'s runs of a case (factor.*.json): the run where CHOLMOD's own fared best against ours in
    the same process, back to back; None if none ran."""
    runs = []
    for path in sorted(glob.glob(os.path.join(folder, "factor.*.json"))):
        with open(path) as stream:
            run = json.load(stream)
        runs.append({"cholmod_ms": run["cholmod_ms"], "ratio": run["cholmod_ms"] / run["ours_ms"]})
    return min(runs, key=lambda run: run["ratio"]) if runs else None


def factor_verdict(comparisons):
    """The note under the phase table: what the CHOLMOD column measures, and where our factorization earns its keep
    (at least 1.5× faster than cholmod_factorize)."""
    slower = [case for case, c in comparisons.items() if c["ratio"] < 1.5]
    text = ("CHOLMOD's numeric: `cholmod_factorize` on the same matrix and the same AMD analysis (`arap_bench "
            "factor`), the best of its runs as Debian builds it (CHOLMOD_OMP_NUM_THREADS 4) and with its OpenMP team "
            "limited to the cores (OMP_THREAD_LIMIT, passive waiting), each with the BLAS on one thread and on every "
            "core; ÷ ours: its time over our numeric factorization's in the same process, in the run where CHOLMOD fared "
            "best. ")
    if slower:
        return text + ("Ours is less than 1.5× faster on " + ", ".join(slower) + ": there CHOLMOD's own would do.")
    return text + ("Ours is at least 1.5× faster on every size measured (" + ", ".join(comparisons) + "), so it is "
                   "kept.")


def duration(ms):
    if ms is None:
        return "–"
    if ms >= 1000:
        return f"{ms / 1000:.2f} s"
    if ms >= 100:
        return f"{ms:.0f} ms"
    if ms >= 10:
        return f"{ms:.1f} ms"
    return f"{ms:.2f} ms"


def ratio(peer, ours, key):
    """peer ÷ ours for one time: the median of the rounds' ratios when both ran the same rounds (each round ran the
    two back to back), with their range, else the ratio of the medians."""
    if peer is None or ours is None:
        return "–"
    pairs = list(zip(peer["rounds"], ours["rounds"]))
    if len(peer["rounds"]) == len(ours["rounds"]) and all(o["median_ms"][key] > 0 for _, o in pairs):
        values = [p["median_ms"][key] / o["median_ms"][key] for p, o in pairs]
        text = f"{statistics.median(values):.2f}×"
        return text + (f" ({min(values):.1f}–{max(values):.1f})" if len(values) > 1 else "")
    if ours["median_ms"][key] > 0:
        return f"{peer['median_ms'][key] / ours['median_ms'][key]:.2f}×"
    return "–"


def spread(result, key):
    """The range of a tool's rounds for one time, as "(min–max)", or "" for a single round."""
    values = [r["median_ms"][key] for r in result["rounds"]]
    if len(values) < 2:
        return ""
    return f" ({duration(min(values))}–{duration(max(values))})"


def floor(factor_entries, gigabytes_per_second):
    """The global step's memory floor: both sweeps read every entry of the factor (8 bytes) once, at the machine's
    best measured read bandwidth."""
    if not factor_entries or not gigabytes_per_second:
        return "–"
    return duration(2 * 8 * factor_entries / (gigabytes_per_second * 1e9) * 1e3)


def megabytes(result):
    return "–" if result is None else f"{result['peak_mb']:.0f}"


def is_volume(ours):
    """Whether the case is a volume of tetrahedra (`arap_bench time` gives their count; 0 or none for a surface)."""
    return ours.get("tetrahedra", 0) > 0


def label(ours):
    """The case's name in the tables; a volume says so."""
    return ours["case"] + (" (tets)" if is_volume(ours) else "")


def peer_cells(peer, ours, surfaces_only=False):
    """Precompute, per iteration, peak MB, and the two ratios peer/ours; a peer that disagrees is flagged. A peer that
    deforms surfaces only has nothing to run on a volume: not applicable, not a failure."""
    if peer is None:
        return ["n/a (surfaces only)" if surfaces_only and is_volume(ours) else "not run"] + ["–"] * 4
    agrees = peer["agreement"]["agrees"]
    flag = "" if agrees else " ⚠"
    m = peer["median_ms"]
    return [duration(m["precompute"]) + flag, duration(m["iteration"]) + flag, megabytes(peer),
            ratio(peer, ours, "precompute") + flag, ratio(peer, ours, "iteration") + flag]


def agreement_text(name, peer):
    if peer is None:
        return None
    a = peer["agreement"]
    text = f"{name} {a['max_relative_distance']:.1e}" + ("" if a["agrees"] else " DISAGREES ⚠")
    return text


def row(cells):
    return "| " + " | ".join(cells) + " |"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("results", help="folder with one sub-folder per case")
    parser.add_argument("cases", nargs="+", help="the case sub-folders, in table order")
    parser.add_argument("--bandwidth", help="the JSON of `arap_bench bandwidth`, for the global step's floor")
    args = parser.parse_args()

    summary = [row(["case", "vertices", "ours load", "ours precompute", "ours per iter (local+rhs+global)",
                    "ours peak MB", "libigl precompute", "libigl per iter", "libigl peak MB",
                    "precompute libigl/ours", "per iter libigl/ours", "CGAL precompute", "CGAL per iter",
                    "CGAL peak MB", "precompute CGAL/ours", "per iter CGAL/ours", "agreement (max dist / bbox diag)"]),
               row(["---"] * 2 + ["---:"] * 14 + ["---"])]
    phases = [row(["case", "vertices", "free", "load", "weights", "factor (analyze + numeric + setup)", "factor entries",
                   "CHOLMOD's numeric (÷ ours)", "precompute", "local", "rhs", "global", "global floor",
                   "other (step, copy)", "per iter", "peak MB"]),
              row(["---"] + ["---:"] * 15)]
    comparisons = {}
    bandwidth = None
    if args.bandwidth:
        with open(args.bandwidth) as stream:
            bandwidth = json.load(stream)["best_gb_per_s"]
    notes = []
    volumes = []
    flagged = False
    for case in args.cases:
        folder = os.path.join(args.results, case)
        ours = load(folder, "ours")
        if ours is None:
            summary.append(row([case, "ours failed or did not run"] + [""] * 15))
            continue
        libigl = load(folder, "libigl")
        cgal = load(folder, "cgal")
        flagged |= any(peer is not None and not peer["agreement"]["agrees"] for peer in (libigl, cgal))
        m = ours["median_ms"]
        per_iteration = (f"{duration(m['iteration'])}{spread(ours, 'iteration')} "
                         f"({m['local']:.1f}+{m['rhs']:.1f}+{m['global']:.1f})")
        agreement = "; ".join(t for t in (agreement_text("libigl", libigl), agreement_text("CGAL", cgal)) if t)
        summary.append(row([label(ours), f"{ours['vertices']:,}", duration(m["load"]),
                            duration(m["precompute"]) + spread(ours, "precompute"),
                            per_iteration, megabytes(ours)] + peer_cells(libigl, ours)
                           + peer_cells(cgal, ours, surfaces_only=True) + [agreement or "–"]))
        if is_volume(ours):
            volumes.append(f"{label(ours)}: a volume, {ours['tetrahedra']:,} tetrahedra on {ours['vertices']:,} "
                           f"vertices ({ours['source']}); the spokes energy over each vertex's edges in its "
                           "tetrahedra, with the volume's cotangent weights, ours and libigl's alike. CGAL's "
                           "Surface_mesh_deformation deforms surfaces only (n/a).")
        factor = duration(m["factor"])
        if "numeric" in m:
            factor += f" ({duration(m['analyze'])} + {duration(m['numeric'])} + {duration(m['factor_setup'])})"
        entries = f"{ours['factor_entries'] / 1e6:.1f}M {ours.get('ordering', '')}" if ours.get("factor_entries") else "–"
        comparison = load_factor_comparison(folder)
        cholmod = "–"
        if comparison is not None:
            comparisons[ours["case"]] = comparison
            cholmod = f"{duration(comparison['cholmod_ms'])} ({comparison['ratio']:.2f}×)"
        phases.append(row([label(ours), f"{ours['vertices']:,}", f"{ours['free_vertices']:,}", duration(m["load"]),
                           duration(m["weights"]), factor, entries, cholmod, duration(m["precompute"]),
                           duration(m["local"]), duration(m["rhs"]), duration(m["global"]),
                           floor(ours.get("factor_entries"), bandwidth), duration(m["other"]),
                           duration(m["iteration"]), megabytes(ours)]))
        if cgal is not None:
            native = cgal["agreement"]["native_convention_max_relative_distance"]
            notes.append(f"{ours['case']}: CGAL run in its own convention (global step first, rotations from the "
                         f"identity) differs from ours after {cgal['iterations']} iterations by {native:.1e}.")

    print("\n".join(summary))
    print()
    if volumes:
        print("\n".join(volumes))
        print()
    floor_note = (f"; 'global floor' = the factor's entries read twice (down and up) at {bandwidth:.1f} GB/s, this "
                  "machine's best read bandwidth on every core (`arap_bench bandwidth`)") if bandwidth else ""
    print("Our solver, phase by phase (medians; per iter = solve() wall time / K, 'other' = per iter minus "
          f"local, rhs and global{floor_note}):")
    print()
    print("\n".join(phases))
    if comparisons:
        print()
        print(factor_verdict(comparisons))
    if flagged:
        print()
        print("⚠: the peer's result is further than 1e-4 of the bounding-box diagonal from ours. For libigl on meshes with "
              "uneven triangles this is its single-precision rotation fit (peers/libigl_rotation_check.py shows it); "
              "its times are those of the same algorithm, but its results are not ours.")
    if notes:
        print()
        print("\n".join(notes))


if __name__ == "__main__":
    main()
