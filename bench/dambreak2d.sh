#!/usr/bin/env bash
# Benchmark of issue 3: the 2-D dam break of examples/dambreak2d.xml (column 1 m x 2 m in a
# 4 m x 3 m tank, dp 0.005, 80,000 fluid particles; Wendland, symplectic, artificial
# viscosity 0.01, DensityDT 3 (0.1), DBC, coefh 1.2, cflnumber 0.2, coefsound 20), run
# through the real pipeline: `surge gencase` then `surge run --tmax T` with 2 and 1 threads.
#
#   bench/dambreak2d.sh [BUILD_DIR] [TMAX]      (defaults: build, 0.05)
#
# Prints, per thread count, what run_summary.json reports plus the derived wall seconds
# per simulated second and steps per simulated second. Reference (DualSPHysics 5.4 CPU,
# same machine class): 5,012 wall s per simulated s, 52,750 steps per simulated s,
# 0.86 M particle-steps/s, 185 bytes/particle; the target is >= 1.26 M particle-steps/s
# (<= 3,340 wall s per simulated s) with 2 threads.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
exec "$here/run_case.sh" dambreak2d.sh "$root/examples/dambreak2d.xml" "${1:-$root/build}" "${2:-0.05}"
