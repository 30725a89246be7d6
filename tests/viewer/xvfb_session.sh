# Sourced by the viewer's end-to-end tests: a virtual display, the viewer started on it, and the xdotool steps they
# share. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick or python3 (or, with needs_ocr=1, tesseract) is
# missing.
# Before sourcing, set $arap (the executable), $work (a folder, emptied) and $mesh (linked there as bar.off, which
# first_view.py reads; the viewer saves its scene beside its input, so data/ stays clean).
# After sourcing: the working directory is $work, $DISPLAY is set, python3 finds first_view.py; start_viewer ARGS...
# runs `$arap view ARGS...` with stdout in viewer.out and stderr in viewer.err, sets $viewer_pid and $window;
# everything started is killed on exit.

# With needs_ocr=1 set before sourcing, tesseract is required too (for tests that read the panel back).
for tool in Xvfb xdotool convert python3 ${needs_ocr:+tesseract}; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "SKIP: $tool is not installed, so the viewer cannot be driven under a virtual display."
    exit 77
  fi
done

export PYTHONPATH XDG_CONFIG_HOME
PYTHONPATH=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)  # first_view.py
rm -rf "$work"
mkdir -p "$work"
cd "$work"
XDG_CONFIG_HOME="$work/config"  # The viewer's list of recent meshes goes there, not into the user's home.
ln -s "$mesh" bar.off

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

# start_viewer ARGS...: launches the viewer and waits for its window (the first frame may not be drawn yet).
start_viewer() {
  # ARAP_VIEWER_PRELOAD: libraries preloaded into the viewer alone (.ci/sanitize.sh keeps Mesa's driver loaded).
  LD_PRELOAD="${ARAP_VIEWER_PRELOAD:-}" "$arap" view "$@" >viewer.out 2>viewer.err &
  viewer_pid=$!
  window=$(timeout 60 xdotool search --sync --onlyvisible --name "arap view" | head -n 1) || true
  [[ -n $window ]] || { echo "FAIL: the viewer opened no window."; cat viewer.out viewer.err; exit 1; }
}

# focus_viewer: gives the window the keyboard. Under load the window can be found before it is mapped, and
# focusing it then fails with BadMatch: retry.
focus_viewer() {
  for attempt in $(seq 20); do
    if xdotool windowfocus --sync "$window" 2>/dev/null; then return 0; fi
    sleep 0.25
  done
  echo "FAIL: could not focus the viewer window."
  exit 1
}

click() { xdotool mousemove --window "$window" "$1" "$2"; sleep 0.1; xdotool click 1; sleep 0.15; }
away() { xdotool mousemove --window "$window" 700 780; }  # Off the mesh: no brush circle in a screenshot.

# wait_for PATTERN COUNT [SECONDS]: waits until viewer.out has COUNT lines matching PATTERN (default 10 s).
wait_for() {
  local tenths=$(( ${3:-10} * 10 ))
  for _ in $(seq "$tenths"); do
    (( $(grep -c "$1" viewer.out 2>/dev/null || true) >= $2 )) && return 0
    sleep 0.1
  done
  echo "FAIL: the viewer did not print \"$1\" $2 times."; cat viewer.out viewer.err; exit 1
}

# wait_idle [SECONDS]: waits (up to SECONDS, default 30) until the viewer's --stats last reported the solver idle,
# three polls in a row, so that the shape on screen, which is what Ctrl+S saves, has caught up with every input.
wait_idle() {
  local quiet=0
  for _ in $(seq $(( ${1:-30} * 5 ))); do
    if [[ $(grep "stats: solver" viewer.out | tail -n 1) == *"solver idle" ]]; then
      (( ++quiet >= 3 )) && return 0
    else
      quiet=0
    fi
    sleep 0.2
  done
  echo "FAIL: the solver did not go idle."; cat viewer.out viewer.err; exit 1
}

