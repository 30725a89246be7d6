#!/usr/bin/env bash
# The viewer path of the benchmark: `arap view --stats` on the benchmark's bar under Xvfb, its top handle dragged
# with the mouse in circles (real X events, xdotool) for a fixed time. Prints the solver thread's iterations per
# second and the frames drawn per second while dragging (medians of the per-second figures), and the OpenGL
# renderer, which under Xvfb is Mesa's software rasterizer (llvmpipe) sharing the cores with the solver; then the
# same scene solved by `arap deform` (the batch path), and the viewer's time per iteration against the batch's.
#
#   src/bench/viewer_path.sh ARAP MAKE_DEMO_MESHES WORK_DIR [CELLS] [SECONDS] [REGION]
#
# CELLS defaults to 48 (the 50,690-vertex bar), SECONDS to 12. REGION, a fraction (0.05), makes the scene's region of
# interest the top REGION of the bar, with nothing fixed below it (the outside holds it). Exits 77 when Xvfb or
# xdotool is missing.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
arap=$(realpath "$1")
make_meshes=$(realpath "$2")
work=$(realpath -m "$3")
cells=${4:-48}
seconds=${5:-12}
region=${6:-}
meshes="$work.meshes"
"$make_meshes" --bar "$cells" "$meshes" >/dev/null
mesh="$meshes/bar_$cells.off"
scene="$meshes/bar_$cells.json"
if [[ -n $region ]]; then
  python3 - "$mesh" "$scene" "$region" "$meshes/bar_${cells}_region.json" <<'EOF'
import json, sys
mesh, scene, fraction, out = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
words = open(mesh).read().split()
count = int(words[1])
ys = [float(words[4 + 3 * v + 1]) for v in range(count)]
bottom = max(ys) - fraction * (max(ys) - min(ys))
data = json.load(open(scene))
data["fixed"] = []
data["region"] = [v for v, y in enumerate(ys) if y >= bottom]
json.dump(data, open(out, "w"))
EOF
  scene="$meshes/bar_${cells}_region.json"
fi
source "$root/tests/viewer/xvfb_session.sh"

start_viewer bar.off --scene "$scene" --stats -o shaped.off
focus_viewer
wait_for "solver iterating" 1 120
wait_idle
xdotool key ctrl+s
wait_for "saved the deformed mesh" 1 60

# Where the moved top is on screen: the front handle vertex nearest the handle's centre, in the first view.
python3 - "$scene" <<'EOF' >grip.txt
import json, sys
from first_view import *
shaped, _ = read_off("shaped.off")
handle = json.load(open(sys.argv[1]))["handles"][0]["vertices"]
centre = [sum(shaped[v][a] for v in handle) / len(handle) for a in range(3)]
front = max(shaped[v][2] for v in handle)
grip = min((v for v in handle if shaped[v][2] > front - 0.05 * size[2]),
           key=lambda v: (shaped[v][0] - centre[0]) ** 2 + (shaped[v][1] - centre[1]) ** 2)
print(*pixel(shaped[grip]))
EOF
read -r gx gy <grip.txt

xdotool key 2
xdotool mousemove --window "$window" "$gx" "$gy"
sleep 0.3
xdotool mousedown 1
start_line=$(wc -l <viewer.out)
python3 - "$window" "$gx" "$gy" "$seconds" <<'EOF' | xdotool -
import math, sys
window, x, y, seconds = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
rate = 30  # Pointer events per second, a hand's pace.
for k in range(1, int(seconds * rate) + 1):
    angle = 2 * math.pi * k / (2.5 * rate)  # One circle of 40 pixels radius every 2.5 s.
    print("mousemove --window %s %d %d" % (window, x + 40 * math.sin(angle), y - 40 + 40 * math.cos(angle)))
    print("sleep %.3f" % (1 / rate))
EOF
end_line=$(wc -l <viewer.out)
xdotool mouseup 1
wait_idle

"$arap" deform bar.off --scene "$scene" -o batch.off --report batch.json -q

python3 - "$start_line" "$end_line" "$cells" "$seconds" <<'EOF'
import json, re, statistics, sys
start, end, cells, seconds = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3], sys.argv[4]
lines = open("viewer.out").read().splitlines()
renderer = next((l.split("stats: ", 1)[1] for l in lines if "stats: OpenGL" in l), "OpenGL ?")
rates = [re.search(r"([\d.]+) iterations/s on the solver thread, ([\d.]+) frames/s drawn \(last frame ([\d.]+) ms",
                   l) for l in lines[start:end]]
rates = [tuple(float(g) for g in m.groups()) for m in rates if m][1:]  # The first second is partly before the drag.
if len(rates) < 3:
    sys.exit("viewer_path.sh: only %d per-second figures while dragging; see %s" % (len(rates), "viewer.out"))
if statistics.median(r[0] for r in rates) == 0:
    sys.exit("viewer_path.sh: no iterations while dragging: the press missed the handle; see viewer.out")
vertices = open("bar.off").read().split(None, 3)[1]
region = json.load(open("batch.json")).get("region_vertices")
print("Viewer path: bar:%s (%s vertices%s), its top handle dragged in circles for %s s under Xvfb; %s." %
      (cells, vertices, ", a region of %s" % region if region else "", seconds, renderer))
print("Medians of %d one-second figures: %.1f iterations/s on the solver thread, %.1f frames/s drawn, %.0f ms per "
      "frame." % (len(rates), statistics.median(r[0] for r in rates), statistics.median(r[1] for r in rates),
                  statistics.median(r[2] for r in rates)))
batch = json.load(open("batch.json"))
batch_ms = batch["timings_ms"]["solve"] / max(batch["iterations"], 1)
viewer_ms = 1000 / statistics.median(r[0] for r in rates)
print("Per iteration: %.1f ms on the viewer's solver thread while dragging, %.1f ms in arap deform on the same scene "
      "(%d iterations): %.2fx." % (viewer_ms, batch_ms, batch["iterations"], viewer_ms / batch_ms))
EOF
python3 "$root/tests/viewer/close_window.py" "$window"
