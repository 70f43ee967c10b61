#!/usr/bin/env bash
# Sun-study benchmark (docs/benchmarks.md, "Sun studies"): the whole `sciagraph sunstudy` command
# as a user runs it (every default output written), and the exact overlay's cost against the
# number of steps. Prints a table, writes docs/bench/sunstudy.csv and docs/bench/plot-sunstudy-overlay.svg.
#   bash bench/sunstudy.sh [BUILD_DIR] [--quick]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
quick=${2:-}
sg=$build/tools/sciagraph
out=$(mktemp -d /tmp/sciagraph-sunstudy-bench.XXXXXX)
csv=$out/sunstudy.csv
echo "scene,mode,days,step_min,steps_with_sun,partial_face_steps,regions,jobs,light_s,overlay_s,total_s" > "$csv"

study() {  # scene mode from to step jobs name
  local f=$out/$7.study.json
  cat > "$f" <<JSON
{"scene": "$1", "map": "$2",
 "site": {"latitude": 52.07, "longitude": 4.3, "timezone": "Europe/Amsterdam", "north_deg": -0.9},
 "times": {"from": "$3", "to": "$4", "step_minutes": $5}}
JSON
  local t0 t1 line
  t0=$(date +%s.%N)
  line=$("$sg" sunstudy "$f" -o "$out/$7" -q --jobs "$6")
  t1=$(date +%s.%N)
  python3 - "$out/$7/sun_hours.json" "$1" "$2" "$3" "$4" "$5" "$6" "$t0" "$t1" >> "$csv" <<'PY'
import json, sys, datetime, os
j = json.load(open(sys.argv[1])); s = j["stats"]
d0 = datetime.date.fromisoformat(sys.argv[4]); d1 = datetime.date.fromisoformat(sys.argv[5])
print(",".join(str(x) for x in [os.path.basename(sys.argv[2]), sys.argv[3], (d1 - d0).days + 1, sys.argv[6],
      s["lit_steps"], s["partial_face_steps"], j["regions_count"], sys.argv[7], round(s["seconds_light"], 3),
      round(s["seconds_overlay"] + s["seconds_merge"], 3), round(float(sys.argv[9]) - float(sys.argv[8]), 3)]))
PY
  echo "  $7: ${line%%; wrote*}"
}

dh=$here/data/cityjson/DH_01_subs.city.json
echo "sun-study benchmark: $(nproc) cores, $(date -u +%FT%TZ)"
echo "DH_01, the exact regions, June days hourly (the overlay against the steps):"
for d in 01 02 04 07 14; do study "$dh" regions 2026-06-01 2026-06-$d 60 1 "dh-regions-$d"; done
if [ "$quick" != "--quick" ]; then
  study "$dh" regions 2026-06-01 2026-06-28 60 1 dh-regions-28
  echo "DH_01, a year hourly, totals (per face and point):"
  study "$dh" totals 2026-01-01 2026-12-31 60 0 dh-year-totals
  echo "box cities (bench/city_obj.py), 21 March every 10 minutes:"
  for n in 100 1000; do
    python3 "$here/bench/city_obj.py" $n > "$out/city$n.obj"
    study "$out/city$n.obj" totals 2026-03-21 2026-03-21 10 0 "city$n-totals"
  done
  study "$out/city100.obj" regions 2026-03-21 2026-03-21 10 0 city100-regions
fi
python3 "$here/bench/plot_sunstudy.py" "$csv" "$out/plot-sunstudy-overlay.svg"
mkdir -p "$here/docs/bench"
cp "$csv" "$out/plot-sunstudy-overlay.svg" "$here/docs/bench/"
column -s, -t < "$csv"
echo "sunstudy bench: $(($(wc -l < "$csv") - 1)) runs; table and plot in docs/bench/ (sunstudy.csv, plot-sunstudy-overlay.svg)"
