#!/usr/bin/env bash
# Ray tracing vs POV-Ray 3.7 (docs/benchmarks.md, "Ray tracing vs POV-Ray"): the bundled scenes and
# a 1,000-box city at 1024×768, the same depth (5), weight threshold (10⁻³), lights and camera,
# one ray per pixel. Each scene: `sciagraph trace SCENE -o OUT --povray` (the whole process, which
# also writes OUT/scene.pov through trace/povray.h), then `povray OUT/scene.ini +WT2` (the whole
# process: parse, bounding, trace, PNG). Both at 2 threads.
# Prints a table and writes docs/bench/trace.csv.
#   bash bench/trace.sh [BUILD_DIR] [--quick]     (--quick: 256×192)
# POV-Ray is Debian's povray, an optional bench package (installed here, never by CI).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
quick=${2:-}
sg=$build/tools/sciagraph
width=1024 height=768
[ "$quick" = --quick ] && { width=256; height=192; }
threads=2
command -v povray > /dev/null || bash "$here/scripts/setup.sh" --packages-only povray
[ -x "$sg" ] || { echo "trace.sh: no $sg (build the sciagraph target)" >&2; exit 1; }
out=$(mktemp -d /tmp/sciagraph-trace-bench.XXXXXX)
csv=$out/trace.csv
echo "scene,width,height,lights,triangles,surfaces,sciagraph_s,povray_s,povray_parse_s,povray_trace_s,speedup" > "$csv"

now() { date +%s.%N; }

run() {  # name input [extra args: --camera P, --sun-angles A,B ...]
  local name=$1 input=$2
  shift 2
  local dir=$out/$name t0 t1 sg_s pov_s
  mkdir -p "$dir"
  t0=$(now)
  "$sg" trace "$input" -o "$dir" --povray --width "$width" --height "$height" --threads "$threads" "$@" > "$dir/trace.log"
  t1=$(now)
  sg_s=$(python3 -c "print(round($t1 - $t0, 3))")
  t0=$(now)
  povray "$dir/scene.ini" +WT$threads > "$dir/povray.log" 2>&1
  t1=$(now)
  pov_s=$(python3 -c "print(round($t1 - $t0, 3))")
  python3 - "$dir" "$name" "$width" "$height" "$sg_s" "$pov_s" >> "$csv" <<'PY'
import re, sys
d, name, w, h, sg, pov = sys.argv[1:7]
text = open(d + "/scene.pov").read()
log = open(d + "/povray.log", errors="replace").read()
tris = sum(int(n) for n in re.findall(r"face_indices \{ (\d+)", text))
surfaces = len(re.findall(r"^// surface ", text, re.M))
lights = len(re.findall(r"^light_source", text, re.M))
def secs(what):
    m = re.search(what + r" Time:.*\(([0-9.]+) seconds\)", log)
    return m.group(1) if m else ""
speed = str(round(float(pov) / float(sg), 2))
print(",".join([name, w, h, str(lights), str(tris), str(surfaces), sg, pov, secs("Parse"), secs("Trace"), speed]))
PY
  echo "  $name: $(tail -1 "$csv")"
}

echo "trace benchmark: $(nproc) cores, $threads threads, ${width}x$height, $(povray --version 2>&1 | grep -m1 POV-Ray), $(date -u +%FT%TZ)"
for s in lecture room colonnade glass mirrors gallery; do
  f=$here/data/scenes/$s.json
  [ -f "$f" ] && run "$s" "$f"
done
python3 "$here/bench/city_obj.py" 1000 > "$out/city1000.obj"
run city1000 "$out/city1000.obj" --camera perspective --sun-angles 135,40 --sun-angles 225,25
mkdir -p "$here/docs/bench"
cp "$csv" "$here/docs/bench/trace.csv"
column -s, -t < "$csv"

# The acceleration structures inside the tracer (the whole command, --depth 0: primary rays and
# their shadow rays): the 1,000-box city with Embree, the own BVH and bounding spheres only, 1 and
# 2 threads; and primary rays alone (no lights: one closest-hit query and the ambient term per pixel).
accel_csv=$here/docs/bench/trace_accel.csv
echo "scene,accel,threads,lights,rays,shadow_rays,trace_s,total_s,mrays_per_s" > "$accel_csv"
accel_run() {  # accel threads lights-args...
  local accel=$1 th=$2
  shift 2
  local log
  log=$("$sg" trace "$out/city1000.obj" -q -o "$out/accel" --camera perspective --width "$width" --height "$height" \
        --depth 0 --accel "$accel" --threads "$th" "$@")
  python3 - "$log" "$accel" "$th" "$#" >> "$accel_csv" <<'PY'
import re, sys
log, accel, th, nargs = sys.argv[1:5]
rays = int(re.search(r"rays per level (\d+)", log).group(1))
shadow = int(re.search(r"(\d+) shadow rays", log).group(1))
trace = float(re.search(r"trace ([0-9.e+-]+) s", log).group(1))
total = float(re.search(r"total ([0-9.e+-]+) s", log).group(1))
lights = int(nargs) // 2
print(f"city1000,{accel},{th},{lights},{rays},{shadow},{trace},{total},{round((rays + shadow) / trace / 1e6, 2)}")
PY
}
for th in 1 2; do
  for accel in embree bvh spheres; do
    accel_run "$accel" "$th" --sun-angles 135,40 --sun-angles 225,25
    accel_run "$accel" "$th"
  done
done
column -s, -t < "$accel_csv"
echo "trace benchmark: $(($(wc -l < "$csv") - 1)) scenes; table in docs/bench/trace.csv; files in $out"
