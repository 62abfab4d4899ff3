#!/usr/bin/env bash
# The metrics' overhead: server CPU per plan with --metrics-listen on and off, side by side in
# one run (tests/bench/metrics_overhead.py says how). Prints each repetition and the median
# on/off ratio.
# Usage: scripts/metrics_overhead.sh [metrics_overhead.py flags: --reps 8 --plans 20 --grid 0.05]
# ZERMELO_BENCH_PRESET picks the build preset (default ci; release for the shipped figure).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${ZERMELO_BENCH_PRESET:-ci}
source scripts/lib/ci_env.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" --target zermelo-server >/dev/null
exec /usr/bin/python3 tests/bench/metrics_overhead.py --server "build/$preset/server/zermelo-server" \
  --proto proto --out "build/$preset/metrics_overhead" "$@"
