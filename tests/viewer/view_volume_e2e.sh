#!/usr/bin/env bash
# The viewer deforms a volume: data/bar_volume.mesh (MEDIT tetrahedra) with its scene (bottom pinned, top bent) is
# drawn by its boundary surface and solved on its tetrahedra; D moves the top group right; Ctrl+S writes
# bar_volume_deformed.mesh beside it, the input file with only the coordinates changed. A surface extension for a
# volume's output is refused before the window opens.
# Usage: view_volume_e2e.sh ARAP_EXECUTABLE WORK_DIR. Exits 77 (CTest: skipped) when Xvfb, xdotool, ImageMagick or
# python3 is missing.
set -euo pipefail

here=$(dirname "$(realpath "$0")")
arap=$(realpath "$1")
work=$(realpath -m "$2")
mesh=$(realpath "$here/../../data/bar_volume.mesh")
source "$here/xvfb_session.sh"

cp "$mesh" "$(dirname "$mesh")/bar_volume.json" .

status=0
"$arap" view bar_volume.mesh -o wrong.off >refused.out 2>&1 || status=$?
if [[ $status != 2 ]] || ! grep -q "not a volume mesh format" refused.out; then
  echo "FAIL: a volume's output as .off was not refused with exit 2 and a sentence (exit $status):"
  cat refused.out
  exit 1
fi

start_viewer bar_volume.mesh --scene bar_volume.json --stats
focus_viewer
wait_idle
away
xdotool key p
wait_for "wrote screenshot" 1
bent=$(grep "wrote screenshot" viewer.out | tail -n 1 | sed 's/.*wrote screenshot //')
python3 "$here/screenshot_check.py" "$bent" 1280 800

xdotool key 2  # Grab mode, on the scene's handle group (the current one).
for _ in $(seq 6); do xdotool key d; sleep 0.05; done
wait_idle
xdotool key p
wait_for "wrote screenshot" 2
pushed=$(grep "wrote screenshot" viewer.out | tail -n 1 | sed 's/.*wrote screenshot //')
python3 "$here/screenshot_check.py" "$pushed" 1280 800
xdotool key ctrl+s
wait_for "saved the deformed mesh" 1
alive "Ctrl+S"
if grep -q "arap view: .*\(not\|cannot\|could not\)" viewer.err; then
  echo "FAIL: the viewer reported an error:"; cat viewer.err; exit 1
fi
[[ -e bar_volume_deformed.mesh ]] || { echo "FAIL: Ctrl+S did not write bar_volume_deformed.mesh."; ls; exit 1; }

python3 - "$bent" "$pushed" <<'PY'
import json, math, subprocess, sys

def medit(path):
    lines = open(path).read().split("\n")
    start = lines.index("Vertices")
    count = int(lines[start + 1])
    rows = [lines[start + 2 + k].split() for k in range(count)]
    points = [tuple(float(x) for x in row[:3]) for row in rows]
    # Everything but the coordinates: the labels and every other line.
    rest = [row[3:] for row in rows] + lines[:start + 2] + lines[start + 2 + count:]
    return points, rest

rest, rest_text = medit("bar_volume.mesh")
out, out_text = medit("bar_volume_deformed.mesh")
scene = json.load(open("bar_volume.json"))
failures = []
print("saved %d vertices (input %d)" % (len(out), len(rest)))
if len(out) != 525:
    failures.append("the saved file has %d vertices, expected 525" % len(out))
if out_text != rest_text:
    failures.append("the saved file differs from the input in more than the coordinates")
fixed = scene["fixed"]
top = scene["handles"][0]["vertices"]
held = max(math.dist(rest[v], out[v]) for v in fixed)
moved = min(math.dist(rest[v], out[v]) for v in top)
interior = [x + 5 * y + 105 * z for x in (1, 2, 3) for y in range(2, 19) for z in (1, 2, 3)]
inside = max(math.dist(rest[v], out[v]) for v in interior)
print("pinned vertices moved at most %.2e, top vertices at least %.2f, interior vertices up to %.2f" %
      (held, moved, inside))
if held > 1e-9:
    failures.append("the pinned bottom moved by %.3g" % held)
if moved < 30:
    failures.append("the top moved by only %.3f: the bar was not bent" % moved)
if inside < 5:
    failures.append("the interior vertices stayed put (%.3f): the solve was not on the tetrahedra" % inside)
# The scene moves the top by 75 in x; six D steps (1% of the diagonal each) push it further right.
diagonal = math.dist(min(rest), max(rest))
shift = sum(out[v][0] for v in top) / len(top) - sum(rest[v][0] for v in top) / len(top)
print("the top's mean x moved by %.2f" % shift)
if shift < 75:
    failures.append("the top's mean moved only %.2f in x: the scene's bend and D were not applied" % shift)

def pixels(path):
    return subprocess.run(["convert", path, "-depth", "8", "rgb:-"], check=True, capture_output=True).stdout
a, b = pixels(sys.argv[1]), pixels(sys.argv[2])
changed = sum(1 for i in range(0, len(a), 3) if (i // 3) % 1280 >= 330 and a[i:i + 3] != b[i:i + 3])
print("%d pixels of the view changed between the screenshots" % changed)
if changed < 500:
    failures.append("D did not change the picture")
for f in failures:
    print("FAIL: " + f)
sys.exit(1 if failures else 0)
PY
echo "PASS: the viewer bends a volume, draws its boundary and saves it as the MEDIT file it was."
