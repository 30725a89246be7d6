#!/usr/bin/env python3
"""Prints the speed-under-load table from run.sh's results: the 50K bar timed in rounds idle and beside one busy
process, each with the default threads and with one (OMP_NUM_THREADS=1), by `arap_bench time` (CONDITION.ROUND.json).
Standard library only."""

import argparse
import glob
import json
import os
import statistics

CONDITIONS = [("idle", "idle, default threads"), ("idle-1thread", "idle, one thread"),
              ("loaded", "beside a busy process, default threads"),
              ("loaded-1thread", "beside a busy process, one thread")]


def per_iteration(folder, condition):
    """The rounds' per-iteration medians (ms), in round order."""
    paths = sorted(glob.glob(os.path.join(folder, condition + ".*.json")), key=lambda p: int(p.split(".")[-2]))
    return [json.load(open(path))["median_ms"]["iteration"] for path in paths]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("folder", help="the folder of CONDITION.ROUND.json files")
    args = parser.parse_args()
    times = {condition: per_iteration(args.folder, condition) for condition, _ in CONDITIONS}
    print("| condition | per iteration (median) | rounds (min – max) |")
    print("| --- | ---: | ---: |")
    for condition, label in CONDITIONS:
        values = times[condition]
        if values:
            print(f"| {label} | {statistics.median(values):.2f} ms | {min(values):.2f} – {max(values):.2f} ms |")
        else:
            print(f"| {label} | did not run | |")
    if all(times[c] for c, _ in CONDITIONS):
        def ratio(a, b):  # The median of the rounds' ratios a / b.
            return statistics.median(x / y for x, y in zip(times[a], times[b]))
        print()
        print(f"Loaded, default ÷ loaded, one thread: {ratio('loaded', 'loaded-1thread'):.2f} (the aim: at most 1.25); "
              f"idle, one thread ÷ idle, default: {ratio('idle-1thread', 'idle'):.2f} (the aim: at least 1.4).")


if __name__ == "__main__":
    main()
