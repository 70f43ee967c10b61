#!/usr/bin/env bash
# A sharded sun study on Slurm: a job array of N shards, then the exact merge as a job that runs
# once every shard has succeeded (docs/sunstudy.md, "Sharded runs").
#
# One step (the launcher submits both jobs and prints their ids):
#   examples/slurm_sunstudy.sh --submit --shards N [--sciagraph PATH] [--dry-run] STUDY.json OUT
# Two steps by hand (the same thing):
#   sbatch --array=1-N examples/slurm_sunstudy.sh --shards N STUDY.json OUT        # prints JOBID
#   sbatch --dependency=afterok:JOBID --wrap "examples/slurm_sunstudy.sh --merge --shards N STUDY.json OUT"
# Without Slurm (the same code paths, SLURM_ARRAY_TASK_ID set by hand for each task in turn):
#   examples/slurm_sunstudy.sh --local --shards N STUDY.json OUT
#
# Array task k runs `sciagraph sunstudy STUDY --shard k/N -o OUT/shard-k -q --jobs C` (C: the
# task's CPUs, SLURM_CPUS_PER_TASK, default 1) and writes OUT/shard-k/sun_hours.k-of-N.partial;
# the merge job runs `sciagraph merge STUDY OUT/shard-*/… -o OUT`, which refuses a missing,
# duplicated or foreign shard. N defaults to the array's size (SLURM_ARRAY_TASK_COUNT); the
# array must count from 1. OUT must be on a file system every node sees.
# The merge is submitted with --wrap so that this file's #SBATCH --array does not apply to it.
# Partition, time limit, account: Slurm's own SBATCH_PARTITION, SBATCH_TIMELIMIT, SBATCH_ACCOUNT
# environment variables, or edit the lines below. --dry-run prints the sbatch commands only.
# SBATCH=path overrides the sbatch program (a site wrapper, or a test's stand-in).
#
# Slurm runs a spooled copy of this script, so paths are made absolute by the launcher, and
# the binary is --sciagraph, else $SCIAGRAPH, else the checkout's build next to the submit
# directory (SLURM_SUBMIT_DIR/build/tools/sciagraph), else `sciagraph` on PATH.
#SBATCH --job-name=sciagraph-shards
#SBATCH --array=1-4
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=sciagraph-shard-%A_%a.log
set -euo pipefail

usage() {
  sed -n '5,12p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2
  exit 2
}
die() { echo "slurm_sunstudy: $*" >&2; exit "${2:-1}"; }

mode=task shards="" sciagraph=${SCIAGRAPH:-} dry_run=0
args=()
while [ $# -gt 0 ]; do
  case $1 in
    --submit) mode=submit ;;
    --merge) mode=merge ;;
    --local) mode=local ;;
    --dry-run) dry_run=1 ;;
    --shards) [ $# -ge 2 ] || usage; shards=$2; shift ;;
    --shards=*) shards=${1#--shards=} ;;
    --sciagraph) [ $# -ge 2 ] || usage; sciagraph=$2; shift ;;
    --sciagraph=*) sciagraph=${1#--sciagraph=} ;;
    -h|--help) usage ;;
    -*) echo "slurm_sunstudy: unknown option $1" >&2; usage ;;
    *) args+=("$1") ;;
  esac
  shift
