#!/usr/bin/env bash
# The ARAP benchmark in one command: installs what it needs (.ci/install-deps.sh, plus python3-venv and, with
# --with-cgal, libcgal-dev), builds arap_bench (Release, in build-bench/ beside src/), creates the libigl
# virtualenv (build-bench/venv) if needed, runs every case in processes of its own (ours, then the peers on the same
# mesh, constraints and iteration count, each checked against ours first) and prints the tables. A full run (not
# --quick, not --no-write) also writes them to docs/performance.md, with the date, the machine and the commit, and
# replaces the headline table of README.md between its bench:headline markers (write_results.py).
#
#   src/bench/run.sh [--quick] [--with-cgal] [--peers-at-1m] [--no-viewer] [--no-write] [--iterations K]
#                    [--repeats R] [--threads N]
#
#   --quick        only the 10K and 50K bars (and the time to settle on the small meshes and the 10K bar; no file
#                  reading and writing times, no region of interest); prints the tables and writes no file
#   --no-write     print the tables only: leave docs/performance.md and README.md as they are
#   --with-cgal    also build (≈40 s more) and run the CGAL peer
#   --peers-at-1m  also run the peers on the 1M-vertex bar (minutes each)
#   --no-viewer    skip the viewer path (`arap view` on the 50K bar under Xvfb, its handle dragged: viewer_path.sh)
#   --iterations   iterations per run (default 10); --repeats: rounds per case (default 3), medians reported; the
#                  speed-under-load table takes at least 7 rounds (3 s each), its ratios swing with the host's noise
#   --threads      OMP_NUM_THREADS for our solver (default: unset, OpenMP uses every core); the peers are serial
#
# Results (every raw number, JSON) go to build-bench/bench-results/<case>/{ours,libigl,cgal}.<round>.json.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build="$root/build-bench"
meshes="$root/../shared/data/meshes"
quick=0 with_cgal=0 peers_at_1m=0 viewer=1 write=1 iterations=10 repeats=3 threads=
command="src/bench/run.sh${*:+ $*}"  # As docs/performance.md names the run.
region_cases=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) quick=1 write=0 ;;
    --with-cgal) with_cgal=1 ;;
    --peers-at-1m) peers_at_1m=1 ;;
    --iterations) iterations="$2"; shift ;;
    --repeats) repeats="$2"; shift ;;
    --threads) threads="$2"; shift ;;
    --no-viewer) viewer=0 ;;
    --no-write) write=0 ;;
    -h|--help) sed -n '2,22p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "run.sh: unknown option '$1' (see --help)." >&2; exit 1 ;;
  esac
  shift
done

cores=$(nproc)  # Before OMP_NUM_THREADS is set: GNU nproc honours it.
cgal_flag=OFF
[[ $with_cgal == 1 ]] && cgal_flag=ON
targets=(arap_bench)
[[ $with_cgal == 1 ]] && targets+=(arap_bench_cgal)
[[ $viewer == 1 ]] && targets+=(arap arap_make_demo_meshes)
viewer_flag=OFF
[[ $viewer == 1 ]] && viewer_flag=ON
extra_packages=(python3-venv)
[[ $with_cgal == 1 ]] && extra_packages+=(libcgal-dev)
bash "$root/.ci/install-deps.sh" "${extra_packages[@]}"
echo "== building ${targets[*]} (Release) in $build"
mkdir -p "$build"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DARAP_BUILD_VIEWER=$viewer_flag \
  -DARAP_BUILD_TESTS=OFF -DARAP_BUILD_BENCH=ON -DARAP_BUILD_CGAL_PEER=$cgal_flag > "$build/bench-configure.log" 2>&1 ||
  { cat "$build/bench-configure.log" >&2; exit 2; }
cmake --build "$build" --target "${targets[@]}" -j "$cores" > "$build/bench-build.log" 2>&1 ||
  { tail -40 "$build/bench-build.log" >&2; exit 2; }
if [[ -n $threads ]]; then
  export OMP_NUM_THREADS="$threads"
fi
# OpenBLAS starts its worker threads when it loads, and they spin for about 0.1 s: the solver then asks it for one
# thread, but cannot stop threads already spinning, so a case that starts solving within 0.1 s of its process's start
# (the 10K bar) ran its first iterations up to 15 times slower. Every tool of the benchmark gets one BLAS thread.
export OPENBLAS_NUM_THREADS=1
bench="$build/src/bench/arap_bench"
cgal="$build/src/bench/arap_bench_cgal"

