#!/usr/bin/env bash
# The viewer under abuse, under Xvfb with real input events (xdotool). On the demo bar data/bar.off: keys and clicks
# before the first frame, grabbing with nothing pinned, dragging with no handle, pinning every vertex, 1000 rapid
# key presses, a save that fails and is then made elsewhere, resizing the window to 1 x 1 and back, and closing it.
# On the benchmark's 371K-vertex bar: input before the first frame and closing while the factorization runs. After
# each step the viewer must still run and answer, and what it saves must be exactly what the steps asked for.
# Usage: view_abuse_e2e.sh ARAP_EXECUTABLE MAKE_DEMO_MESHES_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when
# Xvfb, xdotool, ImageMagick or python3 is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
make_meshes=$(realpath "$2")
work=$(realpath -m "$3")
mesh=$(realpath "$here/../../data/bar.off")
source "$here/xvfb_session.sh"
mkdir out

python3 - <<'EOF'
from first_view import *
write_pixels("top", [pixel(at(fx, 0.993, 1.0)) for fx in (0.17, 0.5, 0.83)])
write_pixels("bottom", [pixel(at(fx, 0.007, 1.0)) for fx in (0.17, 0.5, 0.83)])
write_pixels("middle", [pixel(at(0.5, 0.5, 1.0))])
EOF
read -r -a top <top.txt
read -r -a bottom <bottom.txt
read -r -a middle <middle.txt

# check NAME PYTHON: runs the python check (with first_view's names, `mesh` = out/bar_out.off and `scene` =
# bar_scene.json as saved last) and fails the test with its messages.
check() {
  echo "--- $1"
  if ! python3 - "$1" <<EOF
import json, sys
from first_view import *
mesh, faces = read_off("out/bar_out.off")
scene = json.load(open("bar_scene.json"))
failures = []
if len(mesh) != len(rest) or faces != rest_faces or any(not math.isfinite(c) for p in mesh for c in p):
    failures.append("the saved mesh has other counts than the input, or a coordinate that is not finite")
handles = [v for h in scene.get("handles", []) for v in h["vertices"]]
def off_by(p, q):
    return max(abs(a - b) for a, b in zip(p, q))
$2
for f in failures:
    print("FAIL (%s): %s" % (sys.argv[1], f))
sys.exit(1 if failures else 0)
EOF
  then
    cat viewer.out viewer.err
    exit 1
  fi
}

# save COUNT: Ctrl+S and Ctrl+Shift+S, waiting for the COUNT-th save of each (the viewer answers within 10 s).
save() {
  xdotool key ctrl+s ctrl+shift+s
  wait_for "saved the deformed mesh" "$1"
  wait_for "saved the scene" "$1"
}
press() { for _ in $(seq "$2"); do xdotool key "$1"; done; }

start_viewer bar.off -o out/bar_out.off --stats
focus_viewer

# 1. Keys and clicks before the first frame: every mode, moves, brush, undo/redo, reset, clear; camera mode last.
xdotool key 2 w a q e 1 bracketright x x ctrl+z ctrl+y r c bracketleft 0
click "${middle[0]}" "${middle[1]}"
sleep 0.5
alive "keys and clicks before the first frame"

# 2. Grab with nothing pinned: the top, moved 3 steps up. The handle lands exactly; nothing else is held.
xdotool key 2 bracketright bracketright bracketright bracketright
for i in 0 2 4; do click "${top[i]}" "${top[i+1]}"; done
away
press w 3
wait_idle
save 1
alive "grabbing with nothing pinned"
check "grab with nothing pinned" '
if scene.get("fixed"): failures.append("something was pinned: %s" % scene["fixed"][:5])
if len(handles) < 3: failures.append("only %d handle vertices" % len(handles))
for v in handles:
    if off_by(mesh[v], (rest[v][0], rest[v][1] + 3 * step, rest[v][2])) > 1e-9 * diagonal:
        failures.append("handle vertex %d is at %s, 3 steps above %s" % (v, mesh[v], rest[v])); break'

# 3. Dragging with no handle: after R and C nothing is constrained; a left-drag on the bar in grab mode only
# selects the vertices under the press (there is no group to drag), so nothing moves.
xdotool key r c 2
sleep 0.5
xdotool mousemove --window "$window" "${middle[0]}" "${middle[1]}"; sleep 0.1
xdotool mousedown 1
for i in 1 2 3 4 5 6 7 8; do xdotool mousemove --window "$window" $(( middle[0] + 10 * i )) "${middle[1]}"; sleep 0.03; done
xdotool mouseup 1
away
wait_idle
save 2
alive "dragging with no handle"
check "drag with no handle" '
if not handles: failures.append("the press on the bar selected no handle vertex")
if any("translate" in h or "rotate" in h for h in scene["handles"]): failures.append("the drag moved a handle")
moved = max(off_by(p, q) for p, q in zip(mesh, rest))
if moved > 1e-6 * diagonal: failures.append("the bar moved by %.3g" % moved)'

