#!/usr/bin/env bash
# The gizmo in 2D mode on a tilted flat mesh: data/grid.off (10 x 10 in z = 0) turned so that its normal is
# (1, 1, 1)/√3 and moved to (1, 2, 3), written here as bar.off, which holds no world axis. With its bottom row pinned
# and its top row grabbed (a scene written here, with no motion), in grab mode with the gizmo shown (T), the gizmo is
# aligned with the plane: a screenshot shows the red arrow along the plane's right, the green one along its up, and
# the blue square and ring about its normal. Dragging the red arrow 50 pixels right, then the ring a quarter turn
# counter-clockwise, the saved OFF keeps every vertex in the plane (to 1e-12 of the diagonal), the top row moved
# 50 pixels along the plane's right and turned 90 degrees about its normal, the bottom row where it was; the saved
# scene's turn is about the normal.
# Usage: view_planar_gizmo_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool,
# ImageMagick or python3 is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../../data/grid.off")
source "$here/xvfb_session.sh"

# tilted.py: the tilted grid and the 2D view of it, as the viewer sets it up (mesh_plane.cpp: up is world +Y in the
# plane, right = up × normal; camera.cpp: orthographic, framed on the bounding box, the view right of the 320-pixel
# panel of a 1280 x 800 window).
cat >tilted.py <<'EOF'
import math
def read_off(path):
    words = open(path).read().split()
    assert words[0] == "OFF", path
    nv, nf = int(words[1]), int(words[2])
    return [tuple(float(w) for w in words[4 + 3 * i: 7 + 3 * i]) for i in range(nv)], nf
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def add(a, b, s=1.0): return tuple(x + s * y for x, y in zip(a, b))
def scale(s, a): return tuple(s * x for x in a)
def unit(a): return scale(1 / math.sqrt(dot(a, a)), a)
normal = unit((1.0, 1.0, 1.0))
origin = (1.0, 2.0, 3.0)  # Where the grid's centre (5, 5, 0) goes.
def tilt(p):
    """The rotation taking +z to the normal, about z × normal (Rodrigues), then the move to `origin`."""
    k = unit(cross((0, 0, 1), normal))
    c, s = normal[2], math.sqrt(1 - normal[2] ** 2)
    q = add(p, (-5.0, -5.0, 0.0))
    r = add(add(scale(c, q), scale(s, cross(k, q))), scale(dot(k, q) * (1 - c), k))
    return add(r, origin)
up = unit(add((0, 1, 0), normal, -normal[1]))
right = cross(up, normal)
def view(positions):
    lo = [min(p[a] for p in positions) for a in range(3)]
    hi = [max(p[a] for p in positions) for a in range(3)]
    diagonal = math.sqrt(sum((h - l) ** 2 for l, h in zip(lo, hi)))
    distance = 1.15 * 0.5 * diagonal / math.sin(math.pi / 8)
    return [(l + h) / 2 for l, h in zip(lo, hi)], 2 * distance * math.tan(math.pi / 8) / 800, diagonal
def off_plane(p): return dot(add(p, origin, -1), normal)
EOF

# bar.off: grid.off tilted, in place of the link to it; the bottom row (y = 0) pinned, the top row (y = 10) grabbed.
python3 - "$mesh" <<'EOF'
import json, os, sys
from tilted import *
grid, _ = read_off(sys.argv[1])
lines = open(sys.argv[1]).read().split("\n")
faces = [l for l in lines[2 + len(grid):] if l.strip()]
text = "OFF\n%d %d 0\n" % (len(grid), len(faces)) + "".join("%r %r %r\n" % tilt(p) for p in grid) + "\n".join(faces)
os.remove("bar.off")
open("bar.off", "w").write(text + "\n")
scene = {"mesh": "bar.off", "fixed": [v for v, p in enumerate(grid) if p[1] == 0],
         "handles": [{"vertices": [v for v, p in enumerate(grid) if p[1] == 10]}]}
json.dump(scene, open("tilted.json", "w"))
EOF

start_viewer bar.off --scene tilted.json -o out.off --stats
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
# The gizmo's centre: the centroid of the grabbed row, on screen.
python3 - <<'EOF'
import json
from tilted import *
rest, _ = read_off("bar.off")
target, per_pixel, _ = view(rest)
group = json.load(open("tilted.json"))["handles"][0]["vertices"]
c = [sum(rest[v][a] for v in group) / len(group) for a in range(3)]
d = add(c, target, -1)
x, y = 320 + 480 + dot(d, right) / per_pixel, 400 - dot(d, up) / per_pixel  # The view's centre is the box's.
open("centre.txt", "w").write("%d %d\n" % (round(x), round(y)))
EOF
read -r cx cy <centre.txt
echo "the gizmo's centre is at pixel ($cx, $cy)"
xdotool key 2 t
away
sleep 0.3
shoot gizmo

# The right arrow (along the screen's x), 60 pixels right of the centre, dragged 50 pixels further.
press_and_move $((cx + 60)) "$cy" $((cx + 70)) "$cy" $((cx + 90)) "$cy" $((cx + 110)) "$cy"
xdotool mouseup 1
away
wait_idle
# The ring about the normal (radius 72 pixels; the group moved 50 pixels right) at 45 degrees, swept to 135 degrees;
# a screenshot before the release.
# shellcheck disable=SC2046
press_and_move $(ring_sweep $((cx + 50)) "$cy" 72 45 135)
sleep 0.5
shoot turning
xdotool mouseup 1
away
wait_idle
xdotool key ctrl+s
wait_for "saved the deformed mesh" 1
xdotool key ctrl+shift+s
wait_for "saved the scene" 1
shoot after
grep -v stats viewer.out

