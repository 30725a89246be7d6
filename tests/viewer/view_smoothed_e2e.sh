#!/usr/bin/env bash
# The smoothed-rotations energy in the viewer: on data/bar.off, a scene that chooses it (with its own α) opens the
# viewer with the default acceleration (Anderson's, for this energy); the bottom is pinned, the top grabbed and pushed
# right with D. The saved scene keeps the energy and α,
# `arap deform --scene` replays the viewer's shape, and the same edit under the spokes energy is another shape, so
# the energy was the one in effect.
# Usage: view_smoothed_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick or
# python3 is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../../data/bar.off")
source "$here/xvfb_session.sh"

cat >smoothed.json <<'SCENE'
{ "mesh": "bar.off", "solver": { "energy": "smoothed-rotations", "rotation_smoothness": 0.5 } }
SCENE
start_viewer bar.off --scene smoothed.json -o bar_out.off --stats
focus_viewer
sleep 0.5
pin_bottom_grab_top
for _ in $(seq 8); do xdotool key d; sleep 0.05; done
wait_idle
xdotool key p
wait_for "wrote screenshot" 1
xdotool key ctrl+s ctrl+shift+s
wait_for "saved the deformed mesh" 1
wait_for "saved the scene" 1
"$arap" deform --scene bar_scene.json -o replay.off -q
"$arap" deform --scene bar_scene.json --energy spokes -o spokes.off -q

python3 - <<'PY'
import json, math, sys
from first_view import *
out, _ = read_off("bar_out.off")
replay, _ = read_off("replay.off")
spokes, _ = read_off("spokes.off")
scene = json.load(open("bar_scene.json"))
failures = []
solver = scene.get("solver", {})
print("the saved scene's solver: %s" % solver)
if solver.get("energy") != "smoothed-rotations" or solver.get("rotation_smoothness") != 0.5:
    failures.append("the saved scene lost the energy or its smoothness: %s" % solver)
def gap(a, b):
    return max(math.dist(p, q) for p, q in zip(a, b))
print("viewer vs arap deform --scene: %.2e; vs the spokes energy: %.2e (diagonal %.1f)" %
      (gap(out, replay), gap(out, spokes), diagonal))
if gap(out, replay) > 1e-3 * diagonal:
    failures.append("arap deform --scene differs from the viewer's shape by %.4f" % gap(out, replay))
if gap(out, spokes) < 2e-3 * diagonal:
    failures.append("the spokes energy gives the viewer's shape (%.4f apart): the energy was not in effect" %
                    gap(out, spokes))
top = scene["handles"][0]["vertices"]
push = sum(out[v][0] - read_off("bar.off")[0][v][0] for v in top) / len(top)
print("D x8 moved the top by %.3f (8 steps: %.3f)" % (push, 8 * step))
if abs(push - 8 * step) > 1e-6 * diagonal:
    failures.append("the top moved by %.4f, expected %.4f" % (push, 8 * step))
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
PY
echo "PASS: the viewer deforms with the smoothed rotations a scene chose, and the scene keeps them."
