#!/usr/bin/env bash
# The main job: sets up everything, builds the release binaries, starts the planning service
# (zermelo-server) on loopback with its built-in fields (the meandering jet of DESIGN.md) and,
# where ../shared/data/ocean exists, the real forecasts there; then plans missions with the CLI
# (zermelo): the jet benchmark P1 smoothed and refined, P1's best departure, a glider mission into
# the Strait of Juan de Fuca through RTOFS with its goto file, GeoJSON and SVG map, and a pilot's
# goto list re-planned through WCOFS. Files go to build/demo/. Stops the server at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target zermelo-server zermelo
server=build/release/server/zermelo-server
zermelo=build/release/client/zermelo
out=build/demo
ocean=../shared/data/ocean
slocum=../shared/data/slocum
mkdir -p "$out"

args=(--listen 127.0.0.1:0)
if [[ -d "$ocean" ]]; then args+=(--forecast-dir "$ocean" --preload wa_RTOFS_global); fi
echo "== starting zermelo-server ${args[*]} (log: $out/server.log) =="
"$server" "${args[@]}" >"$out/server.out" 2>"$out/server.log" &
server_pid=$!
trap 'kill $server_pid 2>/dev/null || true' EXIT
for _ in $(seq 300); do
  grep -q 'listening on' "$out/server.out" 2>/dev/null && break
  kill -0 "$server_pid" 2>/dev/null || { cat "$out/server.log"; exit 1; }
  sleep 0.1
done
address=$(awk '/listening on/ {print $NF}' "$out/server.out")
z() {  # z SUBCOMMAND FLAGS...
  local command=$1
  shift
  "$zermelo" "$command" --server "$address" "$@"
}
until z health --quiet >/dev/null 2>&1; do sleep 0.2; done  # SERVING once the preload is done
echo "listening on $address"
echo
z forecasts

echo
echo "== jet P1: (1.2, -2) -> (8.8, 2) from t0 = 0 at V = 0.5, refined (T* = 8.518127515) =="
z plan --forecast jet --start 1.2,-2 --goal 8.8,2 --speed 0.5 --grid-m 0.4 --path refine \
  --svg "$out/jet_P1.svg"
echo
echo "== jet P1: the best departure over one period of the meander, t0 in [0, 15.7] =="
z departure --forecast jet --start 1.2,-2 --goal 8.8,2 --speed 0.5 --window 0,15.7 --step 1 \
  --quiet | tail -3

if [[ -d "$ocean" ]]; then
  echo
  echo "== RTOFS (Washington coast): into the Strait of Juan de Fuca at 0.3 m/s, refined =="
  z plan --forecast wa_RTOFS_global --start=-125.0,48.0 --goal=-124.3,48.3 \
    --depart 2024-10-29T00:00:00Z --speed 0.3 --grid-m 2000 --path refine \
    -o "$out/goto_l10.ma" --geojson "$out/rtofs.geojson" --svg "$out/rtofs.svg"
  echo
  echo "== goto_l90.ma re-planned through WCOFS (4 hourly steps: the last one held) =="
  z plan --forecast WCOFS_subset --start=-124.3,44.7 --goals-file "$slocum/goto_l90.ma" \
    --beyond-forecast hold-last -o "$out/goto_l20.ma" --svg "$out/l90.svg" --quiet
else
  echo
  echo "($ocean not found: the server has only its built-in fields; skipping forecast missions)"
fi

echo
echo "== stopping the server (SIGTERM) =="
kill -TERM "$server_pid"
wait "$server_pid"
trap - EXIT
echo "stopped; files in $out/:"
ls "$out"
