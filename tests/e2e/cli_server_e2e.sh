#!/usr/bin/env bash
# End to end: the real zermelo-server on a free loopback port, driven by the real zermelo CLI.
# Checks exit codes (0 ok, 2 bad input, 3 unavailable, 4 unreachable), the waypoint table, the
# files written, --json, and a clean exit on SIGTERM.
# Usage: cli_server_e2e.sh SERVER CLIENT OCEAN_DIR SLOCUM_DIR WORK_DIR
set -uo pipefail
server_bin=$1 client_bin=$2 ocean=$3 slocum=$4 work=$5
# The forecast missions' graph spacing: the sanitizer build (10 to 30 times slower) sets 8000.
grid_m=${ZERMELO_E2E_GRID_M:-4000}
rm -rf "$work" && mkdir -p "$work"
failures=0
check() {  # check NAME EXPECTED_RC ACTUAL_RC
  if [[ "$3" -ne "$2" ]]; then
    echo "FAIL: $1: exit code $3, expected $2"
    failures=$((failures + 1))
  else
    echo "ok: $1"
  fi
}
contains() {  # contains NAME FILE TEXT
  if grep -q -- "$3" "$2"; then echo "ok: $1"; else
    echo "FAIL: $1: '$3' not in $2:"; cat "$2"; failures=$((failures + 1)); fi
}

start_server() {  # start_server NAME FLAGS...: sets server_pid and address
  local name=$1
  shift
  "$server_bin" --listen 127.0.0.1:0 --log-level warn "$@" >"$work/$name.out" 2>"$work/$name.err" &
  server_pid=$!
  trap 'kill -9 $server_pid 2>/dev/null' EXIT
  for _ in $(seq 600); do  # up to 60 s: a sanitizer build on a slow machine starts slowly
    grep -q 'listening on' "$work/$name.out" 2>/dev/null && break
    kill -0 "$server_pid" 2>/dev/null || break
    sleep 0.1
  done
  address=$(awk '/listening on/ {print $NF}' "$work/$name.out")
  [[ -n "$address" ]] || { echo "FAIL: the server did not start"; cat "$work/$name.err"; exit 1; }
}
z() {  # z SUBCOMMAND FLAGS...: the flags follow the subcommand
  local command=$1
  shift
  "$client_bin" "$command" --server "$address" "$@"
}

args=()
[[ -d "$ocean" ]] && args+=(--forecast-dir "$ocean")
start_server server "${args[@]}"

z health >"$work/health.txt"
check "health" 0 $?
contains "health says SERVING" "$work/health.txt" SERVING

z forecasts >"$work/forecasts.txt"
check "forecasts" 0 $?
contains "forecasts lists the jet" "$work/forecasts.txt" jet

z plan --forecast jet --start 1.2,-2 --goal 8.8,2 --speed 0.5 --svg "$work/jet.svg" \
  >"$work/jet.txt" 2>"$work/jet.err"
check "plan the jet" 0 $?
contains "the table has an ETA" "$work/jet.txt" "ETA t="
contains "the SVG map was written" "$work/jet.svg" "<svg"

z plan --forecast jet --start 1.2,-2 --goal 8.8,2 --speed 0.5 --json --quiet >"$work/jet.json"
check "plan --json" 0 $?
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['result']['outcome']=='OUTCOME_REACHED'" \
  "$work/jet.json"
check "the JSON parses and says reached" 0 $?

z plan --forecast jet --start 1.2,-2 --goal 8.8,2 --speed 0.05 --quiet >"$work/slow.txt"
check "too slow for the jet: no feasible route" 4 $?

z plan --forecast jet --start nan,-2 --goal 8.8,2 --quiet 2>"$work/nan.err"
check "NaN start: bad input" 2 $?
contains "the error names the flag" "$work/nan.err" "start"

z plan --forecast atlantis --start 1,1 --goal 2,2 --quiet 2>"$work/unknown.err"
check "unknown forecast: bad input" 2 $?

z plan --forecast jet --start 1.2,-2 --goal 8.8,2 --grid-m 0.0005 --quiet 2>"$work/big.err"
check "oversize grid: bad input" 2 $?
contains "the server names the limit" "$work/big.err" "INVALID_ARGUMENT"

