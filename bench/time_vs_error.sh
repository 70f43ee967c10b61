#!/usr/bin/env bash
# Run time against error, as docs/benchmarks.md reports it: every method on the bundled scenes and
# the generated cities (R = 256…8192, G = 2…64, Embree and the own BVH), then the robustness counts
# on the degenerate suite and the stress families. Copies the tables, the CSVs and the plots into
# docs/bench/. Usage: bench/time_vs_error.sh [build-dir]   (about 5 minutes on 2 cores)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
out=$here/out/bench
"$build/tools/sciagraph" bench --robustness --bvh -o "$out"
mkdir -p "$here/docs/bench"
cp "$out"/bench.csv "$out"/bench.md "$out"/robustness.md "$out"/plot-*.svg "$here/docs/bench/"
echo "time_vs_error: tables and plots copied to docs/bench/ ($(ls "$out"/plot-*.svg | wc -l) plots)"
