#!/usr/bin/env bash
# CI: the test suite (but for three slow settling tests, see below) built with AddressSanitizer and
# UndefinedBehaviorSanitizer (-DARAP_SANITIZE=ON).
# Usage: .ci/sanitize.sh [BUILD_DIR]   (default build-asan; reused when it exists, so a rerun only rebuilds what changed)
# Exits non-zero when the build or a test fails, or when any process the tests start wrote a sanitizer report, even
# one whose exit status no test looks at (the viewer the end-to-end test kills, an `arap` a CLI test expects to fail).
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath -m "${1:-build-asan}")

# RelWithDebInfo's flags with asserts kept (no -DNDEBUG): -O1 keeps Eigen fast enough and the stacks readable, and
# Eigen's own index checks then run too. -g1 (line tables only) still gives every report's frames their file and
# line, and compiles about a third faster than -g, which matters: the build is most of this stage. The benchmark is no test, so it is not built; nor is the Python module,
# which an uninstrumented python3 cannot load with the sanitizers' runtime.
cmake -S . -B "$build" -G Ninja -DARAP_SANITIZE=ON -DARAP_BUILD_BENCH=OFF -DARAP_BUILD_PYTHON=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"

# Every AddressSanitizer and LeakSanitizer report goes to $reports/report.<pid> (not to stderr, where a test that
# captures stderr would hide it), is printed below, and fails the run. GCC's UBSan ignores log_path when it runs with
# ASan: its reports go to stderr, and -fno-sanitize-recover ends the process. exitcode=86 so a report is never taken
# for one of arap's own exit codes (1 usage, 2 bad input, 3 numerical, 4 no display). Exported before the build too:
# gtest_discover_tests runs the test executables while building.
reports="$build/sanitizer-reports"
rm -rf "$reports"
mkdir -p "$reports"
export ASAN_OPTIONS="log_path=$reports/report:exitcode=86:halt_on_error=1:abort_on_error=0:detect_leaks=1:\
detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:detect_odr_violation=2:\
strict_string_checks=1:print_summary=1"
export UBSAN_OPTIONS="log_path=$reports/report:exitcode=86:halt_on_error=1:print_stacktrace=1:report_error_type=1"

# A viewer that exits normally is leak-checked too, but Mesa unloads its driver (dlclose) when the display closes,
# and the driver's own allocations, reachable from its globals until then, would be reported as leaked, with
# frames that no longer resolve. Preloading the driver (after the ASan runtime, which must come first) keeps it
# mapped, so only leaks of ours are reported. xvfb_session.sh applies this to the viewer's process alone.
driver=$(find /usr/lib -name swrast_dri.so -print -quit 2>/dev/null || true)
if [[ -n $driver ]]; then
  export ARAP_VIEWER_PRELOAD="$(gcc -print-file-name=libasan.so) $driver"
fi

# Three tests are left out: they settle hard cases of the shared meshes with the plain iteration too, thousands of
# iterations each, which under the sanitizers takes ten minutes of the stage; the same solver code runs here on the
# demo scenes and the survey's cases, and those three run uninstrumented in the README's test command.
slow='^SettlingOnSharedMeshes[.](TheAccelerationSettlesTheHardCasesInATenthOfThePlainIterations|AConvergedResultIsWithinTwiceItsToleranceOfTheSettledShape|TheSmoothedRotationsSettleWhereThePlainIterationSettles)$'
status=0
cmake --build "$build" -j2 || status=$?
if ((status == 0)); then
  ctest --test-dir "$build" --output-on-failure -j2 -E "$slow" || status=$?
fi

shopt -s nullglob
found=("$reports"/report.*)
if ((${#found[@]} > 0)); then
  for report in "${found[@]}"; do
    echo "=== sanitizer report $report ==="
    cat "$report"
  done
  echo "FAIL: ${#found[@]} sanitizer report(s) above." >&2
  ((status != 0)) || status=1
fi
echo "sanitizer stage: ${SECONDS} s (configure, build, tests)."
if ((status == 0)); then
  echo "PASS: the test suite (but for the three left out above) under AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer."
fi
exit "$status"
