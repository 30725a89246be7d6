#!/usr/bin/env bash
# End-to-end test of `arap view` under Xvfb, driven by xdotool: pins the bottom of a bar, grabs its top, moves and
# turns the handle with W and Q, saves mesh, scene and a screenshot, then checks them.
# Usage: view_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick or
# python3 is missing.
set -euo pipefail

arap=$1
work=$2
for tool in Xvfb xdotool convert python3; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "SKIP: $tool is not installed, so the viewer cannot be driven under a virtual display."
    exit 77
  fi
done

rm -rf "$work"
mkdir -p "$work"
cd "$work"

# A free display number: no socket and no lock file.
display=""
for n in $(seq 90 160); do
  if [[ ! -e /tmp/.X11-unix/X$n && ! -e /tmp/.X$n-lock ]]; then display=$n; break; fi
done
[[ -n $display ]] || { echo "FAIL: no free X display number between 90 and 160."; exit 1; }

xvfb_pid=""
viewer_pid=""
cleanup() {
  [[ -n $viewer_pid ]] && kill "$viewer_pid" 2>/dev/null || true
  [[ -n $xvfb_pid ]] && kill "$xvfb_pid" 2>/dev/null || true
  wait 2>/dev/null || true
}
trap cleanup EXIT

Xvfb ":$display" -screen 0 1280x800x24 -nolisten tcp >xvfb.log 2>&1 &
xvfb_pid=$!
for _ in $(seq 50); do [[ -e /tmp/.X11-unix/X$display ]] && break; sleep 0.1; done
export DISPLAY=":$display"

# A 1 x 4 x 1 bar, 3 x 12 x 3 cells, written as OFF, plus the pixel of a few of its points in the first view (the
# same framing as Camera::frame: 45° vertical field of view, 15% margin, view right of the 320-pixel side panel).
python3 - <<'PY'
import math, json
nx, ny, nz = 3, 12, 3
size = (1.0, 4.0, 1.0)
index, verts, faces = {}, [], []
def vid(i, j, k):
    if (i, j, k) not in index:
        index[(i, j, k)] = len(verts)
        verts.append((size[0] * i / nx, size[1] * j / ny, size[2] * k / nz))
    return index[(i, j, k)]
def quad(a, b, c, d):
    faces.extend([(a, b, c), (a, c, d)])
for j in range(ny):
    for k in range(nz):
        quad(vid(0, j, k), vid(0, j, k + 1), vid(0, j + 1, k + 1), vid(0, j + 1, k))
        quad(vid(nx, j, k), vid(nx, j + 1, k), vid(nx, j + 1, k + 1), vid(nx, j, k + 1))
for i in range(nx):
    for k in range(nz):
        quad(vid(i, 0, k), vid(i + 1, 0, k), vid(i + 1, 0, k + 1), vid(i, 0, k + 1))
        quad(vid(i, ny, k), vid(i, ny, k + 1), vid(i + 1, ny, k + 1), vid(i + 1, ny, k))
for i in range(nx):
    for j in range(ny):
        quad(vid(i, j, 0), vid(i, j + 1, 0), vid(i + 1, j + 1, 0), vid(i + 1, j, 0))
        quad(vid(i, j, nz), vid(i + 1, j, nz), vid(i + 1, j + 1, nz), vid(i, j + 1, nz))
with open("bar.off", "w") as f:
    f.write("OFF\n%d %d 0\n" % (len(verts), len(faces)))
    for v in verts:
        f.write("%.17g %.17g %.17g\n" % v)
    for t in faces:
        f.write("3 %d %d %d\n" % t)

width, height, panel = 1280 - 320, 800, 320
fov = math.pi / 4
radius = 0.5 * math.sqrt(sum(s * s for s in size))
half = min(fov / 2, math.atan(math.tan(fov / 2) * width / height))
distance = 1.15 * radius / math.sin(half)
center = [s / 2 for s in size]
def pixel(p):
    depth = distance - (p[2] - center[2])
    f = 1 / math.tan(fov / 2)
    x = f * (p[0] - center[0]) / depth / (width / height)
    y = f * (p[1] - center[1]) / depth
    return [round(panel + (x + 1) / 2 * width), round((1 - y) / 2 * height)]