# 4. Pin every vertex (in x-ray, with a brush far larger than the bar), then, x-ray off, grab one of them and move
# it 2 steps up: that vertex moves, every other one stays exactly where it was pinned.
xdotool key c 1 v
press bracketright 12
click "${middle[0]}" "${middle[1]}"
xdotool key v
wait_idle
save 3
check "pin every vertex" '
if len(scene["fixed"]) != len(rest): failures.append("%d of %d vertices pinned" % (len(scene["fixed"]), len(rest)))'
xdotool key 2
press bracketleft 30
click "${top[2]}" "${top[3]}"
away
press w 2
wait_idle
save 4
alive "pinning every vertex"
check "one vertex grabbed out of all pinned" '
if len(handles) != 1: failures.append("%d handle vertices, expected the one clicked" % len(handles))
elif off_by(mesh[handles[0]], (rest[handles[0]][0], rest[handles[0]][1] + 2 * step, rest[handles[0]][2])) > 1e-9 * diagonal:
    failures.append("the grabbed vertex is at %s" % (mesh[handles[0]],))
if len(scene["fixed"]) != len(rest) - 1: failures.append("%d vertices pinned" % len(scene["fixed"]))
for v in scene["fixed"]:
    if mesh[v] != rest[v]: failures.append("pinned vertex %d moved" % v); break'

# 5. 1000 rapid key presses on a pinned bottom and a grabbed top: none is lost (the saved motion is their sum) and
# the viewer answers a save within 10 s of the last one.
xdotool key c 1
press bracketright 4
for i in 0 2 4; do click "${bottom[i]}" "${bottom[i+1]}"; done
xdotool key 2
for i in 0 2 4; do click "${top[i]}" "${top[i+1]}"; done
away
python3 -c '
import random
random.seed(7)
keys = ["w"] * 300 + ["s"] * 200 + ["d"] * 150 + ["a"] * 130 + ["q"] * 110 + ["e"] * 110
random.shuffle(keys)
print(" ".join(keys))' >keys.txt
read -r -a keys <keys.txt
xdotool key --delay 1 "${keys[@]}"
alive "1000 rapid key presses"
sleep 0.5
wait_idle
wait_quiet  # On a loaded machine the last keys may still be on their way when wait_idle looks.
save 5
check "1000 rapid key presses" '
if len(scene["handles"]) != 1: failures.append("%d handle groups" % len(scene["handles"]))
else:
    translate = scene["handles"][0].get("translate", [0, 0, 0])
    expected = (20 * step, 100 * step, 0)
    if off_by(translate, expected) > 1e-9 * diagonal:
        failures.append("the handle moved by %s, the keys asked for %s" % (translate, expected))
    if abs(scene["handles"][0].get("rotate", {}).get("degrees", 0)) > 1e-6:
        failures.append("110 Q and 110 E left a rotation: %s" % scene["handles"][0]["rotate"])
# A handle starts where it was grabbed: on the shape the previous steps left, within the solver tolerance of rest.
group = scene["handles"][0] if scene["handles"] else {}
start = dict(zip(group.get("vertices", []), group.get("start_positions", [])))
for v in handles:
    p = start.get(v, rest[v])
    if off_by(mesh[v], (p[0] + 20 * step, p[1] + 100 * step, p[2])) > 1e-6 * diagonal:
        failures.append("handle vertex %d is at %s, grabbed at %s" % (v, mesh[v], p)); break'

