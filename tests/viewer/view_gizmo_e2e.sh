#!/usr/bin/env bash
# The gizmo and the typed transform on data/bar.off: pin the bottom, grab the top, show the gizmo (T) at the
# group's centroid; drag the x arrow 50 pixels right, then the z ring a quarter turn counter-clockwise (with a
# screenshot mid-drag showing the numbers); then type 5 into the panel's "move by" x field and press Enter. The saved
# scene must hold exactly those motions.
# Usage: view_gizmo_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick,
# python3 or tesseract is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../../data/bar.off")
needs_ocr=1
source "$here/xvfb_session.sh"

python3 - <<'EOF'
from first_view import *
write_pixels("box", [pixel(at(-0.2, -0.03, 1.0)), pixel(at(1.2, 0.07, 1.0))])
top = [v for v in range(len(rest)) if rest[v][1] == hi[1] and rest[v][2] == hi[2]]  # The top front edge.
write_pixels("top", [pixel(rest[v]) for v in top])
EOF
read -r -a box <box.txt
read -r -a top <top.txt

start_viewer bar.off -o out.off --stats
focus_viewer
sleep 0.5
xdotool key 1
box_select "${box[@]}"
xdotool key 2
for (( i = 0; i < ${#top[@]}; i += 2 )); do click "${top[i]}" "${top[i+1]}"; done
away
wait_idle
# The gizmo's centre: the centroid of the vertices grabbed, as the scene lists them.
xdotool key ctrl+shift+s t
wait_for "saved the scene" 1
python3 - <<'EOF'
import json
from first_view import *
group = json.load(open("bar_scene.json"))["handles"][0]["vertices"]
write_pixels("centre", [pixel([sum(rest[v][a] for v in group) / len(group) for a in range(3)])])
EOF
read -r cx cy <centre.txt

# The x arrow, 60 pixels right of the centre, dragged 50 pixels further.
press_and_move $((cx + 60)) "$cy" $((cx + 70)) "$cy" $((cx + 90)) "$cy" $((cx + 110)) "$cy"
xdotool mouseup 1
wait_idle
# The z ring (radius 72 pixels; the group moved 50 pixels right) at 45 degrees, swept to 135 degrees; a screenshot
# before the release.
# shellcheck disable=SC2046
press_and_move $(ring_sweep $((cx + 50)) "$cy" 72 45 135)
sleep 0.5
xdotool key p
wait_for "wrote screenshot" 1
xdotool mouseup 1
away
wait_idle
xdotool key ctrl+shift+s
wait_for "saved the scene" 2
cp bar_scene.json dragged.json

# The typed move: the "move by" row of the panel, found with OCR; its x field is the first of the three.
xdotool key p
wait_for "wrote screenshot" 2
shot=$(sed -n 's/^arap view: wrote screenshot //p' viewer.out | tail -n 1)
field_x=35
field_y=$(panel_row "$shot" move by)
(( field_y > 0 )) || { echo "FAIL: OCR found no \"move by\" row in the panel."; exit 1; }
click "$field_x" "$field_y"
xdotool key ctrl+a
xdotool type --delay 20 "5"
xdotool key Return
away
wait_idle
xdotool key ctrl+shift+s
wait_for "saved the scene" 3
cat viewer.out | grep -v stats

python3 - <<'EOF'
import json, math, sys
from first_view import *
failures = []
def handle(name):
    h = json.load(open(name))["handles"]
    return h[0] if len(h) == 1 else None
dragged, typed = handle("dragged.json"), handle("bar_scene.json")
if dragged is None or typed is None:
    sys.exit("FAIL: the scenes do not have one handle group")
expected_x = 50 * world_per_pixel(hi[2])  # 50 pixels at the depth of the front edge.
move = dragged.get("translate", [0, 0, 0])
turn = dragged.get("rotate", {})
print("the arrow drag moved the group by %s (50 pixels: %.3f); the ring turned it %s" % (move, expected_x, turn))
if abs(move[0] - expected_x) > world_per_pixel(hi[2]) or abs(move[1]) > 1e-9 or abs(move[2]) > 1e-9:
    failures.append("the x arrow moved the group by %s, expected %.3f along x only" % (move, expected_x))
axis = turn.get("axis", [0, 0, 0])
if abs(turn.get("degrees", 0) - 90) > 3 or abs(axis[2]) < 0.999 * math.hypot(*axis):
    failures.append("the z ring turned the group by %s, expected a quarter turn about z" % turn)
typed_move = typed.get("translate", [0, 0, 0])
if abs(typed_move[0] - move[0] - 5) > 1e-9 or abs(typed_move[1] - move[1]) > 1e-9:
    failures.append("typing 5 into the move-by x field moved the group from %s to %s" % (move, typed_move))
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
EOF
echo "PASS: the gizmo's arrow and ring and the typed move do what they show."
