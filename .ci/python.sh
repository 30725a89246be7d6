#!/usr/bin/env bash
# `pip install .` into a fresh virtual environment (scikit-build-core builds the module from this checkout), then the
# Python tests against the installed module, with libigl 2.6.3 from the package index so that the comparison with
# libigl's own ARAP runs too, and with trimesh, pillow and pymeshlab (MeshLab, headless) so that the client tests
# open what the CLI writes as those programs do. ARAP_EXECUTABLE (default build/src/app/arap) is the CLI the results
# are compared with. Exits non-zero on any failure.
#
#   .ci/python.sh [VENV_FOLDER]      (default build-python)
set -euo pipefail
cd "$(dirname "$0")/.."
venv=${1:-build-python}
bash .ci/install-deps.sh
rm -rf "$venv"
python3=/usr/bin/python3
[[ -x $python3 ]] || python3=python3
"$python3" -m venv "$venv"
"$venv/bin/pip" install --quiet --upgrade pip
"$venv/bin/pip" install --quiet . pytest libigl==2.6.3 trimesh==5.2.5 pillow==13.0.0 pymeshlab==2025.7.post1
root=$(pwd)
executable=$(realpath "${ARAP_EXECUTABLE:-build/src/app/arap}")
[[ -x $executable ]] || { echo "python: $executable does not exist; build the CLI first" >&2; exit 1; }
# From inside the environment's folder, so that the installed module is the one imported, not the checkout's.
cd "$venv"
ARAP_EXECUTABLE="$executable" ARAP_DATA_DIR="$root/data" bin/python -m pytest -q -p no:cacheprovider "$root/tests/python"
