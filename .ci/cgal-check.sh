#!/usr/bin/env bash
# The checks against CGAL (libcgal-dev): builds the CGAL peers of the benchmark (Release, in the given folder) and
# runs the tests that need them, e.g. the smoothed-rotations energy against CGAL's SRE_ARAP iterate for iterate.
# They skip, saying so, without ../shared. Exits non-zero on any failure.
#
#   .ci/cgal-check.sh [BUILD_FOLDER]      (default build-cgal)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-cgal}
bash .ci/install-deps.sh libcgal-dev
mkdir -p "$build"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DARAP_BUILD_CGAL_PEER=ON -DARAP_BUILD_TESTS=ON -DARAP_BUILD_VIEWER=OFF \
  -DARAP_BUILD_PYTHON=OFF > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j2 --target arap_cgal_sre_check
ctest --test-dir "$build" --output-on-failure -R '^SmoothedRotationsMatchCgalSreArap_' --no-tests=error
