#!/usr/bin/env bash
# `arap view` draws what the file holds: a cube of quads whose material has a checker texture (written here, magenta
# and green) is drawn with the texture, and Spot with its texture (../shared/data/meshes, skipped when absent) shows
# its black and white patches, not the plain bluish material. Screenshots with P, checked by texture_check.py.
# Usage: view_texture_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick or
# python3 is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../data/meshes/round_trip/textured_quads.obj")
source "$here/xvfb_session.sh"

# The cube with a material of its own: white diffuse, a checker of 4 x 4 squares of 16 texels, magenta and green.
sed 's/^mtllib .*/mtllib checker.mtl/; s/^usemtl .*/usemtl checker/' "$mesh" > cube.obj
printf 'newmtl checker\nKd 1 1 1\nmap_Kd checker.png\n' > checker.mtl
python3 - <<'PY'
import struct, zlib
size, rows = 64, b""
for y in range(size):
    rows += b"\0" + b"".join(bytes((255, 0, 255) if (x // 16 + y // 16) % 2 else (0, 255, 0)) for x in range(size))
chunk = lambda kind, data: struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", size, size, 8, 2, 0, 0, 0))
png += chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")
open("checker.png", "wb").write(png)
PY

# screenshot_of MESH NAME: opens MESH, turns the view a little (so that three faces show), writes NAME.png.
screenshot_of() {
  start_viewer "$1"
  focus_viewer
  sleep 1
  xdotool mousemove --window "$window" 800 300 mousedown 3 mousemove --window "$window" 850 330 mouseup 3
  away
  sleep 0.5
  xdotool key p
  for _ in $(seq 50); do [[ -e arap_screenshot_001.png ]] && break; sleep 0.1; done
  sleep 0.3
  [[ -e arap_screenshot_001.png ]] || { echo "FAIL: P wrote no screenshot of $1."; cat viewer.err; exit 1; }
  mv arap_screenshot_001.png "$2.png"
  kill "$viewer_pid"; wait "$viewer_pid" 2>/dev/null || true
  viewer_pid=""
}

screenshot_of cube.obj cube
python3 "$here/texture_check.py" cube.png checker
spot="$here/../../../shared/data/meshes/spot_textured.obj"
if [[ -e $spot ]]; then
  screenshot_of "$(realpath "$spot")" spot
  python3 "$here/texture_check.py" spot.png spot
else
  echo "../shared/data/meshes/spot_textured.obj is absent; skipping Spot."
fi
echo "PASS"
