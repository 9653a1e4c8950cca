#!/usr/bin/env bash
# 3-D benchmark of issue 13: SPHERIC benchmark 2 (Kleefsman et al. 2005), the dam break on
# a box that DualSPHysics uses for its performance tests (bench/spheric2_3d.xml: dp 0.025,
# 124,222 particles, h = 2 dp, DBC, Wendland, symplectic, artificial viscosity 0.001 with
# ViscoBoundFactor 0, DensityDT 3), through the real pipeline: `surge gencase`, then
# `surge run --tmax T` with 2 and 1 threads.
#
#   bench/spheric2_3d.sh [BUILD_DIR] [TMAX]      (defaults: build, 0.02)
#
# Prints, per thread count, what run_summary.json reports: particle-steps/s, steps and
# wall seconds per simulated second, bytes per particle and the time of each phase.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
exec "$here/run_case.sh" spheric2_3d.sh "$here/spheric2_3d.xml" "${1:-$root/build}" "${2:-0.02}"
