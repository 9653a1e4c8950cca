#!/usr/bin/env bash
# Fresh machine to tested build: install what is missing, build (Release, all cores),
# run the default test suite. Long validation runs: ctest -L validation.
set -euo pipefail
# OpenMP threads sleep at barriers instead of spinning (unless the caller chose): the
# tests run two at a time on two cores, and a spinning thread then holds the core its
# partner needs (docs/running.md, threads on a busy machine).
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-PASSIVE}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SURGE_BUILD_DIR:-$root/build}"
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
cd "$build"
ctest --output-on-failure -j "$(nproc)" -LE 'validation' "$@"
