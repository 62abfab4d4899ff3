#!/usr/bin/env bash
# Sets up everything on a fresh Debian machine, builds, and runs every test (the `ci` preset:
# RelWithDebInfo, warnings as errors). This is the command the README gives a new user; .ci/run
# runs it first.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --workflow --preset ci