done
[ ${#args[@]} -eq 2 ] || usage
study=${args[0]} out=${args[1]}

if [ -z "$sciagraph" ]; then
  here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
  for c in "${SLURM_SUBMIT_DIR:+$SLURM_SUBMIT_DIR/build/tools/sciagraph}" "$here/../build/tools/sciagraph"; do
    if [ -n "$c" ] && [ -x "$c" ]; then sciagraph=$c; break; fi
  done
  [ -n "$sciagraph" ] || sciagraph=$(command -v sciagraph || true)
fi
if [ -z "$sciagraph" ] || [ ! -x "$sciagraph" ]; then
  die "no sciagraph binary${sciagraph:+ at $sciagraph} (--sciagraph PATH or SCIAGRAPH=PATH)" 2
fi
[ -f "$study" ] || die "$study: no such study file" 2

# N: --shards, else the array's size; must be a positive integer.
if [ -z "$shards" ] && [ "$mode" = task ]; then shards=${SLURM_ARRAY_TASK_COUNT:-}; fi
case $shards in
  ''|*[!0-9]*|0*) die "--shards '${shards}': expected a positive number of shards" 2 ;;
esac

partial() { echo "$out/shard-$1/sun_hours.$1-of-$shards.partial"; }

run_task() {  # one array task: shard SLURM_ARRAY_TASK_ID of N
  local k=${SLURM_ARRAY_TASK_ID:-}
  [ -n "$k" ] || die "not in a Slurm array task (SLURM_ARRAY_TASK_ID unset): use --submit, sbatch --array, or --local" 2
  [ "${SLURM_ARRAY_TASK_MIN:-1}" = 1 ] || die "the array must count from 1 (--array=1-$shards), not ${SLURM_ARRAY_TASK_MIN}" 2
  case $k in ''|*[!0-9]*) die "SLURM_ARRAY_TASK_ID '$k' is not a number" 2 ;; esac
  if [ "$k" -lt 1 ] || [ "$k" -gt "$shards" ]; then die "array task $k outside 1-$shards (--array=1-$shards)" 2; fi
  mkdir -p "$out/shard-$k"
  echo "slurm_sunstudy: shard $k/$shards on $(hostname) (job ${SLURM_ARRAY_JOB_ID:-local})"
  "$sciagraph" sunstudy "$study" --shard "$k/$shards" -o "$out/shard-$k" -q --jobs "${SLURM_CPUS_PER_TASK:-1}"
}

run_merge() {  # every shard's partial, then the merge
  local parts=() missing=() k
  for ((k = 1; k <= shards; k++)); do
    if [ -f "$(partial "$k")" ]; then parts+=("$(partial "$k")"); else missing+=("$k"); fi
  done
  [ ${#missing[@]} -eq 0 ] || die "no partial map of shard(s) ${missing[*]} of $shards (looked for $(partial "${missing[0]}"))"
  "$sciagraph" merge "$study" "${parts[@]}" -o "$out" -q
}

submit() {  # the job array, then the merge depending on it
  local self sbatch=${SBATCH:-sbatch} abs_study abs_out task_cmd merge_cmd id
  self=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/$(basename "${BASH_SOURCE[0]}")
  abs_study=$(cd "$(dirname "$study")" && pwd)/$(basename "$study")
  mkdir -p "$out/slurm"
  abs_out=$(cd "$out" && pwd)
  sciagraph=$(cd "$(dirname "$sciagraph")" && pwd)/$(basename "$sciagraph")
  task_cmd=("$sbatch" --parsable "--array=1-$shards" --job-name=sciagraph-shards
            "--output=$abs_out/slurm/shard-%a.log" "$self" --sciagraph "$sciagraph" --shards "$shards"
            "$abs_study" "$abs_out")
  if [ "$dry_run" -eq 1 ]; then
    printf '%q ' "${task_cmd[@]}"; echo
    id=JOBID
  else
    id=$("${task_cmd[@]}")
    id=${id%%;*}  # --parsable prints "jobid[;cluster]"
    echo "slurm_sunstudy: submitted the shards as job array $id (1-$shards)"
  fi
  merge_cmd=("$sbatch" --parsable "--dependency=afterok:$id" --job-name=sciagraph-merge
             "--output=$abs_out/slurm/merge.log"
             --wrap "$(printf '%q ' "$self" --merge --sciagraph "$sciagraph" --shards "$shards" "$abs_study" "$abs_out")")
  if [ "$dry_run" -eq 1 ]; then
    printf '%q ' "${merge_cmd[@]}"; echo
  else
    id=$("${merge_cmd[@]}")
    echo "slurm_sunstudy: submitted the merge as job ${id%%;*} (after job array's success); outputs in $abs_out"
  fi
}

case $mode in
  task) run_task ;;
  merge) run_merge ;;
  submit) submit ;;
  local)
    start=$(date +%s)
    for ((k = 1; k <= shards; k++)); do
      SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=$shards run_task
    done
    run_merge
    echo "slurm_sunstudy: $shards shards and the merge of $(basename "$study") run locally in $(( $(date +%s) - start )) s; wrote $out"
    ;;
esac
