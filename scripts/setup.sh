#!/usr/bin/env bash
# Installs everything Zermelo needs to build, test and run, from Debian's packages only.
# Safe to run again: apt-get skips what is already installed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache python3
  clang libclang-rt-14-dev clang-format clang-tidy
  libeigen3-dev libspdlog-dev libfmt-dev libcli11-dev nlohmann-json3-dev libboost-dev
  libnetcdf-dev netcdf-bin libgeographiclib-dev libproj-dev proj-data
  libgtest-dev libgmock-dev libbenchmark-dev
  libxml2-dev
  libgrpc++-dev libprotobuf-dev protobuf-compiler protobuf-compiler-grpc
  python3-grpcio python3-grpc-tools python3-protobuf openssl
)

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