# 6. A save that fails (a folder where the mesh should go) keeps the previous file and the work, and another path
# typed under "Save to" then takes it.
cp out/bar_out.off before_failure.off
mv out/bar_out.off out/kept.off
mkdir out/bar_out.off
xdotool key w
sleep 0.5
wait_idle
xdotool key ctrl+s
for _ in $(seq 100); do grep -q "The mesh was not saved" viewer.err && break; sleep 0.1; done
grep "The mesh was not saved" viewer.err || { echo "FAIL: saving onto a folder did not fail."; cat viewer.out viewer.err; exit 1; }
rmdir out/bar_out.off
[[ ! -e out/bar_out.off ]] || { echo "FAIL: the failed save left a file behind."; exit 1; }
ls out | grep -v '^kept.off$' && { echo "FAIL: the failed save left a temporary file in out/."; exit 1; }
# The failure puts the keyboard in the "mesh file" field under "Save to": select all, type another path, Enter.
# ImGui 1.86 polls key states once a frame, so Ctrl+A and Enter are held for a few frames as a hand would.
sleep 0.5
hold() { xdotool keydown "$1"; sleep 0.2; xdotool keyup "$1"; sleep 0.1; }
hold ctrl+a
xdotool type --delay 5 "$work/out/elsewhere.off"
sleep 0.5
import -window root typed.png  # What the field showed, for a failure's post-mortem.
hold Return
wait_for "saved the deformed mesh to $work/out/elsewhere.off" 1
cmp -s before_failure.off out/kept.off || { echo "FAIL: the earlier save was changed."; exit 1; }
python3 - <<'EOF' || { cat viewer.out viewer.err; exit 1; }
from first_view import *
import sys
moved, _ = read_off("out/elsewhere.off")
before, _ = read_off("before_failure.off")
# One more W after the failure: the shape saved elsewhere is the work, moved on by one step.
if max(abs(a - b) for p, q in zip(moved, before) for a, b in zip(p, q)) < 0.5 * step:
    sys.exit("FAIL: the mesh saved elsewhere is not the work on screen")
EOF

# 7. Resize to 1 x 1 (a solve runs meanwhile) and back; the window still draws the bar and its markers.
xdotool windowsize "$window" 1 1
sleep 0.5
xdotool key w
sleep 0.5
alive "resizing to 1 x 1"
xdotool windowsize "$window" 1280 800
sleep 1
focus_viewer
xdotool key f  # Frames the bar, whose top the keys moved out of the first view.
sleep 0.3
xdotool key p
wait_for "wrote screenshot" 1
alive "resizing back"
shot=$(sed -n 's/^arap view: wrote screenshot //p' viewer.out | tail -n 1)
"$here/screenshot_check.py" "$shot" 1280 800 || { cat viewer.out viewer.err; exit 1; }

# 8. Closing the window (the window manager's close button) with unsaved edits asks first; D discards them and the
# viewer ends cleanly.
python3 "$here/close_window.py" "$window"
wait_for "unsaved changes: asking" 1
alive "the close button with unsaved changes"
xdotool key d
for _ in $(seq 100); do kill -0 "$viewer_pid" 2>/dev/null || break; sleep 0.1; done
status=0
wait "$viewer_pid" || status=$?
viewer_pid=""
[[ $status -eq 0 ]] || { echo "FAIL: the viewer exited with status $status when closed."; cat viewer.out viewer.err; exit 1; }

# 9. The 371K-vertex bar: keys and a click while it loads, then a close while the factorization runs. The window
# goes at once and the process ends without waiting for the factorization.
# With the LU backend the factorization of its 337K unknowns takes several seconds (CHOLMOD's under one), so the close
# lands inside it even when the software renderer is slow to draw the first frame.
"$make_meshes" --bar 130 big >/dev/null
python3 -c '
import json, sys
scene = json.load(open("big/bar_130.json"))
scene["solver"] = {"backend": "lu"}
json.dump(scene, open("big/bar_130_lu.json", "w"))'
start_viewer big/bar_130.off --scene big/bar_130_lu.json --stats
focus_viewer
xdotool key x f x  # Keys that change the view, not the edit, so the close asks nothing.
click "${middle[0]}" "${middle[1]}"  # Camera mode: an orbit.
wait_for "solver factoring" 1 60
python3 "$here/close_window.py" "$window"
closed=$(date +%s%N)
for _ in $(seq 30); do xdotool search --onlyvisible --name "arap view" >/dev/null || break; sleep 0.1; done
hidden_ms=$(( ($(date +%s%N) - closed) / 1000000 ))
for _ in $(seq 100); do kill -0 "$viewer_pid" 2>/dev/null || break; sleep 0.1; done
exit_ms=$(( ($(date +%s%N) - closed) / 1000000 ))
status=0
kill -0 "$viewer_pid" 2>/dev/null && status=124
[[ $status -eq 0 ]] && { wait "$viewer_pid" || status=$?; }
cat viewer.out viewer.err
echo "closed during the factorization: window hidden after $hidden_ms ms, process ended after $exit_ms ms"
[[ $status -eq 0 ]] || { echo "FAIL: closed during the factorization, the viewer ended with status $status."; exit 1; }
viewer_pid=""
grep -q "closed while the solver was setting up" viewer.out ||
  { echo "FAIL: the factorization had ended before the close arrived; the test did not close during it."; exit 1; }
(( hidden_ms < 3000 )) || { echo "FAIL: the window stayed on screen $hidden_ms ms after the close."; exit 1; }
echo "PASS: the viewer survived early input, grabbing with nothing pinned, dragging with no handle, pinning every"\
     "vertex, 1000 rapid keys, a failed save, a 1 x 1 window and a close during the factorization."
