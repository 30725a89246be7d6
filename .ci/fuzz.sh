#!/usr/bin/env bash
# Fuzzes every file reader (tests/fuzz) for a bounded time with libFuzzer + ASan + UBSan, built with Debian's clang.
# Exits non-zero on any finding (crash, sanitizer report, exception other than InputError/OutputError, time-out,
# huge allocation, leak) and prints the reproducer's path and how to replay it.
#
# Environment: FUZZ_SECONDS (per target; default an equal share of FUZZ_TOTAL_SECONDS, 420, at most 60 each: 42 s
# for all ten), FUZZ_BUILD (build folder, default build-fuzz), FUZZ_TARGETS (space-separated subset, default all).
set -euo pipefail
cd "$(dirname "$0")/.."

build=${FUZZ_BUILD:-build-fuzz}
mkdir -p "$build"
build=$(cd "$build" && pwd)
targets=(${FUZZ_TARGETS:-off_fuzzer obj_fuzzer ply_fuzzer stl_fuzzer medit_fuzzer gmsh_fuzzer tetgen_fuzzer scene_fuzzer
                         survey_fuzzer dmat_fuzzer})
share=$((${FUZZ_TOTAL_SECONDS:-420} / ${#targets[@]}))
seconds=${FUZZ_SECONDS:-$((share < 60 ? share : 60))}
start=$(date +%s)

# Debian 12's clang is 14; libFuzzer's runtime is in libclang-rt-14-dev. The readers need Eigen, OpenMesh and
# nlohmann-json headers (what .ci/install-deps.sh installs for the main build).
packages=(clang libclang-rt-14-dev cmake ninja-build libeigen3-dev libopenmesh-dev nlohmann-json3-dev)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]} > 0)); then
  sudo=""
  [[ $(id -u) -ne 0 ]] && sudo="sudo"
  echo "fuzz: installing ${missing[*]}" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >&2
fi

CXX=clang++ cmake -S tests/fuzz -B "$build" -G Ninja >/dev/null
cmake --build "$build" -j2

failed=()
for target in "${targets[@]}"; do
  run="$build/run/$target"
  rm -rf "$run"
  mkdir -p "$run/corpus"
  # A copy of the seeds plus every earlier finding, so that the repository's corpus is never modified and every
  # fixed crash is replayed first.
  cp tests/fuzz/corpus/"$target"/* "$run/corpus/"
  if [[ -d tests/fuzz/regressions/$target ]]; then cp tests/fuzz/regressions/"$target"/* "$run/corpus/"; fi
  dict=()
  if [[ -f tests/fuzz/dict/$target.dict ]]; then dict=(-dict="$(pwd)/tests/fuzz/dict/$target.dict"); fi
  echo "fuzz: $target for ${seconds}s" >&2
  status=0
  (cd "$run" && TMPDIR="$PWD" "$build/$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
                 "${dict[@]}" -print_final_stats=1 -artifact_prefix="$PWD/" corpus >log.txt 2>&1) || status=$?
  grep -E '^(Done|stat::number_of_executed_units|stat::peak_rss_mb)' "$run/log.txt" >&2 || true
  if ((status != 0)); then
    failed+=("$target")
    echo "fuzz: FINDING in $target (exit $status); last lines of $run/log.txt:" >&2
    tail -n 40 "$run/log.txt" >&2
    for reproducer in "$run"/crash-* "$run"/timeout-* "$run"/oom-* "$run"/leak-* "$run"/slow-unit-*; do
      [[ -e $reproducer ]] || continue
      echo "fuzz: reproducer: $(realpath "$reproducer")  (replay: $build/$target $reproducer)" >&2
    done
  fi
done

echo "fuzz: ${#targets[@]} targets in $(($(date +%s) - start))s" >&2
if ((${#failed[@]} > 0)); then
  echo "fuzz: findings in: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: no findings." >&2
