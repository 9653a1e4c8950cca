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
build="${1:-$root/build}"
tmax="${2:-0.02}"
surge="$build/cli/surge"
[ -x "$surge" ] || surge="$(command -v surge || true)"
[ -x "$surge" ] || { echo "spheric2_3d.sh: no surge executable in $build/cli (build it first)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$surge" gencase "$here/spheric2_3d.xml" "$work/case" --quiet
for threads in 2 1; do
    rm -rf "$work/case/out"
    "$surge" run "$work/case" --threads "$threads" --tmax "$tmax" --tout "$tmax" --no-vtk >/dev/null
    python3 "$here/summary_line.py" "$work/case/out/run_summary.json" "threads $threads: "
done
