#!/usr/bin/env bash
# The real container test: builds deploy/Dockerfile as it is and drives the server inside it.
#   bash deploy/test-container.sh [FORECAST_DIR]      (as root; default ../shared/data/ocean)
#   ZERMELO_CONTAINER_TEST=1 bash .ci/run             (the same, as CI's last phase)
#
# No registry is reachable here and there is no docker daemon, so:
#  1. installs Debian's mmdebstrap, podman and buildah where missing;
#  2. bootstraps a base like debian:bookworm-slim from Debian's packages (mmdebstrap, minbase,
#     merged /usr, no docs, man pages or locales) and `podman import`s it as
#     docker.io/library/debian:bookworm-slim, the name buildah gives `FROM debian:bookworm-slim`
#     (kept in the local image store: later runs skip this; ZERMELO_CONTAINER_REBASE=1 redoes it);
#  3. `buildah bud --isolation chroot --layers --format docker` the Dockerfile (the builder's
#     ccache is a cache mount, so a rebuild compiles only what changed);
#  4. checks the image: its size (aim: at most 200 MB), non-root user, ports, HEALTHCHECK, every
#     library of the four programs found, no compiler or headers, the runtime package list
#     against the libraries the programs link;
#  5. runs zermelo-server in it with `buildah run --isolation chroot -v FORECASTS:/data/forecasts:ro`
#     (the host's loopback is shared) and drives it with the host's zermelo CLI: health SERVING,
#     the forecasts listed from the mount, a jet plan and an RTOFS plan; the image's HEALTHCHECK
#     command and zermelo-plan inside the image; SIGTERM stops the server with exit 0; then checks
#     that the server wrote nothing into the container's filesystem (a read-only root is fine).
# Prints each step's wall seconds (and logs them as phases under .ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

forecasts=$(cd "${1:-../shared/data/ocean}" && pwd)
image=localhost/zermelo:test
base=docker.io/library/debian:bookworm-slim
work=$(mktemp -d /tmp/zermelo-container-test.XXXXXX)
ctr=""
server_pid=""
# `timed NAME FUNCTION`: runs it (errexit stays on inside, unlike under `cmd || ...`), prints
# and keeps its wall seconds, and under .ci/run logs it as a phase (a failing one from the trap).
timings=()
current_phase=""
current_start=""
seconds() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}'; }
log_phase() {
  if [[ -n "${ZERMELO_PHASE_LOG:-}" ]]; then echo "$1 $2 $3" >>"$ZERMELO_PHASE_LOG"; fi
}
timed() {
  current_phase=$1
  current_start=$(date +%s.%N)
  "${@:2}"
  local took
  took=$(seconds "$current_start")
  timings+=("$1 $took s")
  log_phase "$1" "$took" 0
  current_phase=""
}
cleanup() {
  local status=$?
  if [[ $status -ne 0 && -n "$current_phase" ]]; then
    log_phase "$current_phase" "$(seconds "$current_start")" "$status"
  fi
  if [[ -n "$server_pid" ]] && kill -0 "$server_pid" 2>/dev/null; then
    kill -TERM "$server_pid" 2>/dev/null || true
    wait "$server_pid" 2>/dev/null || true
  fi
  [[ -n "$ctr" ]] && buildah rm "$ctr" >/dev/null 2>&1 || true
  if [[ $status -ne 0 ]]; then
    echo "container test: FAILED (exit $status); files in $work" >&2
  else
    rm -rf "$work"
  fi
  exit "$status"
}
trap cleanup EXIT
fail() {
  echo "container test: $*" >&2
  exit 1
}
[[ $(id -u) -eq 0 ]] || fail "needs root (buildah --isolation chroot, mmdebstrap)"
[[ -f "$forecasts/wa_RTOFS_global.nc" ]] || fail "no wa_RTOFS_global.nc in $forecasts"

