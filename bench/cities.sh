#!/usr/bin/env bash
# Real and realistic cities, as docs/benchmarks.md reports them: for every real sample in
# data/cityjson/ and the realistic generator at 1,000 / 4,000 / 10,000 sites, one `sciagraph bench`
# run per scene (exact with --jobs 1 and every core, Embree ray-sampled G=16/64, shadow map
# R=4096, 400 oracle points re-decided for the exact row) and the whole command as a user runs it
# (`sciagraph shadows` with every output, every core). Sun (0.4, -0.7, 0.6); the real samples also
# under a point light 30 m above their highest roof. Writes out/cities/<scene>/ and prints one
# markdown table. Usage: bench/cities.sh [build-dir] [sizes...]   (about 25 minutes on 2 cores)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
shift || true
sizes=${*:-1000 4000 10000}
sg="$build/tools/sciagraph"
out=$here/out/cities
mkdir -p "$out"
sun=0.4,-0.7,0.6
declare -A point=(
  [3dbag_tudelft_tile5910_lod22]=325,340,85 [helsinki_88bldg_lod1_lod2]=571,526,59
  [plateau_tokyo_minato_2bldg]=200,434,97 [DH_01_subs]=42,186,41 [twobuildings]=20,16,46)
inputs=()
for s in "${!point[@]}"; do inputs+=("$here/data/cityjson/$s.city.json"); done
for n in $sizes; do
  f=$out/realistic$n.json
  [ -s "$f" ] || "$build/bench/city_scene" "$n" --realistic -o "$f" >/dev/null
  inputs+=("$f")
done
row() {  # the rows of one bench.csv
  python3 - "$1" "$2" <<'PY'
import csv, sys
for r in csv.DictReader(open(sys.argv[1])):
    print(f"| {sys.argv[2]} | {r['light']} | {r['method']} | {r['parameter']} | {float(r['seconds']):.3f} | {float(r['total_error']):.2e} | {float(r['misclassified_fraction']):.2e} | {r['status']} |")
PY
}
echo "| scene | light | method | param | time s | total err | misclassified | status |"
echo "|---|---|---|---|---:|---:|---:|---|"
for f in "${inputs[@]}"; do
  name=$(basename "$f" | sed 's/\.city\.json$//; s/\.json$//')
  lights=(--sun "$sun")
  [ -n "${point[$name]:-}" ] && lights+=(--point "${point[$name]}")
  "$sg" bench "$f" "${lights[@]}" --method exact --jobs 1 --points 4 -o "$out/$name/j1" >"$out/$name.j1.log" 2>&1
  "$sg" bench "$f" "${lights[@]}" --method exact --method ray-sampled --grids 16,64 --method shadow-map \
    --resolutions 4096 --points 4 -o "$out/$name/all" >"$out/$name.all.log" 2>&1
  for d in j1 all; do row "$out/$name/$d/bench.csv" "$name"; done
  t=$( { /usr/bin/time -f "%e" "$sg" shadows "$f" --sun "$sun" -q -o "$out/$name/shadows" >"$out/$name.shadows.log"; } 2>&1 | tail -1)
  echo "| $name | sun | \`sciagraph shadows\`, every output | all cores | $t | | | $(grep -o 'reading [0-9.]* s, light pass [0-9.]* s ([0-9]* process[a-z]*), writing [0-9.]* s' "$out/$name.shadows.log") |"
  grep -h "disagreements with the oracle" "$out/$name.j1.log" "$out/$name.all.log" | sed "s/^/<!-- $name: /; s/$/ -->/"
done