points = {"bottom": [pixel((x, 0.03, 1.0)) for x in (0.17, 0.5, 0.83)],
          "top": [pixel((x, 3.97, 1.0)) for x in (0.17, 0.5, 0.83)],
          "box": [pixel((-0.2, -0.1, 1.0)), pixel((1.2, 0.4, 1.0))],
          # Just below the top front edge once W has lifted it by 5 steps of 1% of the diagonal.
          "grip": [pixel((0.5, 4.0 + 5 * 0.01 * math.sqrt(18) - 0.06, 1.0))]}
for name, pixels in points.items():
    open(name + ".txt", "w").write(" ".join("%d %d" % tuple(p) for p in pixels) + "\n")
PY
read -r -a bottom <bottom.txt
read -r -a top <top.txt
read -r -a box <box.txt
read -r -a grip <grip.txt

"$arap" view bar.off -o bar_out.off >viewer.out 2>viewer.err &
viewer_pid=$!
window=$(timeout 20 xdotool search --sync --name "arap view" | head -n 1)
xdotool windowfocus --sync "$window" 2>/dev/null || xdotool windowfocus "$window"
sleep 0.5

click() { xdotool mousemove --window "$window" "$1" "$2"; sleep 0.1; xdotool click 1; sleep 0.15; }

# Pin mode: three clicks along the bottom with a small brush, then a box over the bottom rows.
xdotool key 1 bracketright bracketright bracketright bracketright
for i in 0 2 4; do click "${bottom[i]}" "${bottom[i+1]}"; done
xdotool mousemove --window "$window" "${box[0]}" "${box[1]}"
xdotool keydown shift; sleep 0.1
xdotool mousedown 1; sleep 0.1
xdotool mousemove --window "$window" "$(( (box[0] + box[2]) / 2 ))" "$(( (box[1] + box[3]) / 2 ))"; sleep 0.1
xdotool mousemove --window "$window" "${box[2]}" "${box[3]}"; sleep 0.1
xdotool mouseup 1; sleep 0.1
xdotool keyup shift
# Grab mode: three clicks along the top; then five steps up and one counter-clockwise turn.
xdotool key 2
for i in 0 2 4; do click "${top[i]}" "${top[i+1]}"; done
xdotool mousemove --window "$window" 700 780  # Off the mesh, so the brush circle is not in the screenshot's way.
for _ in 1 2 3 4 5; do xdotool key w; sleep 0.1; done
xdotool key q
sleep 1
# Left-drag on a handle vertex in grab mode drags its group 60 pixels to the right.
xdotool mousemove --window "$window" "${grip[0]}" "${grip[1]}"; sleep 0.2
xdotool mousedown 1; sleep 0.1
for i in 1 2 3 4 5 6; do xdotool mousemove --window "$window" "$(( grip[0] + 10 * i ))" "${grip[1]}"; sleep 0.05; done
xdotool mouseup 1
xdotool mousemove --window "$window" 700 780
sleep 2
xdotool key ctrl+s
xdotool key ctrl+shift+s
xdotool key p
for _ in $(seq 50); do
  grep -q "wrote screenshot" viewer.out 2>/dev/null && grep -q "saved the scene" viewer.out 2>/dev/null && break
  sleep 0.1
done
cat viewer.out viewer.err

shot=$(sed -n 's/^arap view: wrote screenshot //p' viewer.out | head -n 1)
[[ -f bar_out.off ]] || { echo "FAIL: Ctrl+S did not write bar_out.off."; exit 1; }
[[ -f bar_scene.json ]] || { echo "FAIL: Ctrl+Shift+S did not write bar_scene.json."; exit 1; }
[[ -n $shot && -f $shot ]] || { echo "FAIL: P did not write a screenshot."; exit 1; }
convert "$shot" -depth 8 rgb:shot.rgb
# The saved scene replays in batch: `arap deform --scene` puts pins and handles where the viewer put them.
"$arap" deform --scene bar_scene.json -o replay.off -q

