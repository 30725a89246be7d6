#!/usr/bin/env bash
# A click selects only what is visible at its pixel, and a marker is selectable where it is drawn (issue 12,
# defect 1). On data/bar.off in the first view only the front face (z = max) can be seen:
# 1. with a brush, clicks along the lower silhouette pin front vertices only, none of the hidden bottom face;
# 2. a pinned vertex on the silhouette is unpinned by a Ctrl+click on the half of its marker outside the mesh;
# 3. a handle on the upper silhouette is dragged from the half of its marker outside the mesh;
# 4. in x-ray (V) the same brush clicks reach the hidden bottom face too, and its markers are drawn through the
#    see-through surface (a screenshot).
# Usage: view_pick_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick or
# python3 is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../../data/bar.off")
source "$here/xvfb_session.sh"

python3 - <<'EOF'
from first_view import *
# One pixel inside the lower silhouette, along it.
write_pixels("edge", [[x, y - 1] for x, y in (pixel(at(fx, 0.0, 1.0)) for fx in (0.1, 0.3, 0.5, 0.7, 0.9))])
def edge_vertex(y):  # The front vertex on the edge at height y nearest the middle.
    return min((v for v in range(len(rest)) if rest[v][2] == hi[2] and rest[v][1] == y),
               key=lambda v: abs(rest[v][0] - center[0]))
low, high = edge_vertex(lo[1]), edge_vertex(hi[1])
open("vertices.txt", "w").write("%d %d\n" % (low, high))
write_pixels("low", [pixel(rest[low])])
write_pixels("high", [pixel(rest[high])])
EOF
read -r -a edge <edge.txt
read -r -a low <low.txt
read -r -a high <high.txt

start_viewer bar.off -o bar_out.off --stats
focus_viewer
sleep 0.5
scene_number=0
save_scene() {
  xdotool key ctrl+shift+s
  scene_number=$((scene_number + 1))
  wait_for "saved the scene" "$scene_number"
  cp bar_scene.json "scene_$1.json"
}

# 1. A brush of 10.5 (4 presses), larger than the bar's 7.5 spacing, clicked along the lower silhouette.
xdotool key 1 bracketright bracketright bracketright bracketright
for i in 0 2 4 6 8; do click "${edge[i]}" "${edge[i+1]}"; done
away
save_scene brush

# 4. X-ray: the same brush clicks again; a screenshot of the markers through the surface; x-ray off.
xdotool key c v
for i in 0 2 4 6 8; do click "${edge[i]}" "${edge[i+1]}"; done
away
save_scene xray
xdotool key p
wait_for "wrote screenshot" 1
xdotool key v

# 2. One vertex (brush 0) on the lower silhouette, pinned; then Ctrl+click 3 pixels below it, off the mesh but on
# its 9-pixel marker.
xdotool key c
for _ in $(seq 8); do xdotool key bracketleft; done
click "${low[0]}" "${low[1]}"
away
save_scene pinned
xdotool mousemove --window "$window" "${low[0]}" "$(( low[1] + 3 ))"; sleep 0.1
xdotool keydown ctrl; sleep 0.1
xdotool click 1; sleep 0.1
xdotool keyup ctrl; sleep 0.1
away
save_scene unpinned

# 3. One vertex on the upper silhouette grabbed; dragged 40 pixels right from 3 pixels above it.
xdotool key 2
click "${high[0]}" "${high[1]}"
away
xdotool mousemove --window "$window" "${high[0]}" "$(( high[1] - 3 ))"; sleep 0.2
xdotool mousedown 1; sleep 0.1
for i in 1 2 3 4; do xdotool mousemove --window "$window" "$(( high[0] + 10 * i ))" "$(( high[1] - 3 ))"; sleep 0.05; done
xdotool mouseup 1
away
wait_idle
save_scene dragged
cat viewer.out viewer.err

python3 - <<'EOF'
import json, sys
from first_view import *
low, high = map(int, open("vertices.txt").read().split())
scene = {name: json.load(open("scene_%s.json" % name)) for name in ("brush", "pinned", "unpinned", "dragged", "xray")}
failures = []
brushed = scene["brush"]["fixed"]
hidden = [v for v in brushed if rest[v][2] != hi[2]]
print("the brush along the lower silhouette pinned %d vertices, %d of them hidden" % (len(brushed), len(hidden)))
if len(brushed) < 5:
    failures.append("the brush pinned %d vertices only" % len(brushed))
if hidden:
    failures.append("clicks on the front face pinned hidden vertices %s (not on the front face)" % hidden[:8])
if scene["pinned"]["fixed"] != [low]:
    failures.append("the click on vertex %d pinned %s" % (low, scene["pinned"]["fixed"]))
elif scene["unpinned"]["fixed"]:
    failures.append("Ctrl+click on the marker of vertex %d outside the mesh left %s pinned"
                    % (low, scene["unpinned"]["fixed"]))
handles = scene["dragged"]["handles"]
if [h["vertices"] for h in handles] != [[high]]:
    failures.append("the click on vertex %d grabbed %s" % (high, [h["vertices"] for h in handles]))
else:
    moved = handles[0].get("translate", [0, 0, 0])[0]
    print("dragged from the marker outside the mesh by %.2f (40 pixels = %.2f)" % (moved, 40 * world_per_pixel(hi[2])))
    if moved < 0.5 * 40 * world_per_pixel(hi[2]):
        failures.append("the drag from the marker of vertex %d outside the mesh moved it by %.3f only" % (high, moved))
through = [v for v in scene["xray"]["fixed"] if rest[v][2] != hi[2]]
print("in x-ray the same clicks pinned %d vertices, %d of them hidden" % (len(scene["xray"]["fixed"]), len(through)))
if not through:
    failures.append("in x-ray the brush pinned no hidden vertex")
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
EOF
# The x-ray screenshot draws the hidden row of markers (the bottom face's, z = 22.5) between the two front rows.
shot=$(sed -n 's/^arap view: wrote screenshot //p' viewer.out | head -n 1)
convert "$shot" -depth 8 rgb:- | python3 -c '
import sys
data, width = sys.stdin.buffer.read(), 1280
rows = sorted({i // 3 // width for i in range(0, len(data), 3)
               if (i // 3) % width > 330 and data[i] > 200 and data[i + 1] < 70 and data[i + 2] < 70})
bands = 1 + sum(1 for a, b in zip(rows, rows[1:]) if b - a > 1) if rows else 0
print("x-ray screenshot: red markers in %d rows of the image" % bands)
sys.exit(0 if bands >= 3 else "FAIL: the x-ray screenshot does not show the hidden row of markers")'
echo "PASS: clicks select only visible vertices, and markers are selectable where they are drawn."
