#!/usr/bin/env bash
# Opening another mesh from the viewer: a file dropped on the window (XDND, as a file manager drops), the panel's
# path field, its file browser, and the recent meshes, each judged by the window's title and what is saved:
# 1. an edit on bar.off, then sphere.off dropped: the unsaved-changes question (Esc keeps bar.off); dropped again
#    and D: sphere.off is shown;
# 2. a path that does not exist typed into "Open a mesh": an error, sphere.off stays;
# 3. grid.off typed there: opened at once (nothing unsaved), and Ctrl+S saves grid_deformed.off;
# 4. the browser, opened on the work folder, lists bar.off; a click on it opens it;
# 5. the recent meshes, kept in $XDG_CONFIG_HOME/arap, list bar, grid and sphere, newest first.
# Usage: view_open_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick,
# python3 or tesseract is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../../data/bar.off")
needs_ocr=1
source "$here/xvfb_session.sh"
cp "$here/../../data/sphere.off" "$here/../../data/grid.off" .

title_is() {  # title_is NAME WHEN: the window's title names NAME (waits up to 20 s).
  for _ in $(seq 200); do
    [[ $(xdotool getwindowname "$window") == "arap view: $1" ]] && return 0
    sleep 0.1
  done
  echo "FAIL: after $2 the window's title is \"$(xdotool getwindowname "$window")\", not arap view: $1."
  cat viewer.out viewer.err
  exit 1
}
shots=0
shoot() {  # shoot: a screenshot; its path in $shot
  xdotool key p
  shots=$((shots + 1))
  wait_for "wrote screenshot" "$shots"
  shot=$(sed -n 's/^arap view: wrote screenshot //p' viewer.out | tail -n 1)
}

start_viewer bar.off --stats
focus_viewer
sleep 0.5
title_is bar.off "the start"
# 1. An edit, then a drop: asked; Esc; dropped again; D.
python3 - <<'EOF'
from first_view import *
write_pixels("top", [pixel(at(0.5, 0.993, 1.0))])
EOF
read -r -a top <top.txt
xdotool key 2
click "${top[0]}" "${top[1]}"
away
xdotool key w
wait_idle
python3 "$here/drop_files.py" "$window" sphere.off
wait_for "unsaved changes: asking whether to save them before opening" 1
title_is bar.off "a drop with unsaved changes"
xdotool key Escape
sleep 0.5
title_is bar.off "Cancel"
python3 "$here/drop_files.py" "$window" notes.txt sphere.off
wait_for "unsaved changes: asking whether to save them before opening" 2
xdotool key d
title_is sphere.off "a drop answered with Discard"

# 2. and 3. The panel's path field: open its section (found with OCR), type a path, Enter.
shoot
header=$(panel_row "$shot" open a)
(( header > 0 )) || { echo "FAIL: OCR found no \"Open a mesh\" section in the panel."; exit 1; }
click 60 "$header"
away
sleep 0.5
shoot
row=$(panel_row "$shot" open browse)
(( row > 0 )) || { echo "FAIL: OCR found no open/browse row in the \"Open a mesh\" section."; exit 1; }
click 80 "$row"
xdotool type --delay 10 "no_such_mesh.off"
xdotool key Return
for _ in $(seq 50); do grep -q "Did not open it" viewer.err && break; sleep 0.1; done
grep -q "Did not open it" viewer.err || { echo "FAIL: opening a missing file said nothing."; cat viewer.err; exit 1; }
title_is sphere.off "a path that does not exist"
shoot  # The error shows at the top of the panel and moves the rows down: find the field again.
row=$(panel_row "$shot" open browse)
click 80 "$row"
xdotool key ctrl+a
xdotool type --delay 10 "grid.off"
xdotool key Return
title_is grid.off "grid.off typed in the panel"
xdotool key ctrl+s
wait_for "saved the deformed mesh to .*grid_deformed.off" 1

# 4. The browser: "browse" is right of "open" (the rows moved back up with the error gone); the entry bar.off is
# found from the entries OCR reads below it.
shoot
row=$(panel_row "$shot" open browse)
words=$(python3 - "$shot" <<'EOF'
import subprocess, sys, csv
subprocess.run(["convert", sys.argv[1], "-crop", "320x800+0+0", "+repage", "-scale", "300%", "-colorspace", "gray",
                "-negate", "b.png"], check=True)
subprocess.run(["tesseract", "b.png", "b", "tsv"], check=True, capture_output=True)
rows = [r for r in csv.DictReader(open("b.tsv"), delimiter="\t", quoting=csv.QUOTE_NONE) if r["text"].strip()]
print(next(((int(r["left"]) + int(r["width"]) // 2) // 3 for r in rows if r["text"].lower() == "browse"), -1))
EOF
)
(( words > 0 )) || { echo "FAIL: OCR found no browse button."; exit 1; }
click "$words" "$row"
away
sleep 1
import -window root browser.png  # The browser is modal: P is not taken while it is open.
entry=$(python3 - browser.png <<'EOF'
import subprocess, sys, csv
# Right of the panel, three times larger.
subprocess.run(["convert", sys.argv[1], "-crop", "950x800+330+0", "+repage", "-scale", "300%", "-colorspace", "gray",
                "-negate", "w.png"], check=True)
subprocess.run(["tesseract", "w.png", "w", "tsv"], check=True, capture_output=True)
rows = [r for r in csv.DictReader(open("w.tsv"), delimiter="\t", quoting=csv.QUOTE_NONE) if r["text"].strip()]
# The entries are in name order: bar.off, grid.off, grid_deformed.off. OCR reads the two grids best; bar.off is
# one line above the first.
grids = sorted((int(r["top"]) + int(r["height"]) // 2, int(r["left"])) for r in rows if r["text"].lower().startswith("grid"))
if len(grids) >= 2:
    line = grids[1][0] - grids[0][0]
    print("%d %d" % (330 + (grids[0][1] + 15) // 3, (grids[0][0] - line) // 3))
else:
    print("-1 -1")
EOF
)
read -r entry_x entry_y <<<"$entry"
(( entry_y > 0 )) || { echo "FAIL: OCR found no grid.off and grid_deformed.off below bar.off in the browser."; exit 1; }
click "$entry_x" "$entry_y"
title_is bar.off "a click on bar.off in the browser"

# 5. The recent meshes.
recent="$XDG_CONFIG_HOME/arap/recent_meshes.txt"
[[ -f $recent ]] || { echo "FAIL: no list of recent meshes at $recent."; exit 1; }
names=$(xargs -n1 basename <"$recent" | tr '\n' ' ')
echo "recent meshes: $names"
[[ $names == "bar.off grid.off sphere.off "* ]] || { echo "FAIL: the recent meshes are $names."; exit 1; }
echo "PASS: meshes open by drop, typed path, browser and recent list, asking first when there are unsaved changes."
