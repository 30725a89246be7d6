#!/usr/bin/env bash
# Typing into a text field loses nothing however slow the frames are (issue 12, defect 4). On a large bar whose
# scene keeps the solver busy, frames take far longer than the gap between keystrokes; the test clicks the panel's
# "mesh file" field (found with OCR), selects all, types a name with a typo, deletes it with BackSpace, goes on
# typing and presses Enter: the mesh must be saved under exactly that name.
# Usage: view_typing_e2e.sh ARAP_EXECUTABLE ARAP_MAKE_DEMO_MESHES WORK_DIR. Exits 77 (CTest: skipped) when Xvfb,
# xdotool, ImageMagick, python3 or tesseract is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
make_meshes=$(realpath "$2")
work=$(realpath -m "$3")
mesh=$(realpath "$here/../../data/bar.off")
needs_ocr=1
source "$here/xvfb_session.sh"

"$make_meshes" --bar 80 big >/dev/null
start_viewer big/bar_80.off --scene big/bar_80.json --stats
focus_viewer
wait_for "solver iterating" 1 60
xdotool key p
wait_for "wrote screenshot" 1
shot=$(sed -n 's/^arap view: wrote screenshot //p' viewer.out | head -n 1)
# The field is left of its label "mesh file", found with OCR.
field_x=100
field_y=$(panel_row "$shot" mesh file)
(( field_y > 0 )) || { echo "FAIL: OCR found no \"mesh file\" field in the panel."; exit 1; }
echo "the mesh file field is at ($field_x, $field_y)"

name="typed_$(date +%N | cut -c1-4)_name.off"
click "$field_x" "$field_y"
xdotool key ctrl+a
xdotool type --delay 15 "typed_WRONG"
for _ in 1 2 3 4 5; do xdotool key --delay 15 BackSpace; done
xdotool type --delay 15 "${name#typed_}"
xdotool key Return
for _ in $(seq 300); do grep -q "saved the deformed mesh" viewer.out && break; sleep 0.1; done
grep "stats:" viewer.out | tail -n 3
saved=$(sed -n 's/^arap view: saved the deformed mesh to //p' viewer.out | head -n 1)
echo "typed $name; the viewer saved to: ${saved:-nothing}"
[[ -n $saved ]] || { echo "FAIL: Enter in the field did not save (a keystroke was lost)."; cat viewer.err; exit 1; }
[[ $(basename "$saved") == "$name" && -s $name ]] ||
  { echo "FAIL: the name typed was $name, the file saved is $saved (keystrokes were lost or reordered)."; ls; exit 1; }
echo "PASS: every keystroke reached the field while the frames were slow."
