#!/usr/bin/env bash
# Makes the pictures of Spot in docs/images from the viewer itself: `arap view` under Xvfb on data/spot_textured.obj
# with the quick-start scene, its motion scaled to 0, 1/4, 1/2, 3/4 and all of it (one session each, the same
# camera: the viewer frames the rest mesh, then the view is orbited to a three-quarter front view), a `P`
# screenshot of each, cropped to the mesh. Writes spot_before_after.png (the first and the last) and spot_turn.gif
# (there and back). Needs what the viewer's end-to-end tests need (Xvfb, xdotool, ImageMagick, python3).
#
#   docs/images/make_spot_images.sh [ARAP] [SCENE]     (defaults build/src/app/arap, data/spot.json)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
arap=$(realpath "${1:-$root/build/src/app/arap}")
scene=$(realpath "${2:-$root/data/spot.json}")
out="$root/docs/images"
work=$(mktemp -d)
mesh="$root/data/bar.off"  # xvfb_session.sh links a mesh as bar.off in $work; the viewer here opens Spot.
source "$root/tests/viewer/xvfb_session.sh"

fractions=(0 0.25 0.5 0.75 1)
for k in "${!fractions[@]}"; do
  # The scene with its first handle's motion scaled, beside the original so that its relative paths still hold.
  frame_scene="$(dirname "$scene")/.spot_frame_$k.json"
  python3 - "$scene" "${fractions[k]}" "$frame_scene" <<'EOF'
import json, sys
scene = json.load(open(sys.argv[1]))
t = float(sys.argv[2])
handle = scene["handles"][0]
if "rotate" in handle:
    handle["rotate"]["degrees"] *= t
if "translate" in handle:
    handle["translate"] = [t * x for x in handle["translate"]]
json.dump(scene, open(sys.argv[3], "w"))
EOF
  start_viewer "$root/data/spot_textured.obj" --stats --scene "$frame_scene"
  focus_viewer
  sleep 2
  # A right-drag of 300 pixels orbits about 135 degrees: from behind Spot to a three-quarter view of its face.
  xdotool mousemove --window "$window" 800 400 mousedown 3
  for i in $(seq 10); do xdotool mousemove --window "$window" $((800 + 30 * i)) $((400 + 4 * i)); sleep 0.05; done
  xdotool mouseup 3
  away
  wait_quiet
  xdotool key p
  for _ in $(seq 50); do [[ -e arap_screenshot_001.png ]] && break; sleep 0.1; done
  sleep 0.3
  rm -f "$frame_scene"
  [[ -e arap_screenshot_001.png ]] || { echo "The viewer wrote no screenshot."; cat viewer.err; exit 1; }
  convert arap_screenshot_001.png -crop 640x560+480+120 +repage -resize 70% "frame_$k.png"
  rm arap_screenshot_001.png
  kill "$viewer_pid"; wait "$viewer_pid" 2>/dev/null || true
  viewer_pid=""
done
convert frame_0.png frame_4.png +append "$out/spot_before_after.png"
convert -delay 60 frame_0.png -delay 25 frame_1.png frame_2.png frame_3.png -delay 120 frame_4.png \
  -delay 25 frame_3.png frame_2.png frame_1.png -loop 0 -layers Optimize "$out/spot_turn.gif"
ls -l "$out/spot_before_after.png" "$out/spot_turn.gif"
rm -rf "$work"
