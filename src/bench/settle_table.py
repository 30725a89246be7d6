#!/usr/bin/env python3
"""Prints the benchmark's time-to-settle table from the folders run.sh fills: per case, settle.json (arap_bench
settle: our solver run to the settled shape with its own stopping rule, and the plain iteration's count to come as
close) and libigl.ROUND.json (the libigl peer's per-iteration time on the same case). libigl has no convergence test:
its time to settle is its per-iteration time times the plain iteration's count. With --without-peer (an energy the
peer does not have), the plain iteration is ours: its time to settle is its own per-iteration time times its count.
Standard library only."""

import argparse
import json
import os

from make_table import duration, load


def row(cells):
    return "| " + " | ".join(cells) + " |"


def equivalents(ours):
    """Our time to settle in plain iterations: the whole solve (any factorization it makes included) over one plain
    iteration's time on the same mesh. The first factorization is left out: the plain iteration needs it too."""
    per_plain = ours["plain_ms_per_iteration"]
    return f"{ours['solve_ms'] / per_plain:,.0f}" if per_plain > 0 else "–"


def plain_count(ours):
    plain = ours["plain_iterations"]
    if ours["plain_extrapolated"]:
        return f"~{plain:,.0f} (extrapolated from {ours['plain_iterations_run']:,})"
    return f"{plain:,.0f}"


def distance_cell(ours):
    distance = f"{ours['distance']:.1e} ({ours['estimated_distance']:.1e})"
    if not ours["converged"] or ours["distance"] > ours["within"]:
        distance += " ⚠"
    return distance


def without_peer(results, cases):
    """The table of an energy no peer has: our plain iteration's time to settle against our accelerated one."""
    lines = [row(["case", "vertices", "plain iterations to settle", "plain per iter", "plain to settle",
                  "ours: iterations", "ours: time to settle", "ours: plain-iteration equivalents",
                  "ours: distance to settled (estimated)", "plain ÷ ours",
                  "after one W step: ours / plain iterations"]),
             row(["---"] + ["---:"] * 10)]
    for case in cases:
        path = os.path.join(results, case, "settle.json")
        if not os.path.exists(path):
            lines.append(row([case, "did not run"] + [""] * 9))
            continue
        with open(path) as stream:
            ours = json.load(stream)
        per_plain = ours["plain_ms_per_iteration"]
        to_settle = per_plain * ours["plain_iterations"]
        lines.append(row([ours["case"], f"{ours['vertices']:,}", plain_count(ours), duration(per_plain),
                          duration(to_settle), f"{ours['iterations']} ({ours['accelerated_iterations']} accelerated)",
                          duration(ours["solve_ms"]), equivalents(ours), distance_cell(ours),
                          f"{to_settle / ours['solve_ms']:.0f}×",
                          f"{ours['step_iterations']} / {ours['plain_step_iterations']}"]))
    print("\n".join(lines))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("results", help="folder with one sub-folder per case")
    parser.add_argument("cases", nargs="+", help="CASE or CASE:LIBIGL_FOLDER (where libigl's times are), in order")
    parser.add_argument("--without-peer", action="store_true", help="compare with our own plain iteration")
    args = parser.parse_args()
    if args.without_peer:
        without_peer(args.results, args.cases)
        return
    lines = [row(["case", "vertices", "plain iterations to settle", "libigl per iter", "libigl to settle",
                  "ours: iterations", "ours: time to settle", "ours: plain-iteration equivalents",
                  "ours: distance to settled (estimated)", "libigl ÷ ours",
                  "after one W step: ours / plain iterations"]),
             row(["---"] + ["---:"] * 10)]
    for entry in args.cases:
        case, _, libigl_case = entry.partition(":")
        path = os.path.join(args.results, case, "settle.json")
        if not os.path.exists(path):
            lines.append(row([case, "did not run"] + [""] * 9))
            continue
        with open(path) as stream:
            ours = json.load(stream)
        libigl = load(os.path.join(args.results, libigl_case or case), "libigl")
        plain = ours["plain_iterations"]
        count = plain_count(ours)
        ours_ms = ours["solve_ms"]
        if libigl is not None:
            per_iteration = libigl["median_ms"]["iteration"]
            to_settle = per_iteration * plain
            cells = [duration(per_iteration), duration(to_settle), f"{to_settle / ours_ms:.0f}×"]
        else:
            cells = ["not run", "–", "–"]
        distance = distance_cell(ours)
        step = f"{ours['step_iterations']} / {ours['plain_step_iterations']}"
        lines.append(row([ours["case"], f"{ours['vertices']:,}", count, cells[0], cells[1],
                          f"{ours['iterations']} ({ours['accelerated_iterations']} accelerated)", duration(ours_ms),
                          equivalents(ours), distance, cells[2], step]))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
