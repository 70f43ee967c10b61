#!/usr/bin/env bash
# Raster back-end benchmark (docs/benchmarks.md, "Rendering"): the whole `sciagraph render` command
# as a user runs it (view pass, shading, PNG written) at 512² and 2048², on the bundled scenes and a
# 1,000-box city, each feature on and off. Prints a table and writes docs/bench/render.csv.
#   bash bench/render.sh [BUILD_DIR] [--quick]
# Columns: the view pass (exact, from the summary line), shading (the renderer alone), writing
# (encoding + PNG), the whole process (wall clock).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
quick=${2:-}
sg=$build/tools/sciagraph
out=$(mktemp -d /tmp/sciagraph-render-bench.XXXXXX)
csv=$out/render.csv
echo "scene,size,lights,shading,antialias,textures,threads,regions,shadings,view_s,shade_s,write_s,total_s" > "$csv"

run() {  # name scene size lights shading antialias textures(on|off) threads [extra args...]
  local name=$1 scene=$2 size=$3 lights=$4 shading=$5 aa=$6 tex=$7 threads=$8
  shift 8
  local args=(render "$scene" -o "$out/$name" -q --width "$size" --height "$size" --shading "$shading"
              --antialias "$aa" --threads "$threads")
  [ "$tex" = off ] && args+=(--no-textures)
  [ "$lights" = 2 ] && args+=(--sun-angles 135,40 --sun-angles 225,25)
  [ "$lights" = 1 ] && args+=(--sun-angles 135,40)
  local t0 t1 line
  t0=$(date +%s.%N)
  line=$("$sg" "${args[@]}" "$@")
  t1=$(date +%s.%N)
  python3 - "$line" "$name" "$size" "$lights" "$shading" "$aa" "$tex" "$threads" "$t0" "$t1" >> "$csv" <<'PY'
import re, sys
line = sys.argv[1]
num = lambda pat: re.search(pat, line).group(1)
print(",".join([sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5], sys.argv[6], sys.argv[7], sys.argv[8],
                num(r"(\d+) regions"), num(r"(\d+) shadings"), num(r"view pass ([0-9.e+-]+) s"),
                num(r"shading ([0-9.e+-]+) s"), num(r"writing ([0-9.e+-]+) s"),
                str(round(float(sys.argv[10]) - float(sys.argv[9]), 3))]))
PY
  echo "  $name: ${line%%; wrote*}"
}

echo "render benchmark: $(nproc) cores, $(date -u +%FT%TZ)"
lecture=$here/data/scenes/lecture.json
sheet=$here/data/scenes/material_sheet.json
python3 "$here/bench/city_obj.py" 1000 > "$out/city1000.obj"
city=$out/city1000.obj
sizes="512 2048"
[ "$quick" = --quick ] && sizes="512"
for s in $sizes; do
  echo "lecture scene, $s²:"
  for sh in flat gouraud phong; do run "lecture-$sh-$s" "$lecture" "$s" 0 "$sh" analytic on 0; done
  run "lecture-none-$s" "$lecture" "$s" 0 phong none on 0
  [ -f "$sheet" ] && {
    echo "material sheet, $s²:"
    run "sheet-tex-$s" "$sheet" "$s" 0 phong analytic on 0
    run "sheet-notex-$s" "$sheet" "$s" 0 phong analytic off 0
  }
  echo "1,000-box city, $s², two suns:"
  for sh in flat gouraud phong; do run "city-$sh-$s" "$city" "$s" 2 "$sh" analytic on 0 --camera perspective; done
  run "city-phong-none-$s" "$city" "$s" 2 phong none on 0 --camera perspective
  run "city-phong-1thread-$s" "$city" "$s" 2 phong analytic on 1 --camera perspective
  [ "$s" = 512 ] && run "city-phong-ss4-$s" "$city" "$s" 2 phong ss4 on 0 --camera perspective
done
mkdir -p "$here/docs/bench"
cp "$csv" "$here/docs/bench/render.csv"
column -s, -t < "$csv"
echo "render benchmark: $(($(wc -l < "$csv") - 1)) runs; table in docs/bench/render.csv"