venv="$build/venv"
if ! "$venv/bin/python" -c "import igl, numpy, scipy" > /dev/null 2>&1; then
  echo "== creating the libigl virtualenv in $venv"
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet libigl==2.6.3 numpy scipy
fi

# folder:spec:peers — peers=0 runs ours only.
cases=("bar-10k:bar:22:1" "bar-50k:bar:48:1")
if [[ $quick == 0 ]]; then
  cases+=("bar-200k:bar:96:1" "bar-1m:bar:213:$peers_at_1m")
  # A region of interest: the 1M bar with its top 5 % free, as a region and with its outside fixed (ours only).
  region_cases=("bar-1m-region:bar:213:region:0" "bar-1m-fixed-outside:bar:213:fixed-outside:0")
  cases+=("${region_cases[@]}")
  for mesh in armadillo_43k.obj koala_50k.obj igea_134k.off; do
    if [[ -f "$meshes/$mesh" ]]; then
      cases+=("${mesh%.*}:$meshes/$mesh:1")
    else
      echo "== skipping $mesh: $meshes/$mesh does not exist (the shared meshes folder is not beside the checkout)"
    fi
  done
  # A volume: the bar as a solid of 101,250 tetrahedra, constrained as the bars are (libigl only: CGAL's
  # Surface_mesh_deformation deforms surfaces).
  cases+=("solid-100k:solid:15:1")
fi

results="$build/bench-results"
mkdir -p "$results"
folders=()
started=$(date +%s)
load_at_start=$(cut -d' ' -f1-3 /proc/loadavg)

# other_work: the percentage of the machine's cores that other processes (and the hypervisor's steal) used over one
# second while the benchmark waited; the load average counts the benchmark's own runs, this does not.
other_work() {
  local a b
  read -r -a a < <(grep '^cpu ' /proc/stat)
  sleep 1
  read -r -a b < <(grep '^cpu ' /proc/stat)
  local busy=0 total=0 k
  for k in 1 2 3 4 5 6 7 8; do
    local d=$((b[k] - a[k]))
    total=$((total + d))
    [[ $k == 4 || $k == 5 ]] || busy=$((busy + d))  # idle and iowait are not work
  done
  echo $((total > 0 ? 100 * busy / total : 0))
}
# steal_ticks: the machine's steal and total ticks since boot ("steal total"), from /proc/stat. Steal is the time the
# host ran something else while this VM's cores wanted to run; it shows only while they are busy, so it is counted
# over the benchmark's own runs (other_work, sampled while they wait, sees little of it).
steal_ticks() {
  local -a c
  read -r -a c < <(grep '^cpu ' /proc/stat)
  echo "${c[8]} $((c[1] + c[2] + c[3] + c[4] + c[5] + c[6] + c[7] + c[8]))"
}
steal_percent() {  # steal_percent "STEAL TOTAL" (from steal_ticks, before): the steal since then, in % of the ticks.
  local -a a b
  read -r -a a <<< "$1"
  read -r -a b < <(steal_ticks)
  local total=$((b[1] - a[1]))
  echo $((total > 0 ? 100 * (b[0] - a[0]) / total : 0))
}
busiest=0
busiest_case=
note_other_work() {  # note_other_work CASE: samples other_work before CASE and keeps the largest.
  local percent
  percent=$(other_work)
  echo "   other work on the machine: ${percent}% of the cores"
  if ((percent > busiest)); then busiest=$percent busiest_case=$1; fi
}

