#!/usr/bin/env bash
# Sets up everything, builds the release binaries and plans the public meandering-jet missions of
# DESIGN.md with zermelo-plan, printing each plan. (A later issue turns this into the
# server-and-client demo.)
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
