#!/usr/bin/env bash
# Sets up everything on a fresh Debian machine, builds, and runs every test (the `ci` preset:
# RelWithDebInfo, warnings as errors). This is the command the README gives a new user; .ci/run
# runs it first.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# The tests are safe to run in parallel (servers on port 0, files in their own directories), so
# ctest runs one per core unless CTEST_PARALLEL_LEVEL says otherwise.
export CTEST_PARALLEL_LEVEL="${CTEST_PARALLEL_LEVEL:-$(nproc)}"
cmake --workflow --preset ci
