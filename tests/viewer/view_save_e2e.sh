#!/usr/bin/env bash
# Ctrl+S without -o saves NAME_deformed in the input's own format, beside it, and the file is the input file with
# the vertices moved: here a textured OBJ of quads with groups and materials, which must not come back as an .off,
# and which names its own material library, NAME_deformed.mtl, holding the input's materials (the input's untouched).
# Usage: view_save_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick or
# python3 is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../data/meshes/round_trip/textured_quads.obj")
source "$here/xvfb_session.sh"

cp "$mesh" cube.obj
cp "$(dirname "$mesh")/textured_quads.mtl" "$(dirname "$mesh")/checker.png" .
start_viewer cube.obj
focus_viewer
sleep 1
xdotool key ctrl+s
wait_for "saved the deformed mesh" 1
[[ -e cube_deformed.obj ]] || { echo "FAIL: Ctrl+S did not write cube_deformed.obj beside the input."; ls; exit 1; }
[[ ! -e cube_deformed.off ]] || { echo "FAIL: Ctrl+S wrote an .off for an .obj input."; exit 1; }
# Statement for statement the same file, comments aside (nothing moved: no constraints), but for the library it names.
strip() { sed 's/#.*//; s/[[:space:]]*$//; /^$/d' "$1"; }
if ! diff <(strip cube.obj | sed 's/^mtllib .*/mtllib cube_deformed.mtl/') <(strip cube_deformed.obj); then
  echo "FAIL: cube_deformed.obj is not the input file with its vertices moved, naming cube_deformed.mtl."
  exit 1
fi
# Beside the input, every texture already resolves: the library is the input's, byte for byte, which is untouched.
library="$(dirname "$mesh")/textured_quads.mtl"
cmp -s cube_deformed.mtl "$library" || { echo "FAIL: cube_deformed.mtl is not the input's library."; exit 1; }
cmp -s textured_quads.mtl "$library" || { echo "FAIL: the input's library changed."; exit 1; }
echo "PASS"
