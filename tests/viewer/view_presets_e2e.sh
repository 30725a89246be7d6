#!/usr/bin/env bash
# View presets, the orthographic view and framing the selection, on data/bar.off (30 x 150 x 30), judged from
# screenshots: numpad 7 then 5 shows the top as a square exactly 30 units wide at the orthographic scale; a click
# there pins a vertex of the top face; numpad 3 shows the side, five times taller than wide; numpad . brings the
# pinned vertex to the middle of the view, close up; Home, Ctrl+numpad 1 and 5 give the whole back in perspective.
# Usage: view_presets_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick or
# python3 is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../../data/bar.off")
source "$here/xvfb_session.sh"

start_viewer bar.off
focus_viewer
sleep 0.5
shots=0
shoot() {  # shoot NAME: a screenshot, copied to NAME.png
  xdotool key p
  shots=$((shots + 1))
  wait_for "wrote screenshot" "$shots"
  cp "$(sed -n 's/^arap view: wrote screenshot //p' viewer.out | tail -n 1)" "$1.png"
}
xdotool key KP_7 KP_5
sleep 0.5
shoot top
xdotool key 1
click 800 400  # The middle of the view: the middle of the top face.
away
xdotool key ctrl+shift+s
wait_for "saved the scene" 1
xdotool key KP_3
sleep 0.5
shoot right
xdotool key KP_Decimal
sleep 0.5
shoot selection
xdotool key Home ctrl+KP_1 KP_5
sleep 0.5
shoot back

python3 - <<'EOF'
import json, math, subprocess, sys
from first_view import *
def red_centre(name):
    data = subprocess.run(["convert", name + ".png", "-depth", "8", "rgb:-"], check=True, capture_output=True).stdout
    red = [((i // 3) % 1280, (i // 3) // 1280) for i in range(0, len(data), 3)
           if (i // 3) % 1280 >= 330 and data[i] > 200 and data[i + 1] < 70 and data[i + 2] < 70]
    return (sum(x for x, _ in red) / len(red), sum(y for _, y in red) / len(red), len(red)) if red else (0, 0, 0)
def surface_box(name):
    data = subprocess.run(["convert", name + ".png", "-depth", "8", "rgb:-"], check=True, capture_output=True).stdout
    xs, ys, count = [], [], 0
    for i in range(0, len(data), 3):
        x, y = (i // 3) % 1280, (i // 3) // 1280
        if x < 330 or y >= 800:
            continue
        if abs(data[i] - 41) + abs(data[i + 1] - 43) + abs(data[i + 2] - 51) > 30:
            xs.append(x); ys.append(y); count += 1
    return (max(xs) - min(xs) + 1, max(ys) - min(ys) + 1, count) if xs else (0, 0, 0)
failures = []
side = 30 / world_per_pixel(center[2])  # 30 units at the orthographic scale, the perspective's at the target.
w, h, _ = surface_box("top")
print("top, orthographic: %d x %d pixels (a 30 x 30 square is %.1f)" % (w, h, side))
if abs(w - side) > 3 or abs(h - side) > 3:
    failures.append("the orthographic top view shows %d x %d pixels, not a %.0f-pixel square" % (w, h, side))
fixed = json.load(open("bar_scene.json"))["fixed"]
if len(fixed) != 1 or rest[fixed[0]][1] != hi[1]:
    failures.append("the click in the top view pinned %s, not one vertex of the top face" % fixed)
w, h, _ = surface_box("right")
print("right, orthographic: %d x %d pixels" % (w, h))
if abs(h / max(w, 1) - 5) > 0.3:
    failures.append("the right view is %d x %d pixels, not five times taller than wide" % (w, h))
# The vertex is on the top edge seen from the side: the surface fills the lower half of the view, up to it.
w, h, covered = surface_box("selection")
x, y, red = red_centre("selection")
print("framing the selection: the marker at (%.0f, %.0f), the surface %d x %d pixels" % (x, y, w, h))
if not red or abs(x - 800) > 10 or abs(y - 400) > 10:
    failures.append("numpad . did not bring the pinned vertex to the middle of the view (its marker is at %.0f, %.0f)"
                    % (x, y))
if w < 900 or covered < 0.4 * 950 * 800:
    failures.append("numpad . did not zoom onto the pinned vertex (the surface is %d pixels wide)" % w)
w, h, _ = surface_box("back")
print("back, perspective: %d x %d pixels" % (w, h))
if w == 0 or h / w < 3:
    failures.append("the back view is %d x %d pixels, not the tall bar" % (w, h))
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
EOF
echo "PASS: view presets, the orthographic view and framing the selection."
