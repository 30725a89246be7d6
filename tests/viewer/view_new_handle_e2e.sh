#!/usr/bin/env bash
# A handle added on a deformed shape starts where it is on screen (issue 12, defect 2): on data/bar.off, pin the
# bottom, grab the top and lift it; then, in a new group, grab a vertex halfway up the bent bar. Nothing may move when
# it is added, and one W step then moves it one step up from where it was, not from its rest position. The saved
# scene replays the same shape with `arap deform --scene`.
# Usage: view_new_handle_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick
# or python3 is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../../data/bar.off")
source "$here/xvfb_session.sh"

start_viewer bar.off -o bar_out.off --stats
focus_viewer
sleep 0.5
# Pin the bottom rows; grab the top; push it by eight steps and turn it.
pin_bottom_grab_top
for _ in $(seq 8); do xdotool key d; sleep 0.05; done
xdotool key q q
wait_idle
xdotool key ctrl+s
wait_for "saved the deformed mesh" 1
cp bar_out.off bent.off

# A new group (G), one vertex (brush 0) halfway up the bent bar, grabbed where it is drawn.
python3 - <<'EOF'
from first_view import *
bent, _ = read_off("bent.off")
write_pixels("middle", [pixel(bent[middle])])
EOF
read -r -a middle <middle.txt
xdotool key g bracketleft bracketleft bracketleft bracketleft bracketleft bracketleft bracketleft bracketleft
click "${middle[0]}" "${middle[1]}"
away
wait_idle
xdotool key ctrl+s
wait_for "saved the deformed mesh" 2
cp bar_out.off grabbed.off
# One step up for the new group; then the scene.
xdotool key w
wait_idle
xdotool key ctrl+s ctrl+shift+s
wait_for "saved the deformed mesh" 3
wait_for "saved the scene" 1
cp bar_out.off stepped.off
"$arap" deform --scene bar_scene.json -o replay.off -q

python3 - <<'EOF'
import json, math, sys
from first_view import *
bent, _ = read_off("bent.off")
grabbed, _ = read_off("grabbed.off")
stepped, _ = read_off("stepped.off")
replay, _ = read_off("replay.off")
scene = json.load(open("bar_scene.json"))
failures = []
groups = [h["vertices"] for h in scene.get("handles", [])]
if len(groups) != 2 or middle not in groups[1]:
    failures.append("the click did not grab vertex %d in a second group (groups: %s)" % (middle, groups))
bend = math.dist(bent[middle], rest[middle])
if bend < 0.02 * diagonal:
    failures.append("the middle moved by %.3f only, too little to tell" % bend)
jump = max(math.dist(p, q) for p, q in zip(grabbed, bent))
print("adding the handle moved the shape by at most %.2e (diagonal %.1f; the vertex is %.2f from rest)"
      % (jump, diagonal, bend))
if jump > 1e-3 * diagonal:
    failures.append("adding a handle on the bent bar moved the shape by %.3f" % jump)
lift = [s - g for s, g in zip(stepped[middle], grabbed[middle])]
if abs(lift[1] - step) > 1e-6 * diagonal or math.hypot(lift[0], lift[2]) > 1e-6 * diagonal:
    failures.append("W moved the new handle by %s, expected %.4f straight up" % (lift, step))
drift = max(math.dist(p, q) for p, q in zip(replay, stepped))
print("replay of the saved scene: largest difference from the viewer's shape %.2e" % drift)
if math.dist(replay[middle], stepped[middle]) > 1e-9 * diagonal:
    failures.append("arap deform --scene put the new handle at %s, the viewer at %s" % (replay[middle], stepped[middle]))
if drift > 1e-3 * diagonal:
    failures.append("arap deform --scene differs from the viewer's shape by %.4f" % drift)
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
EOF
echo "PASS: a handle added on the bent bar starts where it is drawn."
