#!/usr/bin/env bash
# The pipeline both benchmarks time: `surge gencase CASE.xml`, then `surge run --tmax T`
# with 2 and 1 threads, printing per thread count what run_summary.json reports
# (bench/summary_line.py), then each phase's 1 -> 2 thread speed-up and the part of the step
# that does not scale (bench/phase_scaling.py).
#
#   bench/run_case.sh NAME CASE.xml BUILD_DIR TMAX
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
name="$1" xml="$2" build="$3" tmax="$4"
surge="$build/cli/surge"
[ -x "$surge" ] || surge="$(command -v surge || true)"
[ -x "$surge" ] || { echo "$name: no surge executable in $build/cli (build it first)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$surge" gencase "$xml" "$work/case" --quiet
for threads in 2 1; do
    rm -rf "$work/case/out"
    "$surge" run "$work/case" --threads "$threads" --tmax "$tmax" --tout "$tmax" --no-vtk >/dev/null
    python3 "$here/summary_line.py" "$work/case/out/run_summary.json" "threads $threads: "
    cp "$work/case/out/run_summary.json" "$work/summary_$threads.json"
done
python3 "$here/phase_scaling.py" "$work/summary_1.json" "$work/summary_2.json"