# alive WHAT: fails unless the viewer is still running (after WHAT).
# wait_quiet: waits (up to 30 s) until the viewer's --stats has printed no rates line for 2 s: --stats prints one a
# second while the solver works, so its work on every input read so far is done (a stronger wait than wait_idle when
# a burst of input may still be queued on a loaded machine).
wait_quiet() {
  local lines quiet=0 last=-1
  for _ in $(seq 60); do
    lines=$(grep -c "iterations/s on the solver thread" viewer.out || true)
    if [[ $lines == "$last" ]]; then
      (( ++quiet >= 4 )) && return 0
    else
      quiet=0
      last=$lines
    fi
    sleep 0.5
  done
  echo "FAIL: the solver did not stop working."; cat viewer.out viewer.err; exit 1
}

alive() {
  kill -0 "$viewer_pid" 2>/dev/null && return 0
  local status=0
  wait "$viewer_pid" || status=$?
  echo "FAIL: the viewer exited (status $status) after $1."; cat viewer.out viewer.err; exit 1
}

# press_and_move X0 Y0 X1 Y1 ...: presses the left button at the first point and moves through the others; the
# caller releases it (xdotool mouseup 1), after a screenshot mid-drag if it wants one.
press_and_move() {
  xdotool mousemove --window "$window" "$1" "$2"; sleep 0.2
  xdotool mousedown 1; sleep 0.1
  shift 2
  while (( $# >= 2 )); do xdotool mousemove --window "$window" "$1" "$2"; sleep 0.05; shift 2; done
}

# ring_sweep CX CY RADIUS FROM TO: the window points every 10 degrees from FROM to TO (counter-clockwise on screen)
# on the circle of RADIUS pixels about (CX, CY), as "x y x y ...": a drag along a gizmo's ring.
ring_sweep() {
  python3 -c "
import math
print(' '.join('%d %d' % (round($1 + $3 * math.cos(math.radians(a))), round($2 - $3 * math.sin(math.radians(a))))
               for a in range($4, $5 + 1, 10)))"
}

# box_select X0 Y0 X1 Y1: Shift + left-drag from one corner to the other (selects in pin or grab mode).
box_select() {
  xdotool mousemove --window "$window" "$1" "$2"
  xdotool keydown shift; sleep 0.1
  xdotool mousedown 1; sleep 0.1
  xdotool mousemove --window "$window" "$(( ($1 + $3) / 2 ))" "$(( ($2 + $4) / 2 ))"; sleep 0.1
  xdotool mousemove --window "$window" "$3" "$4"; sleep 0.1
  xdotool mouseup 1; sleep 0.1
  xdotool keyup shift
}

# panel_row PNG WORD1 WORD2: the window y of the side panel's line where WORD1 is followed by WORD2 (read with
# tesseract from the screenshot PNG, the panel three times larger), or -1. Needs tesseract.
panel_row() {
  convert "$1" -crop 320x800+0+0 +repage -scale 300% -colorspace gray -negate panel_ocr.png
  tesseract panel_ocr.png panel_ocr tsv >/dev/null 2>&1
  python3 - "$2" "$3" <<'EOF'
import csv, sys
first, second = sys.argv[1].lower(), sys.argv[2].lower()
rows = list(csv.DictReader(open("panel_ocr.tsv"), delimiter="\t", quoting=csv.QUOTE_NONE))
words = [r for r in rows if r.get("text", "").strip()]
for a, b in zip(words, words[1:]):
    if a["text"].lower() == first and b["text"].lower().startswith(second) and a["line_num"] == b["line_num"]:
        print((int(a["top"]) + int(a["height"]) // 2) // 3)
        break
else:
    print(-1)
EOF
}

# pin_bottom_grab_top: in the viewer on bar.off, as first shown, pins the bottom rows with a box (pin mode, 1) and
# grabs the top with a wider brush at three points (grab mode, 2), then moves the pointer off the mesh.
pin_bottom_grab_top() {
  python3 - <<'EOF'
from first_view import *
write_pixels("bottom_box", [pixel(at(-0.2, -0.03, 1.0)), pixel(at(1.2, 0.07, 1.0))])
write_pixels("top_points", [pixel(at(fx, 0.993, 1.0)) for fx in (0.17, 0.5, 0.83)])
EOF
  local corners points
  read -r -a corners <bottom_box.txt
  read -r -a points <top_points.txt
  xdotool key 1
  box_select "${corners[@]}"
  xdotool key 2 bracketright bracketright
  for i in 0 2 4; do click "${points[i]}" "${points[i+1]}"; done
  away
}
