#!/usr/bin/env bash
# Sets up everything, builds the release binaries and plans the public meandering-jet missions of
# DESIGN.md with zermelo-plan (graph path, smoothed and refined, and P1's best departure), then,
# where ../shared/data exists, glider missions through real forecasts: a route into the Strait
# of Juan de Fuca with its goto files, GeoJSON and SVG map, a dive-band mission in the Arctic, and
# a pilot's goto list re-planned through WCOFS. Files go to build/demo/. (A later issue turns this
# into the server-and-client demo.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target zermelo-plan
plan=build/release/plan/zermelo-plan
out=build/demo
mkdir -p "$out"

run() {
  echo
  echo "== $1: $2 -> $3, depart t0 = $4 (T* = $5 from optimal control), smoothed and refined =="
  "$plan" --field jet --start "$2" --goal "$3" --t0 "$4" --grid 0.4 --sectors 3 --method zatve \
    --refine --svg "$out/jet_$1.svg"
}
run P1 1.2,-2.0 8.8,2.0 0 8.518127515
run P2 8.8,0.8 1.2,-0.8 0 23.255552583
run P3 2.0,3.6 7.6,-3.2 4 11.438721795
echo
echo "== P1: the best departure over one period of the meander, t0 in [0, 15.7] =="
"$plan" --field jet --start 1.2,-2 --goal 8.8,2 --depart-window 0,15.7 --depart-step 1 --smooth |
  tail -3

ocean=../shared/data/ocean
if [[ -d "$ocean" ]]; then
  echo
  echo "== RTOFS (Washington coast): into the Strait of Juan de Fuca at 0.3 m/s, surface =="
  "$plan" --forecast "$ocean/wa_RTOFS_global.nc" --start -125.0,48.0 --goal -124.3,48.3 \
    --depart 2024-10-29T00:00:00Z --speed 0.3 --grid-m 2000 --refine \
    --write-goto "$out/goto_l10.ma" --geojson "$out/rtofs.geojson" --svg "$out/rtofs.svg"
  echo
  echo "== Arctic-20km (Norwegian Sea): 0.3 m/s, yo from the surface to 500 m =="
  "$plan" --forecast "$ocean/Arctic20_1to5Feb_2016.nc" --start 4.5,70.5 --goal 3,70 \
    --speed 0.3 --grid-m 4000 --dive-to 500 --smooth
  echo
  echo "== goto_l90.ma re-planned through WCOFS (4 hourly steps: the last one held) =="
  "$plan" --forecast "$ocean/WCOFS_subset.nc" --start -124.3,44.7 \
    --goals-file ../shared/data/slocum/goto_l90.ma --smooth --beyond-forecast hold-last \
    --write-goto "$out/goto_l20.ma" --svg "$out/l90.svg"
else
  echo
  echo "($ocean not found: skipping the forecast missions)"
fi