# --- 1. tools ---
tools() {
  local missing=()
  command -v mmdebstrap >/dev/null || missing+=(mmdebstrap)
  command -v podman >/dev/null || missing+=(podman)
  command -v buildah >/dev/null || missing+=(buildah)
  if [[ ${#missing[@]} -gt 0 ]]; then
    echo "installing ${missing[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      "${missing[@]}" uidmap >/dev/null
  fi
}
timed container-tools tools

# --- 2. the base image ---
bootstrap_base() {
  if [[ "${ZERMELO_CONTAINER_REBASE:-0}" != 1 ]] && podman image exists "$base"; then
    echo "base image $base: present ($(podman image inspect --format '{{.Id}}' "$base" | cut -c1-12))"
    return
  fi
  echo "bootstrapping $base with mmdebstrap (minbase, bookworm + updates + security)"
  # The host's apt settings that matter for reaching its mirror go into the image as well.
  mmdebstrap --variant=minbase --mode=root --format=tar \
    --hook-dir=/usr/share/mmdebstrap/hooks/merged-usr \
    --aptopt='Acquire::Check-Valid-Until "false"' \
    --dpkgopt='path-exclude=/usr/share/man/*' --dpkgopt='path-exclude=/usr/share/doc/*' \
    --dpkgopt='path-include=/usr/share/doc/*/copyright' \
    --dpkgopt='path-exclude=/usr/share/locale/*' --dpkgopt='path-exclude=/usr/share/info/*' \
    bookworm "$work/base.tar" \
    "deb http://deb.debian.org/debian bookworm main" \
    "deb http://deb.debian.org/debian bookworm-updates main" \
    "deb http://deb.debian.org/debian-security bookworm-security main" >"$work/mmdebstrap.log" 2>&1 ||
    { tail -20 "$work/mmdebstrap.log"; return 1; }
  podman import --change 'CMD ["bash"]' \
    --change 'ENV PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin' \
    "$work/base.tar" "$base" >/dev/null
  rm -f "$work/base.tar"
}
timed container-base bootstrap_base
# buildah must resolve the Dockerfile's short name to this very image, with no pull.
resolved=$(buildah inspect --type image --format '{{.FromImageID}}' debian:bookworm-slim)
[[ "$resolved" == "$(podman image inspect --format '{{.Id}}' "$base")" ]] ||
  fail "buildah resolves debian:bookworm-slim to $resolved, not $base"

# --- the host's CLI (built by the ci preset, as .ci/run's test group does) ---
cli="${ZERMELO_CLI:-$root/build/ci/client/zermelo}"
if [[ ! -x "$cli" ]]; then
  source scripts/lib/ci_env.sh
  cmake --preset ci >/dev/null
  cmake --build --preset ci --target zermelo
fi

# --- 3. the image ---
build() {
  buildah bud --isolation chroot --pull=never --layers --format docker \
    -f deploy/Dockerfile -t "$image" . >"$work/build.log" 2>&1 ||
    { tail -40 "$work/build.log"; return 1; }
  grep -E '^\[[0-9]+/[0-9]+\] (Building|Linking)|cache hit|[Hh]its|[Mm]isses' "$work/build.log" |
    tail -4 || true
}
timed container-build build

test_image() {
  local inspect size_mb
  inspect=$(podman image inspect "$image")
  size_mb=$(python3 -c 'import json, sys; print(json.load(sys.stdin)[0]["Size"])' <<<"$inspect")
  size_mb=$(awk -v b="$size_mb" 'BEGIN {printf "%.1f", b / 1e6}')
  echo "image $image: $size_mb MB (aim: at most 200 MB)"
  echo "$inspect" >"$work/inspect.json"
  python3 - "$size_mb" "$work/inspect.json" <<'EOF'
import json, sys
image = json.load(open(sys.argv[2]))[0]
config = image["Config"]
problems = []
if config.get("User") != "10001:10001":
    problems.append(f"user is {config.get('User')!r}, not 10001:10001")
ports = set(config.get("ExposedPorts", {}))
if ports != {"50051/tcp", "50052/tcp", "9464/tcp"}:
    problems.append(f"exposed ports {sorted(ports)}")
health = image.get("Healthcheck") or config.get("Healthcheck") or {}
if "zermelo health" not in " ".join(health.get("Test", [])):
    problems.append(f"no HEALTHCHECK through zermelo health: {health}")
if config.get("Entrypoint") != ["zermelo-server"]:
    problems.append(f"entrypoint {config.get('Entrypoint')}")
env = dict(e.split("=", 1) for e in config.get("Env", []))
if env.get("ZERMELO_FORECAST_DIR") != "/data/forecasts":
    problems.append("ZERMELO_FORECAST_DIR is not /data/forecasts")
if float(sys.argv[1]) > 200:
    print(f"warning: the image is {sys.argv[1]} MB, over the 200 MB aim")
if problems:
    sys.exit("image config: " + "; ".join(problems))
print("image config: user 10001:10001, ports 50051 50052 9464, HEALTHCHECK zermelo health")
EOF
  ctr=$(buildah from --pull-never "$image")
  # The libraries the programs link directly (their ELF NEEDED entries, read on the host: the
  # image has no binutils), and the Debian package of each, looked up inside the image.
  local merged needed
  merged=$(buildah mount "$ctr")
  needed=$(for program in zermelo-server zermelo zermelo-plan zermelo-netcdf-probe; do
    readelf -d "$merged/usr/local/bin/$program" | awk '/NEEDED/ {gsub(/[][]/, "", $5); print $5}'
  done | sort -u | tr '\n' ' ')
  buildah umount "$ctr" >/dev/null
  buildah run --isolation chroot -e NEEDED="$needed" "$ctr" -- sh -c '
    set -e
    ldd /usr/local/bin/zermelo-server /usr/local/bin/zermelo /usr/local/bin/zermelo-plan \
      /usr/local/bin/zermelo-netcdf-probe >/tmp/ldd
    if grep "not found" /tmp/ldd >&2; then exit 1; fi
    for tool in cc gcc g++ c++ clang cmake ld as make; do
      if command -v "$tool" >/dev/null; then echo "a build tool in the image: $tool" >&2; exit 1; fi
    done
    headers=$(find /usr/include -name "*.h" 2>/dev/null | wc -l)
    if [ "$headers" -ne 0 ]; then echo "$headers headers in /usr/include" >&2; exit 1; fi
    for so in $NEEDED; do
      lib=$(readlink -f "$(awk -v so="$so" "\$1 == so {print \$3; exit}" /tmp/ldd)")
      owner=$(dpkg -S "$lib" 2>/dev/null || dpkg -S "${lib#/usr}" 2>/dev/null || echo "NONE:")
      echo "$so ${owner%%:*}"
    done
    rm /tmp/ldd' >"$work/needed"
  local listed missing
  listed=$(sed -n '/apt-get install/,/rm -rf/p' deploy/Dockerfile | tr ' \\' '\n\n' |
    grep -E '^lib[a-z0-9.+-]+$' | sort -u)
  missing=$(awk '{print $2}' "$work/needed" | sort -u | comm -23 - <(echo "$listed"))
  [[ -z "$missing" ]] || fail "packages of linked libraries not in the Dockerfile's list: $missing"
  echo "libraries: $(wc -l <"$work/needed") linked directly, all found, each one's package" \
    "($(awk '{print $2}' "$work/needed" | sort -u | tr '\n' ' ' | sed 's/ $//')) in the" \
    "Dockerfile's list; no compiler, no headers"
}
timed container-image test_image

# --- 5. the server in the container, driven from the host ---
descendant() {  # descendant PID NAME: the process called NAME under PID
  local pid
  for pid in $(pgrep -P "$1"); do
    if [[ "$(cat "/proc/$pid/comm" 2>/dev/null)" == "$2" ]]; then echo "$pid"; return; fi
    descendant "$pid" "$2" && return
  done
  return 1
}

run_server() {
  # Port 0: the server picks a free port on the shared loopback and prints it on stdout.
  buildah run --isolation chroot -v "$forecasts:/data/forecasts:ro" \
    --mount type=tmpfs,destination=/tmp \
    -e ZERMELO_LISTEN=127.0.0.1:0 -e ZERMELO_PRELOAD=wa_RTOFS_global \
    "$ctr" -- zermelo-server >"$work/server.out" 2>"$work/server.log" &
  server_pid=$!
  for _ in $(seq 600); do
    grep -q 'listening on' "$work/server.out" 2>/dev/null && break
    kill -0 "$server_pid" 2>/dev/null || { cat "$work/server.log"; fail "the server exited at start"; }
    sleep 0.1
  done
  local address
  address=$(awk '/listening on/ {print $NF}' "$work/server.out")
  [[ -n "$address" ]] || fail "the server printed no address"
  local pid
  pid=$(descendant "$server_pid" zermelo-server) || fail "no zermelo-server process under buildah run"
  local uid
  uid=$(awk '/^Uid:/ {print $2}' "/proc/$pid/status")
  [[ "$uid" == 10001 ]] || fail "the server runs as uid $uid, not 10001"
  echo "server in the container: pid $pid, uid $uid, $address"
  z() { "$cli" "$1" --server "$address" "${@:2}"; }

  for _ in $(seq 300); do z health --quiet >/dev/null 2>&1 && break; sleep 0.2; done
  local health
  health=$(z health) || true
  [[ "$health" == SERVING ]] || fail "health: $health"
  echo "health: $health"

  z forecasts --json >"$work/forecasts.json"
  python3 - "$work/forecasts.json" "$forecasts" <<'EOF'
import json, os, sys
listed = json.load(open(sys.argv[1]))
text = json.dumps(listed)
files = sorted(f[:-3] for f in os.listdir(sys.argv[2]) if f.endswith(".nc"))
missing = [f for f in files if f'"{f}"' not in text]
if missing or '"jet"' not in text:
    sys.exit(f"forecasts: {missing} (and jet) not listed: {text[:500]}")
print(f"forecasts: jet and the {len(files)} files of the mount: {', '.join(files)}")
EOF

  z plan --forecast jet --start 1.2,-2 --goal 8.8,2 --speed 0.5 --grid-m 0.4 --quiet --json \
    >"$work/jet.json"
  z plan --forecast wa_RTOFS_global --start=-125.0,48.0 --goal=-124.3,48.3 \
    --depart 2024-10-29T00:00:00Z --speed 0.3 --grid-m 2000 --quiet --json >"$work/rtofs.json"
  python3 - "$work/jet.json" "$work/rtofs.json" <<'EOF'
import json, sys
for path, name in ((sys.argv[1], "jet P1"), (sys.argv[2], "RTOFS into Juan de Fuca")):
    result = json.load(open(path))["result"]
    if result.get("outcome") != "OUTCOME_REACHED":
        sys.exit(f"{name}: {json.dumps(result)[:400]}")
    plan = result.get("plan", {})
    print(f"plan {name}: OUTCOME_REACHED, {len(plan.get('waypoints', []))} waypoints, "
          f"travel time {json.dumps(plan.get('travel_time'))}")
EOF

  # The image's own HEALTHCHECK command, and zermelo-plan, inside the running container.
  local -a check
  mapfile -d '' check < <(python3 -c 'import json, sys
test = json.load(open(sys.argv[1]))[0]["Healthcheck"]["Test"]
assert test[0] == "CMD", test
sys.stdout.write("".join(a + "\0" for a in test[1:]))' "$work/inspect.json")
  [[ ${#check[@]} -gt 0 ]] || fail "no HEALTHCHECK command in the image"
  buildah run --isolation chroot -e ZERMELO_HEALTHCHECK_ADDRESS="$address" "$ctr" -- "${check[@]}" ||
    fail "the image's HEALTHCHECK (${check[*]}) failed inside the container"
  echo "the image's HEALTHCHECK inside the container, at $address: exit 0"
  buildah run --isolation chroot -v "$forecasts:/data/forecasts:ro" --mount type=tmpfs,destination=/tmp \
    "$ctr" -- zermelo-plan --forecast /data/forecasts/wa_RTOFS_global.nc --start=-125.0,48.0 \
    --goal=-124.3,48.3 --depart 2024-10-29T00:00:00Z --speed 0.3 --grid-m 4000 --json \
    >"$work/plan-cli.json" || fail "zermelo-plan in the container failed"
  grep -q '"OUTCOME_REACHED"' "$work/plan-cli.json" || fail "zermelo-plan in the container: not reached"
  echo "zermelo-plan inside the container: RTOFS reached"

  kill -TERM "$pid"
  local status=0
  wait "$server_pid" || status=$?
  server_pid=""
  grep -q 'stopped' "$work/server.log" || { cat "$work/server.log"; fail "no 'stopped' line"; }
  [[ $status -eq 0 ]] || { tail -5 "$work/server.log"; fail "SIGTERM: the server exited $status"; }
  echo "SIGTERM: exit 0 ($(grep -o 'stopped.*' "$work/server.log" | tail -1))"
  grep -E 'preloaded|serving|signal' "$work/server.log" | sed 's/^/  log: /'
}

read_only_root() {
  # Whatever the runs wrote to the container's root filesystem is in its overlay's upper layer;
  # the tmpfs at /tmp and the forecast mount are not. buildah itself leaves the files it binds
  # for a run (hosts, resolv.conf, hostname, .containerenv) and the mount points.
  local merged upper
  merged=$(buildah mount "$ctr")
  upper="${merged%/merged}/diff"
  [[ -d "$upper" ]] || fail "no overlay upper layer at $upper"
  find "$upper" -mindepth 1 \( -type f -o -type l \) -printf '/%P\n' |
    grep -vE '^/(etc/(hosts|resolv\.conf|hostname)|run/\.containerenv)$' >"$work/written" || true
  buildah umount "$ctr" >/dev/null
  if [[ -s "$work/written" ]]; then
    cat "$work/written"
    fail "the programs wrote into the container's root filesystem"
  fi
  echo "root filesystem: nothing written by the programs (a read-only root is fine)"
}

test_server() {
  run_server
  read_only_root
}
timed container-test test_server
echo "container test: passed; wall seconds: ${timings[*]}"
