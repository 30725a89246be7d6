#!/usr/bin/env bash
# The README's quick start runs as written, on the committed tree: the first ```sh block under "## Quick start" is
# taken from README.md, the source tree is cloned (git clone: what is committed, nothing else), this build is linked
# as `build` inside the clone, and the block runs there with bash. It must exit 0 and write the file its `-o` names,
# and that file must differ from the mesh it deformed.
# Usage: quick_start_check.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
source_dir=$(realpath "$1")
build_dir=$(realpath "$2")
work=$(realpath -m "$3")

command -v git > /dev/null || { echo "FAIL: git is not installed; the quick start is run in a clone."; exit 1; }
rm -rf "$work"
mkdir -p "$work"
git clone --quiet "$source_dir" "$work/clone"
ln -s "$build_dir" "$work/clone/build"

# The block: from the first ```sh line after the "## Quick start" heading to the closing ```, in the clone's README.
awk '/^## /{section = ($0 == "## Quick start")} section && /^```sh$/ && !done {inside = 1; next}
     inside && /^```$/ {inside = 0; done = 1; next} inside {print}' "$work/clone/README.md" > "$work/quick_start.sh"
[[ -s $work/quick_start.sh ]] || { echo "FAIL: README.md has no \`\`\`sh block under \"## Quick start\"."; exit 1; }
echo "The quick start's block:"
sed 's/^/    /' "$work/quick_start.sh"

input=$(grep -oE 'arap deform [^ ]+' "$work/quick_start.sh" | head -n 1 | cut -d' ' -f3)
output=$(grep -oE -- '(-o|--output) [^ ]+' "$work/quick_start.sh" | head -n 1 | cut -d' ' -f2)
[[ -n $input && -n $output ]] ||
  { echo "FAIL: the block has no \`arap deform INPUT ... -o OUTPUT\` command to check."; exit 1; }

status=0
(cd "$work/clone" && bash -e -o pipefail "$work/quick_start.sh") > "$work/quick_start.out" 2>&1 || status=$?
cat "$work/quick_start.out"
[[ $status == 0 ]] || { echo "FAIL: the quick start exited with status $status."; exit 1; }
[[ -s $work/clone/$output ]] || { echo "FAIL: the quick start did not write $output."; exit 1; }
if cmp -s "$work/clone/$input" "$work/clone/$output"; then
  echo "FAIL: $output is the same as $input: nothing moved."
  exit 1
fi
echo "PASS: the quick start wrote $output, which differs from $input."
