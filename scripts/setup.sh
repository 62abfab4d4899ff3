#!/usr/bin/env bash
# Installs everything Zermelo needs to build, test and run, from Debian's packages only.
# Safe to run again: apt-get skips what is already installed.
#   bash scripts/setup.sh               everything: build, tests, lint, CI
#   bash scripts/setup.sh --build-only  only what `cmake --preset release -DZERMELO_BUILD_TESTS=OFF`
#                                       and the three programs need (the container's builder stage)
set -euo pipefail

build_only=0
case "${1:-}" in
  "") ;;
  --build-only) build_only=1 ;;
  *) echo "setup.sh: unknown option '$1' (--build-only)" >&2; exit 2 ;;
esac

packages=(
  build-essential cmake ninja-build pkg-config ccache
  libeigen3-dev libspdlog-dev libfmt-dev libcli11-dev nlohmann-json3-dev libboost-dev
  libnetcdf-dev libhdf5-dev libgeographiclib-dev libproj-dev proj-data libssl-dev
  libgrpc++-dev libprotobuf-dev protobuf-compiler protobuf-compiler-grpc
  golang-github-gogo-googleapis-dev
  prometheus-cpp-dev
)
if [[ $build_only == 0 ]]; then
  # Two clang-tidy releases: 22 (bookworm-security) for the AST checks, 14 for the static
  # analyzer (scripts/tidy_cached.py says why).
  packages+=(
    python3 clang libclang-rt-14-dev clang-format clang-tidy-14 clang-tidy-22 netcdf-bin
    libgtest-dev libgmock-dev libbenchmark-dev
    libxml2-dev
    python3-grpcio python3-grpc-tools python3-protobuf openssl
    prometheus
  )
  # The Kubernetes manifests' schema test (deploy/kubernetes/validate) runs on Node.js and
  # installs its packages with npm; a machine that has both already (from any source) keeps them.
  if ! command -v node >/dev/null || ! command -v npm >/dev/null; then packages+=(nodejs npm); fi
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#packages[@]} packages already installed"
fi