python3 - "$cx" "$cy" <<'EOF'
import json, math, subprocess, sys
from tilted import *
cx, cy = int(sys.argv[1]), int(sys.argv[2])
failures = []
def pixels(name):
    data = subprocess.run(["convert", name + ".png", "-depth", "8", "rgb:-"], check=True, capture_output=True).stdout
    return lambda x, y: tuple(data[3 * (y * 1280 + x): 3 * (y * 1280 + x) + 3])
# The gizmo's colours (viewer_drawing.cpp): red, green and blue; a line is 1 pixel wide, so a point drawn on it is
# looked for within 2 pixels.
colours = {"red": (242, 77, 77), "green": (102, 230, 89), "blue": (89, 140, 255)}
at = pixels("gizmo")
def drawn(colour, x, y):
    want = colours[colour]
    near = [(x + i, y + j) for i in range(-2, 3) for j in range(-2, 3)]
    return any(sum(abs(a - b) for a, b in zip(at(*p), want)) < 40 for p in near)
def share(colour, points):
    return sum(drawn(colour, round(x), round(y)) for x, y in points) / len(points)
arm, ring = 90, 72
parts = {
    "the red arrow along the plane's right": share("red", [(cx + t, cy) for t in range(12, arm - 20, 4)]),
    "the green arrow along the plane's up": share("green", [(cx, cy - t) for t in range(12, arm - 20, 4)]),
    "the blue square between them": share("blue", [(cx + t, cy - 0.25 * arm) for t in range(24, 40, 2)]
                                      + [(cx + 0.45 * arm, cy - t) for t in range(24, 40, 2)]),
    "the blue ring about the normal": share("blue", [(cx + ring * math.cos(math.radians(a)),
                                                      cy - ring * math.sin(math.radians(a)))
                                                     for a in range(0, 360, 15)]),
}
for part, fraction in parts.items():
    print("gizmo screenshot: %s, %.0f%% of its points drawn" % (part, 100 * fraction))
    if fraction < 0.8:  # Markers may cover a few.
        failures.append("the plane-aligned gizmo lacks %s (%.0f%% of its points drawn)" % (part, 100 * fraction))

rest, _ = read_off("bar.off")
saved, _ = read_off("out.off")
_, per_pixel, diagonal = view(rest)
print("rest: the largest distance from the plane is %.3g (%.3g of the diagonal)"
      % (max(abs(off_plane(p)) for p in rest), max(abs(off_plane(p)) for p in rest) / diagonal))
worst = max(abs(off_plane(p)) for p in saved)
print("saved: the largest distance from the plane is %.3g (%.3g of the diagonal)" % (worst, worst / diagonal))
if worst > 1e-12 * diagonal:
    failures.append("the saved mesh left its plane: a vertex is %.3g from it" % worst)
scene = json.load(open("tilted.json"))
pinned, group = scene["fixed"], scene["handles"][0]["vertices"]
still = max(math.dist(saved[v], rest[v]) for v in pinned)
if still > 1e-9 * diagonal:
    failures.append("the pinned row moved by up to %g" % still)
free = [v for v in range(len(rest)) if v not in pinned and v not in group]
print("the pinned row moved by up to %.3g; the free vertices by up to %.3f"
      % (still, max(math.dist(saved[v], rest[v]) for v in free)))
def centroid(points, vertices): return [sum(points[v][a] for v in vertices) / len(vertices) for a in range(3)]
# The turn is about the centroid: only the arrow moves it.
move = add(centroid(saved, group), centroid(rest, group), -1)
along, across = dot(move, right), math.sqrt(max(dot(move, move) - dot(move, right) ** 2, 0))
print("the grabbed row moved %.4f along the plane's right (50 pixels: %.4f) and %.2g across it"
      % (along, 50 * per_pixel, across))
if abs(along - 50 * per_pixel) > 1.5 * per_pixel or across > 1e-6 * diagonal:
    failures.append("the red arrow moved the row by %.4f along right and %.3g across, not 50 pixels (%.4f) along "
                    "right" % (along, across, 50 * per_pixel))
first, last = min(group), max(group)
d0, d1 = add(rest[last], rest[first], -1), add(saved[last], saved[first], -1)
turn = math.degrees(math.atan2(dot(normal, cross(d0, d1)), dot(d0, d1)))
print("the grabbed row turned %.2f degrees about the normal" % turn)
if abs(turn - 90) > 3:
    failures.append("the ring turned the row %.2f degrees about the normal, not a quarter turn" % turn)
handle = json.load(open("bar_scene.json"))["handles"][0]
rotate = handle.get("rotate", {})
axis, degrees = rotate.get("axis", [0, 0, 0]), rotate.get("degrees", 0)
print("the saved scene's turn: %s" % rotate)
if dot(axis, normal) < 0:  # The same turn, written about the opposite axis.
    axis, degrees = scale(-1, axis), -degrees
if dot(axis, axis) == 0 or math.dist(unit(axis), normal) > 1e-6 or abs(degrees - 90) > 3:
    failures.append("the saved scene's turn is not a quarter turn about the plane's normal: %s" % rotate)
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
EOF
echo "PASS: on a tilted flat grid the gizmo is aligned with the plane, and its arrow and ring keep the mesh in it."
