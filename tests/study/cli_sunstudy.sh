#!/usr/bin/env bash
# The sharded sun study end to end (ctest -R cli:sunstudy; tests/CMakeLists.txt):
#   tests/study/cli_sunstudy.sh CASE SCIAGRAPH WORK_DIR
# CASE: shards-merge, jobs, dask, slurm-local, slurm-submit, slurm-lint, merge-missing, merge-duplicate,
# merge-foreign, merge-foreign-scene, shard-range, compare-detects. The study is data/studies/shards.study.json.
# Each case runs in WORK_DIR/CASE (removed first) and exits non-zero with a line saying what
# failed; 77 (ctest: skipped) when dask.distributed is not installed for the dask case.
set -euo pipefail
case_=$1 sciagraph=$2 work=$3/$1
src=$(cd "$(dirname "$0")/../.." && pwd)
study=$src/data/studies/shards.study.json
compare=$src/tests/study/compare_sun_hours.py
rm -rf "$work"
mkdir -p "$work"
cd "$work"

fail() { echo "cli_sunstudy $case_: FAILED: $*" >&2; exit 1; }

# The reference: the whole study in one process, every output but the .pvd.
whole() { "$sciagraph" sunstudy "$study" -o whole -q --jobs 1; }

# A run's outputs against the whole run's: sun_hours.json but its "stats"; every other file
# (CSVs, VTP, SVGs) byte for byte.
same_as_whole() {
  local f n=0
  python3 "$compare" whole/sun_hours.json "$1/sun_hours.json" || fail "$1/sun_hours.json differs from the whole run's"
  for f in whole/*; do
    if [ ! -f "$f" ] || [ "${f##*/}" = sun_hours.json ]; then continue; fi
    cmp "$f" "$1/${f##*/}" || fail "$1/${f##*/} differs from the whole run's"
    n=$((n + 1))
  done
  [ "$n" -ge 7 ] || fail "only $n outputs besides sun_hours.json"
  echo "cli_sunstudy $case_: $1 is the whole run's map (sun_hours.json and $n files the same)"
}

shards3() {  # shards 1..3 of 3 into shard-k/
  for k in 1 2 3; do "$sciagraph" sunstudy "$study" --shard "$k/3" -o "shard-$k" -q --jobs 1; done
}

# A command that must fail with exit code 2 and a message matching a pattern (grep -E); its
# output is left in $out.
out=""
refused() {
  local pattern=$1 rc=0
  shift
  out=$("$@" 2>&1) || rc=$?
  echo "$out"
  [ "$rc" -eq 2 ] || fail "exit code $rc, expected 2: $*"
  echo "$out" | grep -Eq -- "$pattern" || fail "message does not match /$pattern/"
}

