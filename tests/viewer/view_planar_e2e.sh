#!/usr/bin/env bash
# 2D mode on a flat mesh, data/grid.off (10 x 10 in z = 0): it opens face-on, orthographic, from +z with +y up,
# judged from a screenshot (a square of the mesh's colour, 10 units wide at the orthographic scale); a right-drag
# pans instead of orbiting (the square moves and stays a square); with the bottom rows pinned and the top rows
# grabbed (a scene written here, with no motion), D three times and Q three times move the top right and turn it
# counter-clockwise in the plane: the saved OFF keeps every z at 0.
# Usage: view_planar_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick or
# python3 is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../../data/grid.off")
source "$here/xvfb_session.sh"

# The bottom tenth pinned, the top tenth grabbed, neither moved (data/grid.json's motion leaves the plane).
cat >planar.json <<'JSON'
{ "mesh": "bar.off",
  "fixed": { "lowest": 0.1 },
  "handles": [ { "vertices": { "highest": 0.1 } } ] }
JSON

start_viewer bar.off --scene planar.json -o out.off --stats
focus_viewer
sleep 0.5
wait_idle
shots=0
shoot() {  # shoot NAME: a screenshot, copied to NAME.png
  xdotool key p
  shots=$((shots + 1))
  wait_for "wrote screenshot" "$shots"
  cp "$(sed -n 's/^arap view: wrote screenshot //p' viewer.out | tail -n 1)" "$1.png"
}
away
sleep 0.3
shoot face_on
# A right-drag 60 pixels to the right, on the middle of the grid (between the pinned and the grabbed rows).
xdotool mousemove --window "$window" 800 400; sleep 0.2
xdotool mousedown 3; sleep 0.1
for x in 815 830 845 860; do xdotool mousemove --window "$window" "$x" 400; sleep 0.05; done
xdotool mouseup 3
away
sleep 0.3
shoot panned
xdotool key 2
for _ in 1 2 3; do xdotool key d; sleep 0.1; done
for _ in 1 2 3; do xdotool key q; sleep 0.1; done
away
wait_idle
xdotool key ctrl+s
wait_for "saved the deformed mesh" 1
shoot after
grep -v stats viewer.out

python3 - <<'EOF'
import math, subprocess, sys
from first_view import *
def pixels(name):
    data = subprocess.run(["convert", name + ".png", "-depth", "8", "rgb:-"], check=True, capture_output=True).stdout
    return lambda x, y: tuple(data[3 * (y * 1280 + x): 3 * (y * 1280 + x) + 3])
def mesh_box(name):
    """The box of the pixels of the mesh's colour (light blue, the plain material; not the background, not a marker),
    and how much of the box they fill."""
    at = pixels(name)
    xs, ys = [], []
    for y in range(800):
        for x in range(330, 1280):
            r, g, b = at(x, y)
            if b > r + 20 and abs(r - 41) + abs(g - 43) + abs(b - 51) > 30:
                xs.append(x); ys.append(y)
    if not xs:
        return 0, 0, 0, 0, 0
    w, h = max(xs) - min(xs) + 1, max(ys) - min(ys) + 1
    return min(xs), min(ys), w, h, len(xs) / (w * h)
failures = []
side = 10 / world_per_pixel(0)  # 10 units at the orthographic scale (the perspective's at the plane).
x0, y0, w, h, fill = mesh_box("face_on")
print("face-on: %d x %d pixels at (%d, %d), %.0f%% of it the mesh's colour (a 10 x 10 square is %.1f)"
      % (w, h, x0, y0, 100 * fill, side))
if abs(w - side) > 3 or abs(h - side) > 3 or fill < 0.8:  # The markers cover the rest.
    failures.append("the first view is not the grid face-on: %d x %d pixels, %.0f%% filled" % (w, h, 100 * fill))
expected = pixel([0, 10, 0])  # The top-left corner, as the front view places it.
if abs(x0 - expected[0]) > 3 or abs(y0 - expected[1]) > 3:
    failures.append("the grid's top-left corner is at (%d, %d), not (%d, %d) as seen from +z with +y up"
                    % (x0, y0, expected[0], expected[1]))
px0, py0, pw, ph, pfill = mesh_box("panned")
print("after a right-drag of 60 pixels: %d x %d pixels at (%d, %d)" % (pw, ph, px0, py0))
if abs(pw - w) > 2 or abs(ph - h) > 2 or abs(px0 - x0 - 60) > 3 or abs(py0 - y0) > 3:
    failures.append("a right-drag did not pan (the square went from %d x %d at (%d, %d) to %d x %d at (%d, %d))"
                    % (w, h, x0, y0, pw, ph, px0, py0))
saved, _ = read_off("out.off")
worst = max(abs(p[2]) for p in saved)
print("saved: the largest |z| is %g" % worst)
if worst > 1e-12 * diagonal:
    failures.append("the saved mesh left its plane: |z| up to %g" % worst)
group = [v for v in range(len(rest)) if rest[v][1] >= hi[1] - 0.1 * size[1]]  # The grabbed rows.
shift = sum(saved[v][0] - rest[v][0] for v in group) / len(group)  # Turns are about the centroid: only D moves it.
top = sorted((v for v in range(len(rest)) if rest[v][1] == hi[1]), key=lambda v: rest[v][0])
rise = saved[top[-1]][1] - saved[top[0]][1]  # Counter-clockwise: the right end of the top row goes up.
print("the grabbed rows moved %.4f in x (3 steps: %.4f); the top row's right end is %.3f above its left"
      % (shift, 3 * step, rise))
if abs(shift - 3 * step) > 1e-6 * diagonal:  # Handles land on their targets.
    failures.append("D three times moved the grabbed rows %.4f in x, not %.4f" % (shift, 3 * step))
if abs(rise - 10 * math.sin(math.radians(15))) > 1e-6 * diagonal:  # 15 degrees over 10 units.
    failures.append("Q three times did not turn the top row 15 degrees counter-clockwise (its right end is %.3f "
                    "above its left)" % rise)
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
EOF
echo "PASS: the flat grid opens face-on in 2D mode, pans, and moves and turns in its plane."
