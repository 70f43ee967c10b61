#!/usr/bin/env bash
# `sciagraph show` end to end (ctest -R cli:show; tests/CMakeLists.txt):
#   tests/show/cli_show.sh CASE SCIAGRAPH WORK_DIR
# CASE: scene-size, sun-hours-vtp, pvd-day, turntable, bad-color, bad-size, vtp-no-array,
# missing-file, no-xvfb, interactive-no-display. Every case runs without DISPLAY, so the command
# must start Xvfb itself (xvfb-run -a) where it renders. Each case runs in WORK_DIR/CASE (removed
# first) and exits non-zero with a line saying what failed.
set -euo pipefail
case_=$1 sciagraph=$2 work=$3/$1
src=$(cd "$(dirname "$0")/../.." && pwd)
lecture=$src/data/scenes/lecture.json
rm -rf "$work"
mkdir -p "$work"
cd "$work"
unset DISPLAY

fail() { echo "cli_show $case_: FAILED: $*" >&2; exit 1; }

# WxH of a PNG from its IHDR chunk (bytes 16..23, big-endian).
png_size() { python3 -c 'import struct,sys; d=open(sys.argv[1],"rb").read(24); assert d[:8]==b"\x89PNG\r\n\x1a\n", "not a PNG"; print("%dx%d" % struct.unpack(">II", d[16:24]))' "$1"; }

# A command that must fail with exit code 2 and one line matching a pattern (grep -E).
must_fail() {
  local pattern=$1 out rc=0
  shift
  out=$("$@" 2>&1) || rc=$?
  echo "$out"
  [ "$rc" -eq 2 ] || fail "exit code $rc, expected 2"
  [ "$(echo "$out" | wc -l)" -eq 1 ] || fail "more than one line"
  echo "$out" | grep -qE "$pattern" || fail "message does not match: $pattern"
  echo "cli_show $case_: one line, exit 2"
}

# `sciagraph show ARGS` for the rendering cases, its stdout and stderr passed on. Once, when the
# command's own Xvfb did not take the connection (VTK: "bad X server connection"), it runs again:
# cli:show-pvd-day and cli:show-turntable failed so, at the same second, in a full `ctest -j2`
# while another build's tests ran beside it, and passed alone (the cause is not known; the
# display number comes from the pid and the tests run one at a time, RESOURCE_LOCK xvfb).
render() {
  local err rc=0
  err=$(mktemp)
  "$sciagraph" show "$@" 2>"$err" || rc=$?
  if [ "$rc" -ne 0 ] && grep -q "bad X server connection" "$err"; then
    echo "cli_show $case_: Xvfb refused the connection; running the command once more" >&2
    rc=0
    "$sciagraph" show "$@" 2>"$err" || rc=$?
  fi
  cat "$err" >&2
  rm -f "$err"
  return "$rc"
}

# A small study: the lecture's blocks on 21 June every 2 hours (a few steps), with the .pvd.
small_study() {
  cat > small.study.json <<JSON
{"scene": "$lecture",
 "site": {"latitude": 52.0, "longitude": 4.36, "timezone": "Europe/Amsterdam", "north_deg": 0},
 "times": {"date": "2026-06-21", "step_minutes": 120, "day_start": "06:00", "day_end": "22:00"},
 "min_altitude_deg": 5}
JSON
  "$sciagraph" sunstudy small.study.json --formats vtp,pvd -q --jobs 1 -o study >/dev/null
}

