#!/usr/bin/env bash
# Fuzzes every parser of outside input with libFuzzer (fuzz/): SECONDS each (default 60), one
# target after another, and prints per target the executions, libFuzzer's coverage (cov: edges,
# ft: features) and the crashes; exits non-zero when any target crashed.
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]      e.g. bash scripts/fuzz.sh 600 goto_list
# Builds the fuzz preset (clang, ASan + UBSan + libFuzzer) first. Each target starts from its
# seed corpus (fuzz/corpus/TARGET, only read) and from what earlier runs found
# (build/fuzz/fuzz-runs/TARGET/corpus); netcdf_forecast also from tests/data's CDL files as .nc,
# inputs of at most 32 KiB (each execution parses the whole input: the real files, 0.4 to 3.5 MB,
# made it a few executions a second); netcdf_real is the same target over the five real
# forecasts in ../shared/data/ocean, whole, for a tenth of SECONDS (at least 60 s). goto_list also
# starts from ../shared/data/slocum. Crash inputs land in build/fuzz/fuzz-runs/TARGET/findings/,
# with the log beside them.
#   ZERMELO_FUZZ_FLAGS="-runs=1000000 ..."   more libFuzzer flags for every target
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/ci_env.sh
seconds=${1:-60}
shift || true
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(netcdf_forecast netcdf_real bathymetry goto_list webb_ddmm rfc3339
  cf_time client_time_text server_config request_conversion)

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz >/dev/null  # the fuzz targets only
build=build/fuzz
shared=$(cd .. && pwd)/shared/data
read -ra extra_flags <<<"${ZERMELO_FUZZ_FLAGS:-}"

failed=0
for target in "${targets[@]}"; do
  exe=$build/fuzz/${target}_fuzz
  seeds=(fuzz/corpus/"$target")
  flags=(-max_total_time="$seconds")
  case $target in
    netcdf_forecast | bathymetry)
      seeds+=("$build/fuzz/seeds/netcdf_forecast")
      flags+=(-max_len=32768)  # the corpus's netCDF-4 files (23 KB) whole, mutations small
      ;;
    netcdf_real)
      exe=$build/fuzz/netcdf_forecast_fuzz
      seeds=("$shared/ocean")
      flags=(-max_total_time=$((seconds / 10 > 60 ? seconds / 10 : 60)) -max_len=4000000)
      ;;
    goto_list) seeds+=("$shared/slocum") ;;
  esac
  [[ -x $exe ]] || { echo "fuzz.sh: no target '$target' ($exe)" >&2; exit 2; }
  bash fuzz/run_target.sh --name "$target" "$exe" "$build/fuzz-runs/$target" "${flags[@]}" \
    "${extra_flags[@]}" -- "${seeds[@]}" || failed=1
done
exit "$failed"
