#!/usr/bin/env bash
# Closing with unsaved changes asks Save / Discard / Cancel (issue 12, defect 3), on data/bar.off with -o out.off:
# 1. an edit, then the window's close button: the viewer stays, shows the question (screenshot) and writes nothing;
#    Esc (Cancel) keeps everything: the session goes on and a later Ctrl+S saves the edits;
# 2. an edit after that save, close, D (Discard): the viewer exits 0 and the file is the one saved before;
# 3. a new session, an edit, Ctrl+Q, Enter (Save): exits 0 having saved the edit;
# 4. a session without edits closes at once.
# Usage: view_close_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick or
# python3 is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../../data/bar.off")
source "$here/xvfb_session.sh"

python3 - <<'EOF'
from first_view import *
write_pixels("top", [pixel(at(0.5, 0.993, 1.0))])
EOF
read -r -a top <top.txt

# ended SECONDS: waits for the viewer to end; fails unless it exited 0 within SECONDS.
ended() {
  for _ in $(seq $(( $1 * 10 ))); do kill -0 "$viewer_pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$viewer_pid" 2>/dev/null && { echo "FAIL: the viewer did not end within $1 s."; cat viewer.out viewer.err; exit 1; }
  local status=0
  wait "$viewer_pid" || status=$?
  viewer_pid=""
  [[ $status -eq 0 ]] || { echo "FAIL: the viewer exited with status $status."; cat viewer.out viewer.err; exit 1; }
}
# grab_and_lift: grabs the top vertex (nothing pinned) and lifts it by one step: the bar moves.
grab_and_lift() {
  xdotool key 2
  click "${top[0]}" "${top[1]}"
  away
  xdotool key w
  wait_idle
}

# 1. Close with an unsaved edit; then Esc.
start_viewer bar.off -o out.off --stats
focus_viewer
sleep 0.5
grab_and_lift
python3 "$here/close_window.py" "$window"
wait_for "unsaved changes: asking" 1
sleep 0.5
alive "the close button with unsaved changes"
import -window root asked.png
[[ ! -e out.off ]] || { echo "FAIL: closing wrote out.off before an answer."; exit 1; }
xdotool key Escape
sleep 0.5
alive "Cancel"
xdotool key w
wait_idle
xdotool key ctrl+s
wait_for "saved the deformed mesh" 1
cp out.off saved.off

# 2. Another edit, close, Discard.
xdotool key w
wait_idle
python3 "$here/close_window.py" "$window"
wait_for "unsaved changes: asking" 2
alive "the second close"
xdotool key d
ended 10
cmp -s out.off saved.off || { echo "FAIL: Discard changed out.off."; exit 1; }

# 3. A new session: an edit, Ctrl+Q, Enter saves and exits.
rm out.off
start_viewer bar.off -o out.off --stats
focus_viewer
sleep 0.5
grab_and_lift
xdotool key ctrl+q
wait_for "unsaved changes: asking" 1
alive "Ctrl+Q with unsaved changes"
xdotool key Return
ended 10
[[ -s out.off ]] || { echo "FAIL: Save in the close question wrote no out.off."; exit 1; }

# 4. No edits: the close button ends the viewer at once.
start_viewer bar.off -o fresh.off
focus_viewer
sleep 0.5
python3 "$here/close_window.py" "$window"
ended 5
[[ ! -e fresh.off ]] || { echo "FAIL: closing a session without edits wrote a file."; exit 1; }

python3 - <<'EOF'
import sys
from first_view import *
saved, _ = read_off("saved.off")
final, _ = read_off("out.off")
failures = []
lift = max(p[1] - q[1] for p, q in zip(saved, rest))
print("after Cancel, Ctrl+S saved the bar lifted by %.3f (two steps: %.3f)" % (lift, 2 * step))
if abs(lift - 2 * step) > 0.1 * step:  # Nothing pinned: the bar follows rigidly, to the tolerance.
    failures.append("the mesh saved after Cancel is lifted by %.4f, not the two steps taken" % lift)
lift = max(p[1] - q[1] for p, q in zip(final, rest))
if abs(lift - step) > 0.1 * step:
    failures.append("Save in the close question wrote a bar lifted by %.4f, not the one step taken" % lift)
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
EOF
echo "PASS: closing with unsaved changes asks, and Save, Discard and Cancel do what they say."