case $case_ in
  scene-size)
    out=$(render "$lecture" --size 320x240 -q -o lecture.png)
    echo "$out"
    echo "$out" | grep -qE '^show: .*lecture.json \([0-9]+ cells, colour lit/shadow\), perspective camera 320x240, .* wrote lecture.png$' ||
      fail "summary line"
    [ "$(png_size lecture.png)" = 320x240 ] || fail "lecture.png is $(png_size lecture.png), not 320x240"
    ;;
  sun-hours-vtp)
    small_study
    out=$(render study/sun_hours.vtp --camera plan --size 400x300 -q -o hours.png)
    echo "$out"
    echo "$out" | grep -qE 'colour sun hours\), parallel camera 400x300, .* wrote hours.png$' || fail "summary line"
    [ "$(png_size hours.png)" = 400x300 ] || fail "hours.png is $(png_size hours.png)"
    ;;
  pvd-day)
    small_study
    steps=$(grep -c '<DataSet' study/sun_hours_steps.pvd)
    [ "$steps" -ge 3 ] || fail "only $steps steps in the .pvd"
    out=$(render study/sun_hours_steps.pvd --size 200x150 -o frames/day.png 2>progress.txt) || fail "exit $?"
    echo "$out"
    n=$(find frames -name 'day_*.png' | wc -l)
    [ "$n" -eq "$steps" ] || fail "$n frames for $steps steps"
    echo "$out" | grep -qE "wrote frames/day_0000.png … frames/day_$(printf %04d $((steps - 1))).png \($steps frames\)$" ||
      fail "summary line"
    grep -q "frame $steps/$steps" progress.txt || fail "no progress on stderr"
    [ "$(png_size frames/day_0001.png)" = 200x150 ] || fail "frame size"
    # Each frame shows its step's map (lit and shadow cells, not only the marks), and the sun
    # moves: two steps' pictures differ.
    python3 - frames/day_0001.png <<'PY' || fail "frame 1 shows no lit and no shadow cells"
import sys, zlib, struct
d = open(sys.argv[1], "rb").read()
w, h = struct.unpack(">II", d[16:24])
pos, idat = 8, b""
while pos < len(d):
    n, = struct.unpack(">I", d[pos:pos + 4]); t = d[pos + 4:pos + 8]
    if t == b"IDAT": idat += d[pos + 8:pos + 8 + n]
    pos += 12 + n
raw, stride, prev, lit, shadow = zlib.decompress(idat), w * 3, bytearray(w * 3), 0, 0
for y in range(h):
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for x in range(stride):
        a = line[x - 3] if x >= 3 else 0; b = prev[x]; c = prev[x - 3] if x >= 3 else 0
        if f == 1: line[x] = (line[x] + a) & 255
        elif f == 2: line[x] = (line[x] + b) & 255
        elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    for x in range(w):
        r, g, bl = line[3 * x:3 * x + 3]
        lit += r > bl + 40 and (r, g, bl) != (255, 255, 255); shadow += bl > r + 40
    prev = line
print("frame 1: %d warm (lit) and %d cool (shadow) pixels" % (lit, shadow))
sys.exit(0 if lit > 100 and shadow > 20 else 1)
PY
    ! cmp -s frames/day_0000.png "frames/day_$(printf %04d $((steps - 1))).png" || fail "first and last frames are the same"
    ;;
  turntable)
    out=$(render "$lecture" --turntable 3 --size 160x120 -q -o spin.png)
    echo "$out"
    for f in spin_0000.png spin_0001.png spin_0002.png; do [ -s "$f" ] || fail "$f missing"; done
    [ ! -e spin_0003.png ] || fail "a fourth frame"
    ! cmp -s spin_0000.png spin_0001.png || fail "the camera did not turn"
    ;;
  bad-color)
    must_fail "error: --color rainbow: unknown colour mode \(expected auto, lit, sun-hours, visibility\)$" \
      "$sciagraph" show "$lecture" --color rainbow -o x.png
    [ ! -e x.png ] || fail "x.png written"
    ;;
  bad-size)
    must_fail "error: --size 800by600: expected WxH" "$sciagraph" show "$lecture" --size 800by600 -o x.png
    ;;
  vtp-no-array)
    "$sciagraph" shadows "$lecture" --formats vtp -q -o s >/dev/null
    must_fail "error: s/shadows.vtp: sun_hours: no cell data 'sun_hours'" \
      "$sciagraph" show s/shadows.vtp --color sun-hours -o x.png
    ;;
  missing-file)
    must_fail "error: nowhere.vtp: cannot read" "$sciagraph" show nowhere.vtp -o x.png
    ;;
  no-xvfb)
    # No display, and no xvfb-run on PATH: one clear line instead of VTK's X errors.
    must_fail "error: DISPLAY: no X display and no xvfb-run to start one" \
      env PATH=/nonexistent "$sciagraph" show "$lecture" -o x.png
    ;;
  interactive-no-display)
    must_fail "error: --interactive: no X display" "$sciagraph" show "$lecture" --interactive
    ;;
  *) fail "unknown case" ;;
esac
echo "cli_show $case_: ok"
