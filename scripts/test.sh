#!/usr/bin/env bash
# Sets up everything on a fresh Debian machine, builds, and runs every test (the `ci` preset:
# RelWithDebInfo, warnings as errors). This is the command the README gives a new user; .ci/run
# runs it first. Compiles go through ccache (scripts/lib/ci_env.sh) when it is installed.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/ci_env.sh
source scripts/lib/phases.sh
phase setup bash scripts/setup.sh
# The tests are safe to run in parallel (servers on port 0, files in their own directories), so
# ctest runs one per core unless CTEST_PARALLEL_LEVEL says otherwise.
export CTEST_PARALLEL_LEVEL="${CTEST_PARALLEL_LEVEL:-$(nproc)}"
# The steps of `cmake --workflow --preset ci`, one phase each.
phase configure cmake --preset ci
ccache_phase build cmake --build --preset ci
phase tests ctest --preset ci
