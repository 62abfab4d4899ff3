#!/usr/bin/env bash
# Soak: mixed valid and invalid traffic from 8 concurrent clients (cancels, deadlines, slow
# readers, garbage bytes, reconnects) against a real zermelo-server on a free loopback port with
# the forecasts in ../shared/data/ocean, for SECONDS (default 600). Prints per-kind throughput,
# status codes and p50/p99 latency, the health prober's latencies and the server's RSS curve, and
# exits non-zero when a criterion fails (tests/soak/soak.py says which).
# Usage: scripts/soak.sh [SECONDS] [soak.py flags...]; ZERMELO_SOAK_PRESET picks the build
# preset (default ci). Needs Debian's python3-grpcio and python3-grpc-tools (scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
[[ $# -gt 0 ]] && shift
preset=${ZERMELO_SOAK_PRESET:-ci}
source scripts/lib/ci_env.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" --target zermelo-server
out="build/$preset/soak"
# Sanitizer builds run 10 to 200 times slower: coarser graphs, longer hang guards.
# This run judges the target, health within 1 s throughout (the ctests only guard against a
# check stuck behind a fault); under the sanitizers health's bound stays a 30 s hang guard.
health_bound=(--health-bound 1)
if [[ "$preset" == asan ]]; then
  export ZERMELO_SANITIZE=1
  health_bound=()
fi
exec /usr/bin/python3 tests/soak/soak.py --server "build/$preset/server/zermelo-server" \
  --proto proto --out "$out" --forecast-dir ../shared/data/ocean --seconds "$seconds" \
  "${health_bound[@]}" "$@"
