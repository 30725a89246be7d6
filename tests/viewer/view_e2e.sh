#!/usr/bin/env bash
# End-to-end test of `arap view` under Xvfb, driven by xdotool, on the demo bar data/bar.off (30 x 150 x 30): pins
# the bottom, grabs the top, moves and turns the handle with W and Q, drags it, pins one more vertex halfway up the
# bent bar, saves mesh, scene and a screenshot, resets the shape with R and saves again, then checks all of it.
# Usage: view_e2e.sh ARAP_EXECUTABLE WORK_DIR [MESH]; MESH defaults to this checkout's data/bar.off. Exits 77
# (CTest: skipped) when Xvfb, xdotool, ImageMagick or python3 is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "${3:-$here/../../data/bar.off}")
source "$here/xvfb_session.sh"


python3 - <<'EOF'
from first_view import *
write_pixels("bottom", [pixel(at(fx, 0.007, 1.0)) for fx in (0.17, 0.5, 0.83)])
write_pixels("top", [pixel(at(fx, 0.993, 1.0)) for fx in (0.17, 0.5, 0.83)])
write_pixels("box", [pixel(at(-0.2, -0.03, 1.0)), pixel(at(1.2, 0.07, 1.0))])
# Just below the top front edge once W has lifted it by 5 steps.
write_pixels("grip", [pixel((center[0], hi[1] + 5 * step - 0.015 * size[1], hi[2]))])
EOF
read -r -a bottom <bottom.txt
read -r -a top <top.txt
read -r -a box <box.txt
read -r -a grip <grip.txt

start_viewer bar.off -o bar_out.off
focus_viewer
sleep 0.5

# Pin mode: three clicks along the bottom with a brush, then a box over the bottom rows.
xdotool key 1 bracketright bracketright bracketright bracketright
for i in 0 2 4; do click "${bottom[i]}" "${bottom[i+1]}"; done
box_select "${box[@]}"
# Grab mode: three clicks along the top; then five steps up and one counter-clockwise turn.
xdotool key 2
for i in 0 2 4; do click "${top[i]}" "${top[i+1]}"; done
away
for _ in 1 2 3 4 5; do xdotool key w; sleep 0.1; done
xdotool key q
sleep 1
# Left-drag on a handle vertex in grab mode drags its group 60 pixels to the right.
xdotool mousemove --window "$window" "${grip[0]}" "${grip[1]}"; sleep 0.2
xdotool mousedown 1; sleep 0.1
for i in 1 2 3 4 5 6; do xdotool mousemove --window "$window" "$(( grip[0] + 10 * i ))" "${grip[1]}"; sleep 0.05; done
xdotool mouseup 1
away
sleep 1.5

# The bent shape on screen, saved; then one more pin, a single vertex (brush 0) halfway up, where it is now.
xdotool key ctrl+s
wait_for "saved the deformed mesh" 1
cp bar_out.off bent.off
python3 - <<'EOF'
from first_view import *
bent, _ = read_off("bent.off")
write_pixels("middle", [pixel(bent[middle])])
EOF
read -r -a middle <middle.txt
xdotool key 1 bracketleft bracketleft bracketleft bracketleft bracketleft bracketleft bracketleft bracketleft
click "${middle[0]}" "${middle[1]}"
away
sleep 1
xdotool key ctrl+s
xdotool key ctrl+shift+s
xdotool key p
wait_for "saved the deformed mesh" 2
wait_for "saved the scene" 1
wait_for "wrote screenshot" 1
cp bar_out.off pinned.off
cp bar_scene.json pinned_scene.json

# R: back to the rest pose with every selection kept; saved again, mesh and scene.
xdotool key r
sleep 1
xdotool key ctrl+s
xdotool key ctrl+shift+s
wait_for "saved the deformed mesh" 3
wait_for "saved the scene" 2
cp bar_out.off reset.off
cat viewer.out viewer.err

shot=$(sed -n 's/^arap view: wrote screenshot //p' viewer.out | head -n 1)
[[ -n $shot && -f $shot ]] || { echo "FAIL: P did not write a screenshot."; exit 1; }
# The saved scene replays in batch: `arap deform --scene` puts pins and handles where the viewer put them.
"$arap" deform --scene pinned_scene.json -o replay.off -q

