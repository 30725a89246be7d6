#!/usr/bin/env bash
# Baking in the viewer (issue 13): on data/bar.off, pin the bottom, grab the top and push it right; B bakes the bent
# bar into the rest pose; W then lifts the handle from there. The saved scene records the baked edit and replays
# the viewer's shape with `arap deform --scene` and in a second viewer; undoing the lift and the bake brings back
# the bent bar, with the history from before the bake still there. A bake undone and R pressed in one go (so the
# solver thread gets both at once) bring back the rest bar itself.
# Usage: view_bake_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick or
# python3 is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../../data/bar.off")
source "$here/xvfb_session.sh"

start_viewer bar.off -o bar_out.off --stats
focus_viewer
sleep 0.5
pin_bottom_grab_top
for _ in $(seq 8); do xdotool key d; sleep 0.05; done
wait_idle
xdotool key ctrl+s
wait_for "saved the deformed mesh" 1
cp bar_out.off bent.off
# Bake, then lift the handle by four steps from the baked pose.
xdotool key b
wait_idle
for _ in $(seq 4); do xdotool key w; sleep 0.05; done
wait_idle
xdotool key ctrl+s ctrl+shift+s
wait_for "saved the deformed mesh" 2
wait_for "saved the scene" 1
cp bar_out.off lifted.off
# Undo the four lifts and the bake: the bent bar again; one more undo takes back one of the pushes made before it.
for _ in $(seq 5); do xdotool key ctrl+z; sleep 0.05; done
wait_idle
xdotool key ctrl+s
wait_for "saved the deformed mesh" 3
cp bar_out.off undone.off
xdotool key ctrl+z
wait_idle
xdotool key ctrl+s
wait_for "saved the deformed mesh" 4
cp bar_out.off before_bake.off
# Bake, then undo it and reset before the viewer has sent the undo to the solver thread.
xdotool key b
wait_idle
xdotool key --delay 0 ctrl+z r
wait_idle
xdotool key ctrl+s
wait_for "saved the deformed mesh" 5
cp bar_out.off reset_after_undo.off
"$arap" deform --scene bar_scene.json -o replay.off -q

# The scene in a second viewer: the baked edit replayed, then the lift.
kill "$viewer_pid"; wait "$viewer_pid" 2>/dev/null || true
mv viewer.out first_viewer.out
start_viewer bar.off --scene bar_scene.json -o reopened.off --stats
focus_viewer
wait_idle
xdotool key ctrl+s
wait_for "saved the deformed mesh" 1

python3 - <<'EOF'
import json, math, sys
from first_view import *
shapes = {name: read_off(name + ".off")[0] for name in ("bar", "bent", "lifted", "undone", "before_bake", "reset_after_undo", "replay",
                                             "reopened")}
scene = json.load(open("bar_scene.json"))
failures = []
def gap(a, b):
    return max(math.dist(p, q) for p, q in zip(shapes[a], shapes[b]))
baked = scene.get("baked", [])
print("the scene records %d baked edit(s)" % len(baked))
if len(baked) != 1:
    failures.append("the saved scene should record one baked edit, found %d" % len(baked))
top = scene["handles"][0]["vertices"]
lift = sum(shapes["lifted"][v][1] - shapes["bent"][v][1] for v in top) / len(top)
print("after the bake, W x4 lifted the top by %.3f (4 steps: %.3f)" % (lift, 4 * step))
if abs(lift - 4 * step) > 1e-6 * diagonal:
    failures.append("the top rose by %.4f, expected %.4f" % (lift, 4 * step))
for a, b, what in (("replay", "lifted", "arap deform --scene"), ("reopened", "lifted", "the scene reopened in the viewer"),
                   ("undone", "bent", "undoing the lift and the bake")):
    print("%s: largest difference %.2e" % (what, gap(a, b)))
    if gap(a, b) > 1e-3 * diagonal:
        failures.append("%s differs from the expected shape by %.4f" % (what, gap(a, b)))
back = gap("before_bake", "bent")
print("one more undo (a push from before the bake): moved %.2f" % back)
if back < 0.5 * step:
    failures.append("the undo history from before the bake is gone (the last undo moved %.4f)" % back)
reset = gap("reset_after_undo", "bar")
print("a bake undone and R in one go: %.2e from the rest bar" % reset)
if reset > 1e-6 * diagonal:
    failures.append("undoing a bake and resetting at once left the bar %.4f from its rest pose" % reset)
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
EOF
echo "PASS: baking chains the edits, the scene replays them, and undo takes them back."
