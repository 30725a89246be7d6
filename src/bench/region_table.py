#!/usr/bin/env python3
"""Prints the region-of-interest table from run.sh's results: the 1M-vertex bar with only its top 5 % free, as a
region and with its outside fixed, against the whole 50K bar, each timed in rounds by `arap_bench time`, and the two
spellings' agreement (`arap_bench agree`). Standard library only."""

import argparse
import json
import os

from make_table import duration, load, megabytes, ratio, row


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("results", help="folder with one sub-folder per case")
    parser.add_argument("reference", help="the whole bar's sub-folder (bar-50k)")
    parser.add_argument("cases", nargs="+", help="the region cases' sub-folders")
    args = parser.parse_args()

    reference = load(os.path.join(args.results, args.reference), "ours")
    lines = [row(["case", "vertices", "free", "solved on", "precompute", "per iter", "peak MB",
                  "precompute ÷ whole 50K bar", "per iter ÷ whole 50K bar"]),
             row(["---"] + ["---:"] * 8)]
    for case in [args.reference] + args.cases:
        ours = load(os.path.join(args.results, case), "ours")
        if ours is None:
            lines.append(row([case, "did not run"] + [""] * 7))
            continue
        m = ours["median_ms"]
        # ratio(peer, ours) is peer ÷ ours: here the case over the whole bar, per round.
        lines.append(row([ours["case"], f"{ours['vertices']:,}", f"{ours['free_vertices']:,}",
                          f"{ours.get('domain_vertices', ours['vertices']):,}", duration(m["precompute"]),
                          duration(m["iteration"]), megabytes(ours), ratio(ours, reference, "precompute"),
                          ratio(ours, reference, "iteration")]))
    print("\n".join(lines))
    agree_path = os.path.join(args.results, args.cases[0], "agree.json")
    if os.path.exists(agree_path):
        with open(agree_path) as stream:
            agree = json.load(stream)
        print()
        print(f"The two spellings after {agree['iterations']} iterations: largest distance "
              f"{agree['largest_distance']:.1e} of the bounding-box diagonal.")


if __name__ == "__main__":
    main()