if [[ -d "$ocean" ]]; then
  z plan --forecast wa_RTOFS_global --start=-125.0,48.0 --goal=-124.3,48.3 \
    --depart 2024-10-29T00:00:00Z --speed 0.3 --grid-m "$grid_m" -o "$work/goto_l10.ma" \
    --geojson "$work/rtofs.geojson" --quiet >"$work/rtofs.txt"
  check "plan through RTOFS" 0 $?
  contains "the goto file is a Slocum list" "$work/goto_l10.ma" "<start:waypoints>"
  contains "the GeoJSON has the route" "$work/rtofs.geojson" "LineString"
  z plan --forecast WCOFS_subset --start=-124.3,44.7 --goals-file "$slocum/goto_l90.ma" \
    --beyond-forecast hold-last --grid-m "$grid_m" --quiet >"$work/l90.txt"
  check "goto_l90.ma re-planned through WCOFS" 0 $?
  contains "the forecast's end is a warning" "$work/l90.txt" "warning: the forecast ends"
  z plan --forecast ../ocean/wa_RTOFS_global --start=-125.0,48.0 --goal=-124.3,48.3 --quiet \
    2>"$work/path.err"
  check "a path as forecast id: bad input" 2 $?
fi

kill -TERM "$server_pid"
wait "$server_pid"
check "the server exits cleanly on SIGTERM" 0 $?
trap - EXIT

z health >/dev/null 2>&1
check "a stopped server: unavailable" 3 $?

# SIGTERM with a plan running: the grace period passes, the plan is cancelled, the server exits.
start_server busy --grace-period 0.5
z plan --forecast jet --start 1.2,-2 --goal 8.8,2 --speed 0.5 --grid-m 0.02 --method tve \
  --path graph >"$work/busy.txt" 2>"$work/busy.err" &
client_pid=$!
for _ in $(seq 100); do grep -q searching "$work/busy.err" 2>/dev/null && break; sleep 0.1; done
started=$(date +%s%N)
kill -TERM "$server_pid"
wait "$server_pid"
check "SIGTERM with a plan running: clean exit" 0 $?
trap - EXIT
stopped_ms=$((($(date +%s%N) - started) / 1000000))
echo "   the server stopped ${stopped_ms} ms after SIGTERM (grace period 500 ms)"
wait "$client_pid"
rc=$?
[[ $rc -eq 5 || $rc -eq 3 ]] && echo "ok: the running plan was stopped (exit $rc)" ||
  { echo "FAIL: the running plan's client exited $rc"; cat "$work/busy.err"; failures=$((failures + 1)); }

# TLS with a bearer token: the right token is served, a missing or wrong one is refused.
if command -v openssl >/dev/null; then
  openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 2 \
    -subj /CN=localhost -addext subjectAltName=DNS:localhost -keyout "$work/server.key" \
    -out "$work/server.crt" >/dev/null 2>&1
  echo "e2e-token-$RANDOM$RANDOM" >"$work/tokens"
  echo "not-the-token" >"$work/wrong-token"
  start_server tls --tls-cert "$work/server.crt" --tls-key "$work/server.key" \
    --token-file "$work/tokens"
  tls=(--tls --ca "$work/server.crt" --tls-name localhost)
  z forecasts "${tls[@]}" --token-file "$work/tokens" >/dev/null
  check "TLS with the right token" 0 $?
  z forecasts "${tls[@]}" >/dev/null 2>"$work/notoken.err"
  check "TLS without a token: refused" 5 $?
  contains "refused as unauthenticated" "$work/notoken.err" UNAUTHENTICATED
  z forecasts "${tls[@]}" --token-file "$work/wrong-token" >/dev/null 2>&1
  check "TLS with a wrong token: refused" 5 $?
  z forecasts --token-file "$work/tokens" >/dev/null 2>"$work/plaintext-token.err"
  check "a token without --tls: refused before any call" 2 $?
  contains "the refusal names --tls" "$work/plaintext-token.err" "only over TLS"
  # The list waits for a ready server up to its deadline (waitForReady): a short one here.
  z forecasts --timeout 3s >/dev/null 2>&1
  check "plaintext to a TLS server: unavailable" 3 $?
  kill -TERM "$server_pid"
  wait "$server_pid"
  trap - EXIT
else
  echo "skipped: TLS checks (no openssl command)"
fi

[[ $failures -eq 0 ]] || { echo "$failures check(s) failed"; exit 1; }
echo "all checks passed"
