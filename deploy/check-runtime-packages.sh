#!/usr/bin/env bash
# Whether deploy/Dockerfile's runtime stage installs the Debian package of every library the
# given programs link directly (their ELF NEEDED entries, resolved by the host's loader and
# looked up with dpkg -S). A library added to the build without its runtime package in the image
# fails here, in the ordinary test run, before anyone builds the image (deploy/test-container.sh
# checks the same inside the built image).
#   check-runtime-packages.sh DOCKERFILE PROGRAM...
set -euo pipefail
dockerfile=$1
shift
for tool in readelf ldd dpkg; do
  command -v "$tool" >/dev/null || { echo "SKIPPED: $tool is missing"; exit 77; }
done
listed=$(sed -n '/apt-get install/,/rm -rf/p' "$dockerfile" | tr ' \\' '\n\n' |
  grep -E '^lib[a-z0-9.+-]+$' | sort -u)
status=0
declare -A owner_of
for program in "$@"; do
  ldd_out=$(ldd "$program")
  for so in $(readelf -d "$program" | awk '/NEEDED/ {gsub(/[][]/, "", $5); print $5}'); do
    path=$(awk -v so="$so" '$1 == so {print $3; exit}' <<<"$ldd_out")
    if [[ -z "$path" || "$path" == "not" ]]; then
      echo "$(basename "$program"): $so is not found by the loader"
      status=1
      continue
    fi
    lib=$(readlink -f "$path")
    owner=$(dpkg -S "$lib" 2>/dev/null || dpkg -S "${lib#/usr}" 2>/dev/null || echo "NONE:")
    owner=${owner%%:*}
    owner_of[$so]=$owner
    if ! grep -qx "$owner" <<<"$listed"; then
      echo "$(basename "$program") links $so ($lib, package $owner): not in $dockerfile's runtime list"
      status=1
    fi
  done
done
echo "${#owner_of[@]} libraries linked directly by $# programs; packages:" \
  "$(printf '%s\n' "${owner_of[@]}" | sort -u | tr '\n' ' ')"
exit "$status"