case $case_ in
  shards-merge)
    whole
    shards3
    for k in 1 2 3; do test -s "shard-$k/sun_hours.$k-of-3.partial" || fail "no partial of shard $k"; done
    "$sciagraph" merge "$study" shard-3/sun_hours.3-of-3.partial shard-1/sun_hours.1-of-3.partial \
      shard-2/sun_hours.2-of-3.partial -o merged
    same_as_whole merged
    ;;
  jobs)
    whole
    "$sciagraph" sunstudy "$study" -o jobs2 -q --jobs 2
    same_as_whole jobs2
    ;;
  dask)
    py=""
    for p in python3 /usr/bin/python3; do
      if command -v "$p" >/dev/null && "$p" -c 'import distributed' 2>/dev/null; then py=$p; break; fi
    done
    [ -n "$py" ] || { echo "cli_sunstudy dask: skipped: no python3 with dask.distributed (apt-get install python3-distributed)"; exit 77; }
    whole
    out=$("$py" "$src/examples/dask_sunstudy.py" "$study" dask --shards 3 --workers 2 --sciagraph "$sciagraph")
    echo "$out"
    [ "$(echo "$out" | grep -c '^dask_sunstudy: shard [123]/3 done')" = 3 ] || fail "not 3 shards reported"
    echo "$out" | tail -n 1 | grep -q '^dask_sunstudy: shards.study.json in 3 shards on a LocalCluster of 2 workers: .*wrote dask' ||
      fail "no summary line"
    same_as_whole dask
    ;;
  slurm-local)
    whole
    "$src/examples/slurm_sunstudy.sh" --local --shards 3 --sciagraph "$sciagraph" "$study" slurm
    same_as_whole slurm
    ;;
  slurm-submit)
    # --dry-run prints the two sbatch commands; then a stand-in sbatch runs them here (the array's
    # tasks with SLURM_ARRAY_TASK_ID, the merge only after they all succeeded).
    out=$("$src/examples/slurm_sunstudy.sh" --submit --dry-run --shards 3 --sciagraph "$sciagraph" "$study" dry)
    echo "$out"
    [ "$(echo "$out" | wc -l)" = 2 ] || fail "--dry-run: not two sbatch lines"
    echo "$out" | head -n 1 | grep -q '^sbatch --parsable --array=1-3 .*slurm_sunstudy.sh --sciagraph .* --shards 3 ' ||
      fail "--dry-run: no job array of 3"
    echo "$out" | tail -n 1 | grep -q '^sbatch --parsable --dependency=afterok:JOBID .*--wrap .*--merge' ||
      fail "--dry-run: no merge after the array"
    test ! -e dry/shard-1 || fail "--dry-run ran a shard"
    whole
    SBATCH=$src/tests/study/fake_sbatch.sh FAKE_SBATCH_DIR=$work/fake \
      "$src/examples/slurm_sunstudy.sh" --submit --shards 3 --sciagraph "$sciagraph" "$study" submitted
    for k in 1 2 3; do grep -q "shard $k/3" "submitted/slurm/shard-$k.log" || fail "no log of array task $k"; done
    same_as_whole submitted
    ;;
  merge-missing)
    shards3
    # The lecture study's midsummer day: 72 steps, 50 with sun (16 + 17 + 17 in the shards).
    refused "merge: 33 of the study's 50 steps with sun are in the partial maps given: 17 missing \(steps [0-9]+ to [0-9]+\)" \
      "$sciagraph" merge "$study" shard-1/sun_hours.1-of-3.partial shard-3/sun_hours.3-of-3.partial -o m -q
    test ! -e m || fail "the refused merge wrote outputs"
    ;;
  merge-duplicate)
    shards3
    refused "shard-1/sun_hours.1-of-3.partial: steps: step [0-9]+ is in shard-1/sun_hours.1-of-3.partial too" \
      "$sciagraph" merge "$study" shard-1/sun_hours.1-of-3.partial shard-2/sun_hours.2-of-3.partial \
      shard-3/sun_hours.3-of-3.partial shard-1/sun_hours.1-of-3.partial -o m -q
    test ! -e m || fail "the refused merge wrote outputs"
    ;;
  merge-foreign)
    # Another study of the same scene (a day later): its shard 1 does not belong with ours.
    sed -e 's|"\.\./scenes/|"'"$src"'/data/scenes/|' -e 's|2026-06-21|2026-06-22|' "$study" > other.study.json
    "$sciagraph" sunstudy other.study.json --shard 1/3 -o other -q --jobs 1
    shards3
    refused "other/sun_hours.1-of-3.partial: fingerprint: is a partial map of 'other.study.json .*', not of shards.study.json" \
      "$sciagraph" merge "$study" other/sun_hours.1-of-3.partial shard-2/sun_hours.2-of-3.partial \
      shard-3/sun_hours.3-of-3.partial -o m -q
    test ! -e m || fail "the refused merge wrote outputs"
    ;;
  merge-foreign-scene)
    # The same study file (name and bytes) beside another scene of as many faces (the ground a
    # unit longer): its shard 1 does not belong with ours either.
    mkdir -p x/studies x/scenes
    cp "$study" x/studies/
    python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d["meshes"][0]["vertices"][1][0] += 1; json.dump(d, open(sys.argv[2], "w"))' \
      "$src/data/scenes/lecture.json" x/scenes/lecture.json
    "$sciagraph" sunstudy x/studies/shards.study.json --shard 1/3 -o other -q --jobs 1
    shards3
    refused "other/sun_hours.1-of-3.partial: fingerprint: is a partial map of 'shards.study.json faces=[0-9]+ hash=[0-9a-f]+', not of shards.study.json" \
      "$sciagraph" merge "$study" other/sun_hours.1-of-3.partial shard-2/sun_hours.2-of-3.partial \
      shard-3/sun_hours.3-of-3.partial -o m -q
    test ! -e m || fail "the refused merge wrote outputs"
    ;;
  shard-range)
    for s in 0/3 4/3 3/0 1-3 2/3x; do
      refused "^sciagraph: error: --shard $s: expected k/N with 1 <= k <= N$" \
        "$sciagraph" sunstudy "$study" --shard "$s" -o "bad-$s" -q
      [ "$(echo "$out" | wc -l)" = 1 ] || fail "--shard $s: more than one line"
      test ! -e "bad-$s" || fail "--shard $s: wrote outputs"
    done
    ;;
  compare-detects)
    # The comparison can fail: one region's hours changed in a copy is named.
    whole
    mkdir changed
    python3 - whole/sun_hours.json changed/sun_hours.json <<'EOF'
import json, sys
d = json.load(open(sys.argv[1]))
f = next(i for i, f in enumerate(d["faces"]) if len(f["regions"]) > 1)
d["faces"][f]["regions"][1]["hours_exact"] += "1"
json.dump(d, open(sys.argv[2], "w"), indent=1)
print(f"changed faces[{f}].regions[1].hours_exact")
EOF
    rc=0
    msg=$(python3 "$compare" whole/sun_hours.json changed/sun_hours.json 2>&1) || rc=$?
    echo "$msg"
    [ "$rc" -eq 1 ] || fail "compare_sun_hours exit code $rc on a changed region, expected 1"
    echo "$msg" | grep -Eq 'differ at \$\.faces\[[0-9]+\]\.regions\[1\]\.hours_exact' || fail "the difference is not named"
    # ... and "stats" alone (a whole run's) is not a difference.
    python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d.pop("stats"); json.dump(d, open(sys.argv[2], "w"))' \
      whole/sun_hours.json nostats.json
    python3 "$compare" whole/sun_hours.json nostats.json || fail "a missing \"stats\" counted as a difference"
    ;;
  slurm-lint)
    bash -n "$src/examples/slurm_sunstudy.sh" || fail "bash -n"
    command -v shellcheck >/dev/null || { echo "cli_sunstudy slurm-lint: skipped: no shellcheck"; exit 77; }
    shellcheck "$src/examples/slurm_sunstudy.sh" "$src/tests/study/cli_sunstudy.sh" "$src/tests/study/fake_sbatch.sh" ||
      fail "shellcheck"
    ;;
  *) echo "cli_sunstudy: unknown case $case_" >&2; exit 2 ;;
esac
echo "cli_sunstudy $case_: passed"
