#!/usr/bin/env bash
# Fuzzes every parser of outside input with libFuzzer (fuzz/): SECONDS each (default 60), one
# target after another, and prints per target the executions, libFuzzer's coverage (cov: edges,
# ft: features) and the crashes; exits non-zero when any target crashed.
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]      e.g. bash scripts/fuzz.sh 600 goto_list
# Builds the fuzz preset (clang, ASan + UBSan + libFuzzer) first. Each target starts from its
# seed corpus (fuzz/corpus/TARGET, only read) and from what earlier runs found
# (build/fuzz/fuzz-runs/TARGET/corpus); netcdf_forecast also from tests/data's CDL files as .nc
# and the real forecasts in ../shared/data/ocean, goto_list from ../shared/data/slocum. Crash
# inputs land in build/fuzz/fuzz-runs/TARGET/findings/, with the log beside them.
#   ZERMELO_FUZZ_FLAGS="-jobs=2 ..."   more libFuzzer flags for every target
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/ci_env.sh
seconds=${1:-60}
shift || true
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(netcdf_forecast goto_list webb_ddmm rfc3339 cf_time
  client_time_text server_config request_conversion)

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz >/dev/null  # the fuzz targets only
build=build/fuzz
shared=$(cd .. && pwd)/shared/data
read -ra extra_flags <<<"${ZERMELO_FUZZ_FLAGS:-}"

failed=0
for target in "${targets[@]}"; do
  exe=$build/fuzz/${target}_fuzz
  [[ -x $exe ]] || { echo "fuzz.sh: no target '$target' ($exe)" >&2; exit 2; }
  seeds=(fuzz/corpus/"$target")
  flags=(-max_total_time="$seconds")
  case $target in
    netcdf_forecast)
      seeds+=("$build/fuzz/seeds/netcdf_forecast" "$shared/ocean")
      flags+=(-max_len=4000000)  # the real files whole (up to 3.5 MB)
      ;;
    goto_list) seeds+=("$shared/slocum") ;;
  esac
  bash fuzz/run_target.sh "$exe" "$build/fuzz-runs/$target" "${flags[@]}" "${extra_flags[@]}" \
    -- "${seeds[@]}" || failed=1
done
exit "$failed"