python3 - <<'EOF'
import json, sys
from first_view import *
out, out_faces = read_off("pinned.off")
bent, _ = read_off("bent.off")
reset, _ = read_off("reset.off")
replay, _ = read_off("replay.off")
scene = json.load(open("pinned_scene.json"))
fixed = scene.get("fixed", [])
fixed_positions = scene.get("fixed_positions", [])
handles = [v for h in scene.get("handles", []) for v in h["vertices"]]
bottom_pins = [v for v in fixed if v != middle]
failures = []
def far(p, q, tolerance):
    return max(abs(a - b) for a, b in zip(p, q)) > tolerance
if len(out) != len(rest) or out_faces != rest_faces:
    failures.append("the saved mesh has %d vertices and %d faces, expected %d and %d"
                    % (len(out), out_faces, len(rest), rest_faces))
if any(not math.isfinite(c) for p in out + reset for c in p):
    failures.append("a saved mesh has a NaN or infinite coordinate")
if len(bottom_pins) < 6:
    failures.append("only %d vertices were pinned at the bottom" % len(bottom_pins))
if any(rest[v][1] > lo[1] + 0.15 * size[1] for v in bottom_pins):
    failures.append("a pinned vertex is neither at the bottom nor the middle one")
if len(handles) < 3:
    failures.append("only %d handle vertices were grabbed" % len(handles))
if any(rest[v][1] < lo[1] + 0.85 * size[1] for v in handles):
    failures.append("a handle vertex is not at the top")
moved_pins = [v for v in bottom_pins if out[v] != rest[v]]
if moved_pins:
    failures.append("pinned vertices moved: %s" % moved_pins[:5])
for v in handles:
    if out[v][1] - rest[v][1] < 3 * step:
        failures.append("handle vertex %d moved up by %.4f only" % (v, out[v][1] - rest[v][1]))
        break
dragged = sum(out[v][0] - rest[v][0] for v in handles) / max(len(handles), 1)
if dragged < 0.5 * 60 * world_per_pixel(hi[2]):
    failures.append("dragging the handle 60 pixels right moved it by %.4f only" % dragged)

# The vertex pinned on the bent bar stays where it was on screen when pinned, not at its rest position.
bend = math.dist(bent[middle], rest[middle])
if middle not in fixed:
    failures.append("the click on the bent bar's middle did not pin vertex %d (pinned: %s)" % (middle, fixed))
else:
    if bend < 0.02 * diagonal:
        failures.append("the middle moved by %.3f only, too little to tell a pin in place from one at rest" % bend)
    if far(out[middle], bent[middle], 1e-9 * diagonal):
        failures.append("the vertex pinned on the bent bar is at %s in the saved mesh, on screen it was at %s"
                        % (out[middle], bent[middle]))
    if len(fixed_positions) != len(fixed) or far(fixed_positions[fixed.index(middle)], bent[middle], 1e-9 * diagonal):
        failures.append("the scene's fixed_positions do not hold vertex %d where it was pinned" % middle)
print("vertex %d, pinned %.2f from its rest position: %.2e from where it was on screen"
      % (middle, bend, math.dist(out[middle], bent[middle])))

for v in fixed + handles:
    if far(replay[v], out[v], 1e-9 * diagonal):
        failures.append("arap deform --scene put constrained vertex %d at %s, the viewer at %s"
                        % (v, replay[v], out[v]))
        break
drift = max(math.dist(p, q) for p, q in zip(replay, out))
if drift > 0.05 * diagonal:
    failures.append("arap deform --scene differs from the viewer's shape by %.4f" % drift)
print("replay of the saved scene: largest difference from the viewer's shape %.2e" % drift)

# After R: the rest pose, with the selections kept and nothing moved in the scene.
back = max(math.dist(p, q) for p, q in zip(reset, rest))
print("after R: largest distance from the rest pose %.2e (diagonal %.1f)" % (back, diagonal))
if back > 1e-6 * diagonal:
    failures.append("R left the shape %.3g away from the rest pose" % back)
after = json.load(open("bar_scene.json"))
if after.get("fixed") != fixed or [h["vertices"] for h in after.get("handles", [])] != \
        [h["vertices"] for h in scene.get("handles", [])]:
    failures.append("R changed the selections")
if "fixed_positions" in after or any("translate" in h or "rotate" in h for h in after.get("handles", [])):
    failures.append("after R the scene still moves something: %s" % json.dumps(after)[:300])

for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
EOF
"$here/screenshot_check.py" "$shot" 1280 800
echo "PASS: arap view pinned, grabbed, moved, pinned in place, reset, saved and drew data/bar.off."
