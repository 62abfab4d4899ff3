# Sourced by scripts/test.sh and .ci/run: where the build caches live and how they are keyed.
# The caches sit outside the clone, so that a fresh clone in another folder (as CI makes) hits
# what an earlier clone stored; they only ever save time (see README, "CI").
#   ZERMELO_CACHE_DIR      the caches' folder (default ~/.cache/zermelo)
#   ZERMELO_CI_NO_CACHE=1  the cold path: nothing is read from a cache (everything compiles and
#                          every translation unit is linted), and the results refresh the caches
zermelo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
export ZERMELO_CACHE_DIR="${ZERMELO_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/zermelo}"
export CCACHE_DIR="${CCACHE_DIR:-$ZERMELO_CACHE_DIR/ccache}"
# Paths below the clone become relative in ccache's key, and the working directory (only in the
# debug info's DW_AT_comp_dir) is not hashed: the same source compiles to one entry in any clone.
export CCACHE_BASEDIR="$zermelo_root"
export CCACHE_NOHASHDIR=1
# The compiler is identified by its size and mtime (ccache's default), which a package upgrade
# changes; ccache checks each entry's own checksum and compiles again on a corrupt one.
export CCACHE_COMPILERCHECK=mtime
export CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-8G}"
export ZERMELO_TIDY_CACHE_DIR="${ZERMELO_TIDY_CACHE_DIR:-$ZERMELO_CACHE_DIR/tidy}"
if [[ "${ZERMELO_CI_NO_CACHE:-0}" == 1 ]]; then
  export CCACHE_RECACHE=1
  export ZERMELO_TIDY_CACHE_MODE=recache
else
  export ZERMELO_TIDY_CACHE_MODE="${ZERMELO_TIDY_CACHE_MODE:-use}"
fi
