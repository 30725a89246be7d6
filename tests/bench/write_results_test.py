#!/usr/bin/env python3
"""write_results.py, on a results folder made here: docs/performance.md gets the preamble and the report, README.md
gets the headline between its markers and nothing else changes, ratios are the medians of the rounds' ratios, and a
README without markers is refused and left as it was. Usage: write_results_test.py SOURCE_DIR WORK_DIR."""

import json
import os
import shutil
import subprocess
import sys

source, work = sys.argv[1], sys.argv[2]
script = os.path.join(source, "src", "bench", "write_results.py")
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def rounds(ours_ms, libigl_ms, ratio):
    """Three rounds (ours, libigl) of one time whose medians are ours_ms and libigl_ms and whose median ratio is
    `ratio`: round 1 has that ratio, round 2 a larger one, round 3 a smaller one."""
    third = 1.1 if ratio * ours_ms < libigl_ms else 0.9
    return [(ours_ms, ratio * ours_ms), (0.5 * ours_ms, libigl_ms), (1.5 * ours_ms, third * libigl_ms)]


def write_case(folder, name, vertices, precompute, iteration, agrees):
    """precompute and iteration: (ours ms, libigl ms, median ratio)."""
    os.makedirs(folder)
    for k, (p, i) in enumerate(zip(rounds(*precompute), rounds(*iteration)), start=1):
        for tool, index in (("ours", 0), ("libigl", 1)):
            result = {"case": name, "vertices": vertices, "peak_mb": 10,
                      "median_ms": {"precompute": p[index], "iteration": i[index]}}
            if tool == "libigl":
                result["agreement"] = {"max_relative_distance": 1e-5 if agrees else 3e-2, "agrees": agrees}
            with open(os.path.join(folder, f"{tool}.{k}.json"), "w") as stream:
                json.dump(result, stream)


shutil.rmtree(work, ignore_errors=True)
root, results = os.path.join(work, "root"), os.path.join(work, "results")
os.makedirs(os.path.join(root, "docs"))
write_case(os.path.join(results, "bar-200k"), "bar-202k", 202754, (353, 3340, 9.44), (25.4, 229, 9.05), True)
write_case(os.path.join(results, "koala_50k"), "koala_50k", 49999, (70.6, 455, 6.45), (4.52, 47.1, 10.43), False)
os.makedirs(os.path.join(results, "bar-1m"))  # Ours did not run: left out of the headline.
readme = "# title\n\nbefore\n<!-- bench:headline -->\nold table\n<!-- /bench:headline -->\nafter\n"
with open(os.path.join(root, "README.md"), "w") as stream:
    stream.write(readme)
report = os.path.join(work, "report.md")
with open(report, "w") as stream:
    stream.write("\n## ARAP benchmark: 2026-12-21 12:32 UTC, commit abc1234\n\n| a | b |\n|---|---|\n| 1 | 2 |\n\n")


def run(*cases):
    return subprocess.run([sys.executable, script, report, results, *cases, "--root", root,
                           "--date", "2026-12-21 12:32 UTC", "--commit", "abc1234",
                           "--machine", "2-core AMD EPYC (a virtual machine), 23 GB",
                           "--command", "src/bench/run.sh --no-viewer", "--repeats", "3", "--iterations", "10"],
                          capture_output=True, text=True)


done = run("bar-200k", "koala_50k", "bar-1m")
check(done.returncode == 0, f"write_results.py exited {done.returncode}: {done.stderr}")
performance = open(os.path.join(root, "docs", "performance.md")).read()
check(performance.startswith("# Performance\n"), "docs/performance.md does not start with its title")
check("How to read the tables:" in performance, "docs/performance.md lacks the preamble")
check("The latest run: 2026-12-21 12:32 UTC, commit abc1234, on a 2-core AMD EPYC (a virtual machine), 23 GB "
      "(`src/bench/run.sh --no-viewer`)." in performance, "docs/performance.md does not name the run")
check(performance.endswith("## ARAP benchmark: 2026-12-21 12:32 UTC, commit abc1234\n\n| a | b |\n|---|---|\n"
                           "| 1 | 2 |\n"), "docs/performance.md does not end with the report as printed")
updated = open(os.path.join(root, "README.md")).read()
check(updated.startswith("# title\n\nbefore\n<!-- bench:headline -->\n"), "the README before the markers changed")
check(updated.endswith("\n<!-- /bench:headline -->\nafter\n"), "the README after the markers changed")
check("old table" not in updated, "the old headline is still there")
check("on a 2-core AMD EPYC (a virtual machine), 23 GB: 10 plain iterations" in updated, "the machine is not named")
check("| bar-202k | 202,754 | 353 ms / 3.34 s | 9.44× | 25.4 ms / 229 ms | 9.05× |\n" in updated,
      "the bar's row is wrong:\n" + updated)
check("| koala_50k ⚠ | 49,999 | 70.6 ms / 455 ms | 6.45× | 4.52 ms / 47.1 ms | 10.43× |\n" in updated,
      "the koala's row (libigl disagreeing) is wrong:\n" + updated)
check("⚠ libigl's result differs from ours" in updated, "the note on ⚠ is missing")
check("bar-1m" not in updated and "bar-1m" in done.stderr, "a case without results is not left out with a word")

with open(os.path.join(root, "README.md"), "w") as stream:
    stream.write("# title without markers\n")
refused = run("bar-200k")
check(refused.returncode == 1, f"a README without markers: exit {refused.returncode}, expected 1")
check("no <!-- bench:headline --> ... <!-- /bench:headline --> pair" in refused.stderr,
      f"a README without markers is not explained: {refused.stderr}")
check(open(os.path.join(root, "README.md")).read() == "# title without markers\n", "a README without markers changed")

for failure in failures:
    print("FAIL:", failure)
print("PASS" if not failures else f"{len(failures)} checks failed")
sys.exit(1 if failures else 0)
