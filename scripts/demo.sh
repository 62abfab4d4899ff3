#!/usr/bin/env bash
# Sets up everything, builds the release binaries and plans the public meandering-jet missions of
# DESIGN.md with zermelo-plan, then, where ../shared/data/ocean exists, two glider missions
# through real forecasts. (A later issue turns this into the server-and-client demo.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target zermelo-plan
plan=build/release/plan/zermelo-plan

run() {
  echo
  echo "== $1: $2 -> $3, depart t0 = $4 (T* = $5 from optimal control) =="
  "$plan" --field jet --start "$2" --goal "$3" --t0 "$4" --grid 0.4 --sectors 3 --method zatve
}
run P1 1.2,-2.0 8.8,2.0 0 8.518127515
run P2 8.8,0.8 1.2,-0.8 0 23.255552583
run P3 2.0,3.6 7.6,-3.2 4 11.438721795

ocean=../shared/data/ocean
if [[ -d "$ocean" ]]; then
  echo
  echo "== RTOFS (Washington coast): into the Strait of Juan de Fuca at 0.3 m/s, surface =="
  "$plan" --forecast "$ocean/wa_RTOFS_global.nc" --start -125.0,48.0 --goal -124.3,48.3 \
    --depart 2024-10-29T00:00:00Z --speed 0.3 --grid-m 2000
  echo
  echo "== Arctic-20km (Norwegian Sea): 0.3 m/s, yo from the surface to 500 m =="
  "$plan" --forecast "$ocean/Arctic20_1to5Feb_2016.nc" --start 4.5,70.5 --goal 3,70 \
    --speed 0.3 --grid-m 4000 --dive-to 500
else
  echo
  echo "($ocean not found: skipping the forecast missions)"
fi
