# Sourced by scripts/test.sh and .ci/run: `phase NAME COMMAND...` runs COMMAND and, when
# ZERMELO_PHASE_LOG names a file, appends "NAME SECONDS EXIT" to it; `ccache_phase NAME
# COMMAND...` does the same and also records the ccache hits and misses of that command.
phase() {
  local name=$1
  shift
  local start end status=0
  start=$(date +%s.%N)
  "$@" || status=$?
  end=$(date +%s.%N)
  if [[ -n "${ZERMELO_PHASE_LOG:-}" ]]; then
    echo "$name $(awk -v a="$start" -v b="$end" 'BEGIN {printf "%.1f", b - a}') $status" \
      >>"$ZERMELO_PHASE_LOG"
  fi
  return "$status"
}

ccache_counters() {  # prints "HITS MISSES" since the last zeroing
  command -v ccache >/dev/null || { echo "0 0"; return; }
  ccache --print-stats 2>/dev/null | awk '
    $1 == "direct_cache_hit" || $1 == "preprocessed_cache_hit" {hits += $2}
    $1 == "cache_miss" || $1 == "recache" {misses += $2}
    END {print hits + 0, misses + 0}'
}

ccache_phase() {
  local name=$1
  shift
  command -v ccache >/dev/null && ccache --zero-stats >/dev/null
  local status=0
  phase "$name" "$@" || status=$?
  if [[ -n "${ZERMELO_PHASE_LOG:-}" ]]; then
    echo "$name-ccache $(ccache_counters)" >>"$ZERMELO_PHASE_LOG.cache"
  fi
  return "$status"
}
