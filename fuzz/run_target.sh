#!/usr/bin/env bash
# Runs one libFuzzer target and sums it up in one line.
#   bash fuzz/run_target.sh [--fresh] [--name NAME] EXE WORK_DIR [LIBFUZZER_FLAG...] -- SEED_DIR...
# The seed folders (fuzz/corpus/NAME, and any others) are only read: inputs libFuzzer finds go to
# WORK_DIR/corpus, which a later run starts from, and crash, leak, timeout and out-of-memory
# inputs to WORK_DIR/findings/; --fresh empties WORK_DIR/corpus first (the ctests: with -seed
# and -runs the run is then the same every time). Prints
#   NAME  EXECUTIONS execs  cov: C  ft: F  crashes: K  (SECONDS s)
# from libFuzzer's final statistics, and exits non-zero when the run found a crash (the log, with
# the stack, stays in WORK_DIR/log).
set -uo pipefail
fresh=0
name=
[[ ${1:-} == --fresh ]] && { fresh=1; shift; }
[[ ${1:-} == --name ]] && { name=$2; shift 2; }  # the line's name (default: EXE's, less _fuzz)
exe=$1
work=$2
shift 2
flags=()
while [[ $# -gt 0 && $1 != -- ]]; do flags+=("$1"); shift; done
[[ $# -gt 0 ]] && shift
seeds=()
for dir in "$@"; do [[ -d $dir ]] && seeds+=("$dir"); done
[[ -n $name ]] || name=$(basename "$exe" _fuzz)
[[ $fresh == 1 ]] && rm -rf "$work/corpus"
mkdir -p "$work/corpus" "$work/findings"
count_findings() { find "$work/findings" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l; }
findings_before=$(count_findings)
start=$(date +%s)
export LSAN_OPTIONS="suppressions=$(dirname "$0")/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
"$exe" -print_final_stats=1 -timeout=30 -artifact_prefix="$work/findings/" "${flags[@]}" \
  "$work/corpus" "${seeds[@]}" >"$work/log" 2>&1
status=$?
seconds=$(($(date +%s) - start))
execs=$(awk -F': *' '/^stat::number_of_executed_units/ {print $2}' "$work/log" | tail -1)
# -fork mode prints no final statistics: its last "#N: cov: C ft: F ..." line counts them.
[[ -n $execs ]] || execs=$(grep -Eo '^#[0-9]+' "$work/log" | tail -1 | tr -d '#')
# The last status line ("#N DONE cov: C ft: F ...", or INITED/NEW/pulse when cut short).
cov=$(grep -Eo 'cov: [0-9]+' "$work/log" | tail -1 | cut -d' ' -f2)
ft=$(grep -Eo 'ft: [0-9]+' "$work/log" | tail -1 | cut -d' ' -f2)
# Crash, leak, timeout and out-of-memory inputs this run wrote (-fork mode keeps going after one;
# slow-unit-* files are only slow).
crashes=$(($(count_findings) - findings_before))
printf '%-20s %10s execs  cov: %-6s ft: %-7s crashes: %s  (%s s)\n' "$name" "${execs:-?}" \
  "${cov:-?}" "${ft:-?}" "$crashes" "$seconds"
if [[ $status -ne 0 || $crashes -ne 0 ]]; then
  grep -E '^==[0-9]+==ERROR|SUMMARY:|property does not hold|^    #[0-9] |Test unit written|runtime error' \
    "$work/log" | head -40
  echo "$name: crash (exit $status); log: $work/log" >&2
  exit 1
fi
