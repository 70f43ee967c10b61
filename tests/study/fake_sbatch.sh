#!/usr/bin/env bash
# A stand-in for Slurm's sbatch, for testing examples/slurm_sunstudy.sh --submit without Slurm
# (tests/study/cli_sunstudy.sh slurm-submit): runs the job at once, here, and prints its id as
# `sbatch --parsable` does. Understands what the launcher uses: --array=1-N (runs the script N
# times with SLURM_ARRAY_TASK_ID=k, SLURM_ARRAY_TASK_COUNT/MIN/MAX, SLURM_ARRAY_JOB_ID),
# --dependency=afterok:ID (refuses unless job ID succeeded, whole array included), --output
# (%A, %a, %j replaced), --wrap CMD; other --options are ignored. Jobs' outcomes are kept in
# $FAKE_SBATCH_DIR (required).
set -euo pipefail
dir=${FAKE_SBATCH_DIR:?FAKE_SBATCH_DIR: where the stand-in keeps its jobs}
mkdir -p "$dir"
array="" after="" output="" wrap=""
while [ $# -gt 0 ]; do
  case $1 in
    --array=*) array=${1#--array=} ;;
    --dependency=afterok:*) after=${1#--dependency=afterok:} ;;
    --dependency=*) echo "fake_sbatch: only afterok dependencies: $1" >&2; exit 1 ;;
    --output=*) output=${1#--output=} ;;
    --wrap) wrap=$2; shift ;;
    --*) ;;
    *) break ;;
  esac
  shift
done
id=$(( $(find "$dir" -name '*.job' | wc -l) + 1001 ))
touch "$dir/$id.job"
if [ -n "$after" ] && [ ! -e "$dir/$after.ok" ]; then
  echo "fake_sbatch: job $id depends on job $after, which did not succeed: it would never run" >&2
  exit 1
fi
log() { local o=${output:-slurm-%j.out}; o=${o//%A/$id}; o=${o//%a/$1}; echo "${o//%j/$id}"; }
status=0
if [ -n "$wrap" ]; then
  bash -c "$wrap" > "$(log 0)" 2>&1 || status=$?
elif [ -n "$array" ]; then
  lo=${array%-*} hi=${array#*-}
  for ((k = lo; k <= hi; k++)); do
    SLURM_ARRAY_JOB_ID=$id SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_MIN=$lo SLURM_ARRAY_TASK_MAX=$hi \
      SLURM_ARRAY_TASK_COUNT=$(( hi - lo + 1 )) SLURM_SUBMIT_DIR=$PWD bash "$@" > "$(log "$k")" 2>&1 || status=$?
  done
else
  SLURM_JOB_ID=$id SLURM_SUBMIT_DIR=$PWD bash "$@" > "$(log 0)" 2>&1 || status=$?
fi
[ "$status" -eq 0 ] && touch "$dir/$id.ok"
echo "$id"
