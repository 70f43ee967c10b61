#!/usr/bin/env bash
# The speed of each CPU this process may run on, alone and all at once: a fixed loop (10^7
# additions in Python) pinned with taskset to each CPU in turn, then to all of them at the same
# time. On the project's VMs the two vCPUs have run at different speeds (1.01 s against 0.58 s for
# this loop, docs/benchmarks.md, session 16), which a --jobs ratio measures as much as the code:
# print this beside every such ratio.
# Usage: bench/cpu_speeds.sh [REPEAT]
set -euo pipefail
repeat=${1:-1}
command -v taskset >/dev/null || { echo "cpu_speeds: taskset is missing (Debian: util-linux)" >&2; exit 2; }
loop='import time
t = time.perf_counter()
x = 0
for i in range(10_000_000): x += i
print(f"{time.perf_counter() - t:.2f}")'
cpus=$(python3 -c 'import os; print(" ".join(map(str, sorted(os.sched_getaffinity(0)))))')
for ((r = 1; r <= repeat; r++)); do
  alone="" together=""
  for c in $cpus; do alone+="cpu$c $(taskset -c "$c" python3 -c "$loop") s, "; done
  tmp=$(mktemp -d)
  for c in $cpus; do taskset -c "$c" python3 -c "$loop" >"$tmp/$c" & done
  wait
  for c in $cpus; do together+="cpu$c $(cat "$tmp/$c") s, "; done
  rm -rf "$tmp"
  echo "run $r: alone ${alone%, }; all at once ${together%, }"
done
echo "cpu_speeds: $repeat run(s) on CPUs $cpus (the same loop everywhere: equal times mean equal speeds)"