python3 - "$shot" <<'PY'
import json, math, sys
def read_off(path):
    words = open(path).read().split()
    assert words[0] == "OFF", path
    nv, nf = int(words[1]), int(words[2])
    return [tuple(float(w) for w in words[4 + 3 * i: 7 + 3 * i]) for i in range(nv)], nf
rest, rest_faces = read_off("bar.off")
out, out_faces = read_off("bar_out.off")
scene = json.load(open("bar_scene.json"))
fixed = scene.get("fixed", [])
handles = [v for h in scene.get("handles", []) for v in h["vertices"]]
failures = []
if len(out) != len(rest) or out_faces != rest_faces:
    failures.append("the saved mesh has %d vertices and %d faces, expected %d and %d"
                    % (len(out), out_faces, len(rest), rest_faces))
if any(not math.isfinite(c) for p in out for c in p):
    failures.append("the saved mesh has a NaN or infinite coordinate")
if len(fixed) < 6:
    failures.append("only %d vertices were pinned" % len(fixed))
if any(rest[v][1] > 0.5 for v in fixed):
    failures.append("a pinned vertex is not at the bottom")
if len(handles) < 3:
    failures.append("only %d handle vertices were grabbed" % len(handles))
if any(rest[v][1] < 3.5 for v in handles):
    failures.append("a handle vertex is not at the top")
moved_pins = [v for v in fixed if out[v] != rest[v]]
if moved_pins:
    failures.append("pinned vertices moved: %s" % moved_pins[:5])
step = 0.01 * math.sqrt(1 + 16 + 1)
for v in handles:
    if out[v][1] - rest[v][1] < 3 * step:
        failures.append("handle vertex %d moved up by %.4f only" % (v, out[v][1] - rest[v][1]))
        break
dragged = sum(out[v][0] - rest[v][0] for v in handles) / max(len(handles), 1)
if dragged < 0.2:
    failures.append("dragging the handle 60 pixels right moved it by %.4f only" % dragged)

replay, _ = read_off("replay.off")
for v in fixed + handles:
    if max(abs(a - b) for a, b in zip(replay[v], out[v])) > 1e-9:
        failures.append("arap deform --scene put constrained vertex %d at %s, the viewer at %s"
                        % (v, replay[v], out[v]))
        break
drift = max(max(abs(a - b) for a, b in zip(p, q)) for p, q in zip(replay, out))
if drift > 0.05 * math.sqrt(18):
    failures.append("arap deform --scene differs from the viewer's shape by %.4f" % drift)
print("replay of the saved scene: largest difference from the viewer's shape %.2e" % drift)

data = open("shot.rgb", "rb").read()
w, h = 1280, 800
assert len(data) == 3 * w * h, "unexpected screenshot size"
red = yellow = 0
shades = set()
for i in range(0, len(data), 3):
    x = (i // 3) % w
    if x < 330:
        continue  # The side panel.
    r, g, b = data[i], data[i + 1], data[i + 2]
    if r > 200 and g < 70 and b < 70:
        red += 1
    elif r > 200 and g > 170 and b < 90:
        yellow += 1
    elif b > r + 10 and b > 60:
        shades.add(r + g + b)  # The bluish surface, in as many brightness levels as the lighting gives.
print("screenshot %s: %d red, %d yellow pixels, %d surface shades" % (sys.argv[1], red, yellow, len(shades)))
if red < 30: failures.append("the screenshot shows no red markers")
if yellow < 30: failures.append("the screenshot shows no yellow markers")
if len(shades) < 20: failures.append("the screenshot shows no lit surface")
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
PY
echo "PASS: arap view pinned, grabbed, moved, saved and drew the bar."
