#!/usr/bin/env bash
# A region of interest painted in the viewer (issue 13): on data/bar.off, region mode (3) and a box over the upper
# half in x-ray paint the region; a screenshot shows the lower half dimmed; the top is grabbed and dragged with the
# mouse. The lower half must not move at all (bit for bit in the saved mesh), the saved scene carries the region,
# and `arap deform --scene` replays the viewer's shape.
# Usage: view_region_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick or
# python3 is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../../data/bar.off")
source "$here/xvfb_session.sh"

python3 - <<'EOF'
from first_view import *
write_pixels("upper", [pixel(at(-0.2, 0.5, 1.0)), pixel(at(1.2, 1.1, 1.0))])
write_pixels("top", [pixel(at(fx, 0.993, 1.0)) for fx in (0.17, 0.5, 0.83)])
write_pixels("samples", [pixel(at(0.5, 0.2, 1.0)), pixel(at(0.5, 0.8, 1.0))])
EOF
read -r -a upper <upper.txt
read -r -a top <top.txt
read -r -a samples <samples.txt

start_viewer bar.off -o bar_out.off --stats
focus_viewer
sleep 0.5
# Paint the region: every vertex of the upper half, the hidden ones too (x-ray), then back to the normal view.
xdotool key 3 v
box_select "${upper[@]}"
xdotool key v
away
sleep 0.5
xdotool key p
wait_for "wrote screenshot" 1
shot=$(sed -n 's/^arap view: wrote screenshot //p' viewer.out | head -n 1)
# Grab the top and drag it 80 pixels to the right with the mouse.
xdotool key 2 bracketright bracketright
for i in 0 2 4; do click "${top[i]}" "${top[i+1]}"; done
xdotool mousemove --window "$window" "${top[2]}" "${top[3]}"; sleep 0.2
xdotool mousedown 1; sleep 0.1
for i in 1 2 3 4 5 6 7 8; do xdotool mousemove --window "$window" "$(( top[2] + 10 * i ))" "${top[3]}"; sleep 0.05; done
xdotool mouseup 1
away
wait_idle
xdotool key ctrl+s ctrl+shift+s
wait_for "saved the deformed mesh" 1
wait_for "saved the scene" 1
"$arap" deform --scene bar_scene.json -o replay.off -q

lower=$(convert "$shot" -crop "1x1+${samples[0]}+${samples[1]}" -depth 8 txt:- | grep -o '([0-9, ]*)' | head -n 1)
inside=$(convert "$shot" -crop "1x1+${samples[2]}+${samples[3]}" -depth 8 txt:- | grep -o '([0-9, ]*)' | head -n 1)
python3 - "$lower" "$inside" <<'EOF'
import json, math, sys
from first_view import *
out, _ = read_off("bar_out.off")
replay, _ = read_off("replay.off")
scene = json.load(open("bar_scene.json"))
failures = []
region = set(scene.get("region", []))
if not region:
    failures.append("the saved scene has no region")
outside = [v for v in range(len(rest)) if v not in region]
below = [v for v in range(len(rest)) if rest[v][1] < lo[1] + 0.45 * size[1]]
print("region of %d vertices; %d outside, %d in the lower 45%%" % (len(region), len(outside), len(below)))
if any(v in region for v in below):
    failures.append("the region reaches into the lower half, which was not painted")
moved = [v for v in outside if out[v] != rest[v]]
if moved:
    failures.append("%d vertices outside the region moved (vertex %d: %s -> %s)"
                    % (len(moved), moved[0], rest[moved[0]], out[moved[0]]))
shift = max(o[0] - r[0] for o, r in zip(out, rest))
print("the top moved right by %.2f (diagonal %.1f)" % (shift, diagonal))
if shift < 0.05 * diagonal:
    failures.append("the drag moved the top by %.3f only" % shift)
drift = max(math.dist(p, q) for p, q in zip(replay, out))
print("replay of the saved scene: largest difference from the viewer's shape %.2e" % drift)
if drift > 1e-3 * diagonal:
    failures.append("arap deform --scene differs from the viewer's shape by %.4f" % drift)
if any(replay[v] != rest[v] for v in outside):
    failures.append("arap deform --scene moved a vertex outside the region")
dim, lit = [[int(c) for c in s.strip("()").split(",")[:3]] for s in sys.argv[1:3]]
print("screenshot: outside the region %s, inside %s" % (dim, lit))
if not (sum(dim) < 0.6 * sum(lit) and lit[2] > lit[0]):
    failures.append("the outside of the region is not drawn dimmed (%s against %s inside)" % (dim, lit))
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
EOF
echo "PASS: the painted region moved, the rest of the bar stayed where it was."
