#!/usr/bin/env bash
# Before/after timing of one command, back to back: OLD and NEW sciagraph binaries run
# alternately (old, new, old, new, … REPEAT times each), so that a machine whose speed drifts
# (shared hosts: 35 % within an hour, docs/benchmarks.md) weighs on both alike. Each run is the
# whole command as a user runs it (every output unless ARGS say otherwise), its wall time from
# /usr/bin/time and the split the command prints.
# Usage: bench/ab.sh OLD_BIN NEW_BIN [REPEAT] -- SUBCOMMAND ARGS...
#   e.g. bench/ab.sh ../base/build/tools/sciagraph build/tools/sciagraph 2 -- shadows city.obj --sun 0.4,-0.6,0.7
set -euo pipefail
old=$1 new=$2
shift 2
repeat=2
if [ "${1:-}" != "--" ]; then repeat=$1; shift; fi
[ "${1:-}" = "--" ] || { echo "usage: bench/ab.sh OLD_BIN NEW_BIN [REPEAT] -- SUBCOMMAND ARGS..." >&2; exit 2; }
shift
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
n=0
for ((r = 1; r <= repeat; r++)); do
  for which in old new; do
    bin=$old
    [ "$which" = new ] && bin=$new
    /usr/bin/time -f "%e" -o "$tmp/time" "$bin" "$@" -q -o "$tmp/out" >"$tmp/line" 2>/dev/null
    split=$(grep -o 'reading [0-9.]* s.*writing [0-9.]* s' "$tmp/line" || true)
    echo "$which run $r: $(cat "$tmp/time") s whole; $split"
    n=$((n + 1))
  done
done
echo "ab: $n runs of '$*' (old $old, new $new)"
