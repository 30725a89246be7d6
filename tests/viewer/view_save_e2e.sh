#!/usr/bin/env bash
# Ctrl+S without -o saves NAME_deformed in the input's own format, beside it, and the file is the input file with
# the vertices moved: here a textured OBJ of quads with groups and materials, which must not come back as an .off.
# Usage: view_save_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick or
# python3 is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../data/meshes/round_trip/textured_quads.obj")
source "$here/xvfb_session.sh"

cp "$mesh" cube.obj
cp "$(dirname "$mesh")/textured_quads.mtl" .
start_viewer cube.obj
focus_viewer
sleep 1
xdotool key ctrl+s
wait_for "saved the deformed mesh" 1
[[ -e cube_deformed.obj ]] || { echo "FAIL: Ctrl+S did not write cube_deformed.obj beside the input."; ls; exit 1; }
[[ ! -e cube_deformed.off ]] || { echo "FAIL: Ctrl+S wrote an .off for an .obj input."; exit 1; }
# Statement for statement the same file, comments aside (nothing moved: no constraints).
strip() { sed 's/#.*//; s/[[:space:]]*$//; /^$/d' "$1"; }
if ! diff <(strip cube.obj) <(strip cube_deformed.obj); then
  echo "FAIL: cube_deformed.obj is not the input file with its vertices moved."
  exit 1
fi
echo "PASS"
