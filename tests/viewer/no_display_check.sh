#!/usr/bin/env bash
# `arap view` without a display: one clear sentence on stderr and exit code 4, not a crash or a hang.
# Usage: no_display_check.sh ARAP_EXECUTABLE MESH_DIR
set -uo pipefail
arap=$1
work=$2
mkdir -p "$work"
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >"$work/tetrahedron.off"
message=$(env -u DISPLAY -u WAYLAND_DISPLAY timeout 20 "$arap" view "$work/tetrahedron.off" 2>&1 >/dev/null)
code=$?
echo "exit code $code: $message"
[[ $code -eq 4 ]] || { echo "FAIL: expected exit code 4."; exit 1; }
[[ $message == *"cannot open a window"* ]] || { echo "FAIL: the message does not say the window cannot open."; exit 1; }
echo "PASS"
