#!/usr/bin/env bash
# The ETA spread's cost: zermelo-plan's wall time for one mission alone and with --eta-spread N,
# side by side in one run (alternating, REPS pairs), then the median of each and their ratio.
# Usage: scripts/eta_spread_cost.sh [REPS [N]]   (defaults 5 and 100)
# The mission: wa_RTOFS_global.nc, (-125, 48) to (-124.3, 48.3) at 0.3 m/s on a 4 km grid, as in
# tests/plan/eta_spread_local_test.cc. ZERMELO_BENCH_PRESET picks the build (default ci).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${ZERMELO_BENCH_PRESET:-ci}
reps=${1:-5}
members=${2:-100}
bin="build/$preset/plan/zermelo-plan"
mission=(--forecast ../shared/data/ocean/wa_RTOFS_global.nc --start -125.0,48.0 --goal -124.3,48.3
  --depart 2024-10-29T00:00:00Z --speed 0.3 --grid-m 4000 -q)
seconds() {
  local t0 t1
  t0=$(date +%s.%N)
  "$bin" "${mission[@]}" "$@" >/dev/null
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}
alone=()
spread=()
for ((k = 1; k <= reps; k++)); do
  a=$(seconds)
  s=$(seconds --eta-spread "$members")
  alone+=("$a")
  spread+=("$s")
  printf 'rep %d: plan alone %.3f s, with --eta-spread %d %.3f s\n' "$k" "$a" "$members" "$s"
done
python3 - "${alone[*]}" "${spread[*]}" "$members" <<'PY'
import statistics, sys
alone = [float(x) for x in sys.argv[1].split()]
spread = [float(x) for x in sys.argv[2].split()]
a, s = statistics.median(alone), statistics.median(spread)
print(f"median: plan alone {a:.3f} s, with --eta-spread {sys.argv[3]} {s:.3f} s, ratio {s / a:.2f}")
PY