"$bench" bandwidth --json "$results/bandwidth.json" | sed 's/^/== /'
cases_start=$(steal_ticks)
for entry in "${cases[@]}"; do
  folder=${entry%%:*}
  rest=${entry#*:}
  peers=${rest##*:}
  spec=${rest%:*}
  out="$results/$folder"
  mkdir -p "$out"
  rm -f "$out"/{ours,libigl,cgal}.json "$out"/{ours,libigl,cgal}.[0-9]*.json "$out"/factor.*.json
  [[ $folder == *-region || $folder == *-fixed-outside ]] || folders+=("$folder")
  echo "== $folder ($spec), load average $(cut -d' ' -f1-3 /proc/loadavg)"
  note_other_work "$folder"
  if [[ $peers == 1 ]]; then
    "$bench" export "$spec" --dir "$out" --iterations "$iterations" > /dev/null
  fi
  # In rounds, each tool once per round in a process of its own (so that its peak memory is this case's alone), back
  # to back: a change in the machine's load then falls on ours and the peers alike, and make_table.py takes the
  # median of the per-round ratios.
  for ((round = 1; round <= repeats; round++)); do
    "$bench" time "$spec" --iterations "$iterations" --repeats 1 --json "$out/ours.$round.json" ||
      echo "   ours failed on $folder (exit $?)"
    if [[ $peers == 1 ]]; then
      "$venv/bin/python" "$root/src/bench/peers/libigl_arap.py" "$out" --iterations "$iterations" \
        --repeats 1 --json "$out/libigl.$round.json" || echo "   the libigl peer failed on $folder (exit $?)"
      if [[ $with_cgal == 1 && -f $out/mesh.off ]]; then  # Not on a volume (mesh.mesh): CGAL's are surfaces.
        "$cgal" "$out" --iterations "$iterations" --repeats 1 --json "$out/cgal.$round.json" ||
          echo "   the CGAL peer failed on $folder (exit $?)"
      fi
    fi
  done
  # Is our numeric factorization still worth owning? CHOLMOD's own on the same analysis, at its best: as built
  # (an OpenMP team of 4 whatever the cores) and limited to the cores, where libgomp's spinning waits would make
  # it many times slower on a busy core, so it waits passively.
  if [[ $folder == bar-50k || $folder == bar-200k || $folder == bar-1m ]]; then
    "$bench" factor "$spec" --repeats "$repeats" --json "$out/factor.plain.json" | sed 's/^/   /' ||
      echo "   the factorization comparison failed on $folder (exit $?)"
    OMP_THREAD_LIMIT=$cores OMP_WAIT_POLICY=passive "$bench" factor "$spec" --repeats "$repeats" \
      --json "$out/factor.capped.json" | sed 's/^/   /' || echo "   the capped comparison failed on $folder (exit $?)"
  fi
  if [[ $peers == 1 ]]; then
    rm -f "$out"/mesh.{off,mesh} "$out"/ours_*.txt "$out/constraints.txt"  # Large, and rewritten on every run.
  fi
done

cases_steal=$(steal_percent "$cases_start")
# From here on, what goes to stdout is the report: it is also kept in $report, which write_results.py puts into
# docs/performance.md. Progress goes to stderr.
report="$build/bench-report.md"
exec 3>&1 > >(tee "$report")
tee_pid=$!
run_date=$(date -u '+%Y-%m-%d %H:%M UTC')
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?')
# The machine as the results name it: "2-core AMD EPYC (a virtual machine), 23 GB".
machine="$cores-core $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
grep -qw hypervisor /proc/cpuinfo && machine+=" (a virtual machine)"
machine+=", $(free -g | awk '/^Mem:/ {print $2}') GB"
echo
echo "## ARAP benchmark: $run_date, commit $commit"
echo
echo "Machine: $machine RAM;"
echo "our solver ran with OMP_NUM_THREADS=${OMP_NUM_THREADS:-unset (every core)}, libigl and CGAL are single-threaded."
echo "Every figure is the median of $repeats rounds of $iterations iterations each (tolerance 0); in each round every"
echo "tool ran once, back to back, in a process of its own, and a ratio is the median of the rounds' ratios; peak MB is"
echo "the largest peak RSS of a tool's processes. Spokes energy. Ours is timed with cotangent"
echo "weights (libigl's); CGAL's clamped weights cost the same (same sparsity), and its agreement is checked against ours"
if [[ $with_cgal == 1 ]]; then
  echo "run with clamped weights. libigl 2.6.3 (PyPI), CGAL $(dpkg-query -W -f '${Version}' libcgal-dev 2>/dev/null || echo '?')."
else
  echo "run with clamped weights. libigl 2.6.3 (PyPI); CGAL not run (--with-cgal runs it)."
fi
echo "Precompute = weights + ordering + factorization (ours: constructor + setConstraints; libigl: arap_precomputation;"
echo "CGAL: constructor + preprocess). Per iter = total solve time / $iterations. Ratios > 1 mean we are faster; ⚠ marks a"
echo "peer whose result disagrees with ours by more than 1e-4 of the bounding-box diagonal (see the note below the table)."
echo "Load average at the start: $load_at_start; at the end: $(cut -d' ' -f1-3 /proc/loadavg) (the end counts the"
echo "benchmark's own runs). Other work on the machine, sampled for a second before each case: at most $busiest% of the"
echo "cores${busiest_case:+ (before $busiest_case)}. Times in parentheses: the range of the rounds; after a ratio, the range of the rounds' ratios."
echo "Steal time while the cases ran (the host running other work on this VM's cores): $cases_steal% of the cores' time."
if ((busiest > 10)); then
  echo
  echo "⚠ The machine was busy (other work took $busiest% of the cores before $busiest_case): these figures are slower and"
  echo "noisier than a quiet machine's; run again when it is idle."
fi
if ((cases_steal > 5)); then
  echo
  echo "⚠ The host took $cases_steal% of this VM's core time while the cases ran: both cores were not both ours, so"
  echo "two threads gained less than on a quiet host and every figure is slower and noisier; run again later."
fi
echo
python3 "$root/src/bench/make_table.py" "$results" "${folders[@]}" --bandwidth "$results/bandwidth.json"
if [[ ${#region_cases[@]} -gt 0 ]]; then
  "$bench" agree bar:213:region bar:213:fixed-outside --iterations "$iterations" \
    --json "$results/bar-1m-region/agree.json" > /dev/null || echo "   arap_bench agree failed"
  echo
  echo "Region of interest: the 1M-vertex bar with only its top 5 % free to move (the rest holds still), written as a"
  echo "\"region\" and with every outside vertex \"fixed\", against the whole 50K bar (bottom fixed); same iterations,"
  echo "medians of the rounds; a ratio is the median of the rounds' ratios. \"Solved on\" = the vertices the solver"
  echo "works on (the free ones, their neighbours' cells and those cells' corners); load not counted."
  echo
  python3 "$root/src/bench/region_table.py" "$results" bar-50k bar-1m-region bar-1m-fixed-outside
fi

# Speed under load: the 50K bar idle and beside one busy process (a pure Python loop, as a user's notebook or
# browser), each with the default threads and with one, in rounds, so that the machine's drift falls on all four.
load_folder="$results/load"
mkdir -p "$load_folder"
rm -f "$load_folder"/*.json
echo "== speed under load, load average $(cut -d' ' -f1-3 /proc/loadavg)" >&2
load_start=$(steal_ticks)
time_bar() {  # time_bar CONDITION ROUND [ENV...]: 30 iterations of the 50K bar.
  env -u OMP_NUM_THREADS "${@:3}" "$bench" time bar:48 --iterations 30 --repeats 1 \
    --json "$load_folder/$1.$2.json" > /dev/null || echo "   arap_bench failed ($1)" >&2
}
# A round takes about 3 s, and one round's ratio swings with the host (idle 1.29-1.60 in one run of three): at least
# seven of them, so that the median stands.
load_rounds=$((repeats > 7 ? repeats : 7))
for ((round = 1; round <= load_rounds; round++)); do
  time_bar idle "$round"
  time_bar idle-1thread "$round" OMP_NUM_THREADS=1
  python3 -c 'while True: pass' &
  busy=$!
  sleep 0.5
  time_bar loaded "$round"
  time_bar loaded-1thread "$round" OMP_NUM_THREADS=1
  kill "$busy"
  wait "$busy" 2>/dev/null || true
done
echo
echo "Speed under load: the 50K bar, 30 iterations (spokes, plain iteration), idle and beside one busy process (a"
echo "Python loop on one core), with the default threads and with one; $load_rounds rounds, the four back to back in each."
echo
python3 "$root/src/bench/load_table.py" "$load_folder"
load_steal=$(steal_percent "$load_start")
echo
echo "Steal time meanwhile: $load_steal% of the cores' time$( ((load_steal > 5)) && echo " ⚠ (the host took part of both cores: two threads gain less than on a quiet host)")."
echo

# Time to settle: our solver to the settled shape (its own stopping rule at half the "settled" distance, so that it is
# within 1e-4 of the diagonal even where its estimate is off by its worst measured factor, 2), against libigl's
# per-iteration time times the plain iteration's count there. The bars reuse the per-iteration table's libigl runs.
settle_entries=()
settle_cases=()
for entry in "armadillo_15k_hand:$root/src/bench/scenes/armadillo_15k_hand.json:" \
             "knight_pull:$root/src/bench/scenes/knight_pull.json:" \
             "cactus_small_pull:$root/src/bench/scenes/cactus_small_pull.json:" \
             "survey_cactus:$meshes/survey_cactus.sel:"; do
  settle_cases+=("$entry")
done
if [[ $quick == 0 ]]; then
  # The hard shapes: a flat sheet bent, a bar twisted 135°, the tops of two scans turned about their vertical axis.
  for entry in "survey_plane:$meshes/survey_plane.sel:" "survey_bar:$meshes/survey_bar.sel:" \
               "bunny_36k_twist:$root/src/bench/scenes/bunny_36k_twist.json:" \
               "armadillo_43k_twist:$root/src/bench/scenes/armadillo_43k_twist.json:"; do
    settle_cases+=("$entry")
  done
  settle_cases+=("settle-bar-50k:bar:48:bar-50k" "settle-bar-200k:bar:96:bar-200k")
else
  settle_cases+=("settle-bar-10k:bar:22:bar-10k")
fi
echo
echo "== time to settle, load average $(cut -d' ' -f1-3 /proc/loadavg)" >&2
for entry in "${settle_cases[@]}"; do
  folder=${entry%%:*}
  rest=${entry#*:}
  libigl_folder=${rest##*:}
  spec=${rest%:*}
  if [[ $spec != bar:* && ! -f $spec ]]; then
    echo "   skipping $folder: $spec does not exist" >&2
    continue
  fi
  out="$results/$folder"
  mkdir -p "$out"
  rm -f "$out/settle.json"
  if [[ -z $libigl_folder ]]; then
    rm -f "$out"/libigl.[0-9]*.json
    "$bench" export "$spec" --dir "$out" --iterations "$iterations" > /dev/null
    for ((round = 1; round <= repeats; round++)); do
      "$venv/bin/python" "$root/src/bench/peers/libigl_arap.py" "$out" --iterations "$iterations" \
        --repeats 1 --json "$out/libigl.$round.json" > /dev/null || echo "   the libigl peer failed on $folder" >&2
    done
    rm -f "$out/mesh.off" "$out"/ours_*.txt "$out/constraints.txt"
  fi
  # The plain iteration needs tens of thousands of steps on the big bars: past a few thousand its count is
  # extrapolated from its contraction rate (on the 10K bar, from 3,000 steps, within 0.3% of the 4,905 it takes).
  cap=30000
  [[ $spec == bar:48 ]] && cap=3000
  [[ $spec == bar:96 ]] && cap=2000
  [[ $folder == survey_plane || $folder == survey_bar || $folder == *_twist ]] && cap=3000
  "$bench" settle "$spec" --tolerance 5e-5 --plain-cap "$cap" --json "$out/settle.json" >&2 ||
    echo "   arap_bench settle failed on $folder" >&2
  settle_entries+=("$folder${libigl_folder:+:$libigl_folder}")
done
echo
echo "Time to settle: to within 1e-4 of the bounding-box diagonal of the settled shape (the fixed point, from a run of"
echo "our solver to 1e-9), spokes energy and cotangent weights (the peers'). Ours: L-BFGS with its own stopping rule at"
echo "5e-5, from nothing (load and precompute not counted: see the table above), distance checked against the settled"
echo "shape. Plain-iteration equivalents: our time to settle over one plain iteration's time on the same mesh (any"
echo "factorization during the solve counted in it). libigl: its median per-iteration time times the plain"
echo "iteration's count to come as close (the plain iteration, step for step libigl's). After one W step: the settled"
echo "shape's handle moved by 1% of the diagonal, the viewer's default settings (spokes-and-rims), iterations until"
echo "each settles again to 1e-4."
echo
python3 "$root/src/bench/settle_table.py" "$results" "${settle_entries[@]}"

# The smoothed rotations (CGAL's SRE_ARAP, which libigl does not have): our plain iteration against our default
# acceleration (Anderson's, for this energy), on the survey's cases CGAL's example bends.
smoothed_entries=()
echo "== time to settle, smoothed rotations, load average $(cut -d' ' -f1-3 /proc/loadavg)" >&2
for name in bar cylinder cactus; do
  spec="$meshes/survey_$name.sel"
  [[ -f $spec ]] || { echo "   skipping smoothed_$name: $spec does not exist" >&2; continue; }
  out="$results/smoothed_$name"
  mkdir -p "$out"
  rm -f "$out/settle.json"
  "$bench" settle "$spec" --energy smoothed-rotations --tolerance 5e-5 --plain-cap 30000 --json "$out/settle.json" >&2 ||
    echo "   arap_bench settle failed on smoothed_$name" >&2
  smoothed_entries+=("smoothed_$name")
done
if ((${#smoothed_entries[@]} > 0)); then
  echo
  echo "Time to settle with the smoothed rotations (α = 0.02, cotangent weights), as the table above but for the energy,"
  echo "against our own plain iteration (CGAL's, step for step): ours is the default acceleration, Anderson's for this"
  echo "energy. After one W step: the viewer's case with this energy."
  echo
  python3 "$root/src/bench/settle_table.py" "$results" "${smoothed_entries[@]}" --without-peer
fi
if [[ $quick == 0 ]]; then
  # The ways to settle a hard shape, each on every case of the time-to-settle table.
  echo
  echo "== candidates, load average $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  echo "Ways to settle: each candidate on each case, default settings (spokes-and-rims, cotangent), stopping rule at"
  echo "5e-5, checked against the settled shape (our solver from nothing to 1e-8). lbfgs: the default. Newton: not a"
  echo "solve, but what any Newton step pays before it starts, one numeric factorization of a matrix with the exact"
  echo "Hessian's pattern (its analysis left out), by the solver's Cholesky backend, and in its note one solve with"
  echo "that factor. harmonic and"
  echo "biharmonic first: the solve starts from the constrained vertices' displacement spread smoothly (cotangent"
  echo "Laplacian, and its square with the lumped mass) instead of the rest shape. blended motion first: from each"
  echo "handle's rigid motion applied in part, by the harmonic function that is 1 on the handle. coarse: the case"
  echo "solved first on a quadric-decimated mesh (a quarter of the vertices, or two levels of a tenth), each fine"
  echo "vertex then carried rigidly with its nearest kept vertex. Plain equivalents: the whole time, first shape and"
  echo "decimation included, over one plain iteration's time on the same mesh. Settled: the final shape within 1e-4"
  echo "of the diagonal of the settled one; one that reaches another minimum shows its distance and its energy's"
  echo "difference. First within: the iteration (and plain equivalents) at which the shape first came within 1e-4."
  echo
  echo "| case | candidate | iterations | plain equivalents | time (ms) | settled | distance (diagonals) | energy / settled's − 1 | first within: iteration (plain eq.) | note |"
  echo "|---|---|---:|---:|---:|---|---:|---:|---:|---|"
  for entry in "${settle_cases[@]}"; do
    rest=${entry#*:}
    spec=${rest%:*}
    [[ $spec == bar:96 || ( $spec != bar:* && ! -f $spec ) ]] && continue  # 200K: the decimation alone takes minutes.
    "$bench" candidates "$spec" --tolerance 5e-5 || echo "   arap_bench candidates failed on ${entry%%:*}" >&2
  done
fi
if [[ $quick == 0 ]]; then
  echo
  echo "Reading and writing the 1M-vertex bar (medians of $repeats): ours (readMesh with its validation; writeMesh of what"
  echo "it read, back to the same format, shortest round-trip digits) against OpenMesh 9.0's read_mesh and write_mesh"
  echo "(17 digits) on the same files, written by OpenMesh."
  echo
  "$bench" io bar:213 --dir "$results/io" --repeats "$repeats" --json "$results/io.json" | grep '^io'
fi
if [[ $viewer == 1 ]]; then
  echo
  viewer_status=0
  "$root/src/bench/viewer_path.sh" "$build/src/app/arap" "$build/src/tools/arap_make_demo_meshes" \
    "$build/viewer-path" 48 12 > "$build/viewer-path.log" 2>&1 || viewer_status=$?
  if [[ $viewer_status == 0 ]]; then
    grep -E "^(Viewer path|Medians)" "$build/viewer-path.log"
  else
    echo "The viewer path did not run (exit $viewer_status); see $build/viewer-path.log:"
    tail -5 "$build/viewer-path.log"
  fi
fi
echo
echo "Total benchmark time: $(( $(date +%s) - started )) s. Raw numbers: build-bench/bench-results/<case>/*.json"
exec 1>&3 3>&-
wait "$tee_pid"
if [[ $write == 1 ]]; then
  # The headline: the 200K bar, the shared real meshes and the solid bar, ours against libigl.
  headline=()
  for folder in "${folders[@]}"; do
    [[ $folder == bar-200k || $folder != bar-* ]] && headline+=("$folder")
  done
  python3 "$root/src/bench/write_results.py" "$report" "$results" "${headline[@]}" --root "$root" \
    --date "$run_date" --commit "$commit" --machine "$machine" --command "$command" --repeats "$repeats" \
    --iterations "$iterations"
fi
