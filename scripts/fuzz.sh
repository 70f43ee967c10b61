#!/usr/bin/env bash
# Build the libFuzzer targets (clang, -DSCIAGRAPH_FUZZ=ON: ASan + UBSan) and run each for a
# bounded time (docs/robustness.md, "Fuzzing"):
#   scripts/fuzz.sh [SECONDS_PER_TARGET (60)] [TARGET...]   (default: all three targets)
# Environment: SCIAGRAPH_FUZZ_BUILD (build dir, default build-fuzz), SCIAGRAPH_FUZZ_WORK (corpora,
# logs and crashes, default BUILD/work), JOBS (ninja -j, default 2).
# Each target fuzzes in fork mode (crashes do not stop the run) from a copy of its seeds and
# regression inputs (data/fuzz/TARGET, data/fuzz/regressions/TARGET). Every crash, timeout, leak
# or out-of-memory input is copied to data/fuzz/regressions/TARGET/ for the maintainer.
# Prints one line per target and a final line; exit status 1 when anything was found.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
[ $# -gt 0 ] && shift
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(fuzz_mesh fuzz_scene fuzz_light_pass)
build=${SCIAGRAPH_FUZZ_BUILD:-$here/build-fuzz}
work=${SCIAGRAPH_FUZZ_WORK:-$build/work}

"$here/scripts/setup.sh" --packages-only clang libclang-rt-14-dev
start=$(date +%s)
CC=clang CXX=clang++ cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g" -DSCIAGRAPH_FUZZ=ON -DSCIAGRAPH_BUILD_TOOLS=OFF \
  -DSCIAGRAPH_BUILD_TESTS=OFF -DSCIAGRAPH_BUILD_BENCH=OFF >/dev/null
ninja -C "$build" -j "${JOBS:-2}" "${targets[@]}"
echo "fuzz: built ${targets[*]} in $build in $(( $(date +%s) - start )) s"

# CGAL assertions are on in this build (no NDEBUG); a failed one is an exception, hence a bug.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=1:print_summary=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
total_found=0
summary=()
for t in "${targets[@]}"; do
  case $t in
    fuzz_light_pass) max_len=256 ;;  # the decoder reads at most ~200 bytes
    *) max_len=4096 ;;
  esac
  dir=$work/$t
  mkdir -p "$dir/corpus" "$dir/found"
  for src in "$here/data/fuzz/$t" "$here/data/fuzz/regressions/$t"; do
    [ -d "$src" ] && find "$src" -maxdepth 1 -type f ! -name README.md -exec cp -n {} "$dir/corpus/" \;
  done
  before=$(find "$dir/found" -type f | wc -l)
  t0=$(date +%s)
  (cd "$dir" && "$build/tests/fuzz/$t" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
      -max_total_time="$seconds" -max_len="$max_len" -timeout=10 -rss_limit_mb=4096 \
      -artifact_prefix="$dir/found/" corpus >"$dir/log.txt" 2>&1) || true
  elapsed=$(( $(date +%s) - t0 ))
  # Fork mode's status lines: "#RUNS: cov: C ft: F corp: N exec/s E oom/timeout/crash: O/T/X time: S ..."
  last=$(grep -E '^#[0-9]+: cov:' "$dir/log.txt" | tail -1 || true)
  runs=$(sed -E 's/^#([0-9]+):.*/\1/' <<<"$last")
  cov=$(sed -E 's/.* cov: ([0-9]+) .*/\1/' <<<"$last")
  otc=$(sed -E 's/.*oom\/timeout\/crash: ([0-9]+\/[0-9]+\/[0-9]+).*/\1/' <<<"$last")
  found=$(( $(find "$dir/found" -type f | wc -l) - before ))
  if [ "$found" -gt 0 ]; then
    mkdir -p "$here/data/fuzz/regressions/$t"
    find "$dir/found" -type f -newermt "@$t0" -exec cp {} "$here/data/fuzz/regressions/$t/" \;
  fi
  total_found=$(( total_found + found ))
  line="$t: ${elapsed} s, ${runs:-?} executions, coverage ${cov:-?}, oom/timeout/crash ${otc:-?}, $found new input(s) found"
  summary+=("$line")
  echo "$line"
done
echo "fuzz: ${#targets[@]} targets, ${seconds} s each, $total_found input(s) found$(
  [ "$total_found" -gt 0 ] && echo " (copied to data/fuzz/regressions/; logs in $work/TARGET/log.txt)")"
[ "$total_found" -eq 0 ]
