#!/usr/bin/env bash
# Run the degenerate-scene suite and the near-degenerate stress families (docs/robustness.md):
#   scripts/selftest.sh [BUILD_DIR] [sciagraph selftest options, e.g. --points 32]
# Uses `sciagraph selftest --stress` when the command line has it, else the `robustness` test
# suite of the test executable. Exit status 0 when everything passed.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$here/build
if [[ $# -gt 0 && $1 != -* ]]; then build=$1; shift; fi
[[ -x $build/tools/sciagraph ]] || "$here/scripts/setup.sh" "$build"
if "$build/tools/sciagraph" selftest --help >/dev/null 2>&1; then
  exec "$build/tools/sciagraph" selftest --stress --data "$here/data/degenerate" "$@"
fi
exec "$build/tests/sciagraph_tests" --run_test=robustness --log_level=message
