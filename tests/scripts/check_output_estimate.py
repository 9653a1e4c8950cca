#!/usr/bin/python3
"""check_output_estimate.py OUTDIR PARTS TOLERANCE: the `output: N part files x ... = T MB
expected` line of OUTDIR/run.log names PARTS part files, and T is within TOLERANCE
(relative) of the bytes of OUTDIR/part_*.h5 and part_*.vtu."""
import glob
import os
import re
import sys

out, parts, tolerance = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
with open(os.path.join(out, "run.log"), encoding="utf-8") as f:
    match = re.search(r"output: (\d+) part files x .* = ([0-9.]+) MB expected", f.read())
if not match:
    sys.exit(f"{out}/run.log: no 'output: N part files x ... expected' line")
written = sum(os.path.getsize(p) for p in glob.glob(os.path.join(out, "part_*.h5"))
              + glob.glob(os.path.join(out, "part_*.vtu")))
estimate = float(match.group(2)) * 1e6
print(f"estimated {match.group(1)} parts, {estimate / 1e6:.3g} MB; written "
      f"{len(glob.glob(os.path.join(out, 'part_*.h5')))} parts, {written / 1e6:.3g} MB "
      f"({100 * (estimate / written - 1):+.1f} %)")
if int(match.group(1)) != parts:
    sys.exit(f"expected {parts} part files in the estimate")
if abs(estimate / written - 1) > tolerance:
    sys.exit(f"the estimate is off by more than {100 * tolerance:g} %")
