#!/usr/bin/env bash
# The panel's messages show the newest one (issue 12, defect 5): twelve W presses with nothing grabbed each say
# "No handle group to move", then R says "Re-solved from the rest pose."; a screenshot's panel, read back with OCR,
# must show that last sentence. Usage: view_messages_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped)
# when Xvfb, xdotool, ImageMagick, python3 or tesseract is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../../data/bar.off")
needs_ocr=1
source "$here/xvfb_session.sh"

start_viewer bar.off
focus_viewer
sleep 0.5
for _ in $(seq 12); do xdotool key w; sleep 0.05; done
xdotool key r
sleep 0.5
xdotool key p
wait_for "wrote screenshot" 1
shot=$(sed -n 's/^arap view: wrote screenshot //p' viewer.out | head -n 1)
# The panel, three times larger and dark on light, reads best.
convert "$shot" -crop 320x800+0+0 +repage -scale 300% -colorspace gray -negate panel.png
tesseract panel.png panel >/dev/null 2>&1
tr -s '[:space:]' ' ' <panel.txt >panel_words.txt
echo "OCR of the panel's last lines:"; tail -n 8 panel.txt
if ! grep -qi "re-solved from" panel_words.txt; then  # OCR reads this pixel font's t as c or k.
  echo "FAIL: the newest message, \"Re-solved from the rest pose.\", is not shown in the panel."
  exit 1
fi
echo "PASS: the panel shows the newest message."
