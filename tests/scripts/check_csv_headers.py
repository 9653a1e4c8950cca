#!/usr/bin/python3
"""check_csv_headers.py [--per-metre] FILE.csv...: every column of each file's header is
`name` or `name [unit]` (one header style across Surge's outputs, issue 15: no `name[unit]`,
no unit without its name); with --per-metre (a 2-D case), no mass, force, torque or energy
column is given per body or fluid without "/m" (per metre of width).
Exit code 1 naming each offending file and column; prints the columns checked."""
import re
import sys

COLUMN = re.compile(r"^[^\s\[\]]+( \[[^\s\[\]]+\])?$")
PER_WIDTH = {"kg", "N", "N*m", "J"}   # 3-D units that a 2-D case gives per metre of width

per_metre = "--per-metre" in sys.argv[1:]
files = [a for a in sys.argv[1:] if a != "--per-metre"]
bad, count = [], 0
for path in files:
    with open(path, encoding="utf-8") as f:
        header = f.readline().rstrip("\r\n")
    for col in header.split(","):
        count += 1
        if not COLUMN.match(col):
            bad.append(f"{path}: column '{col}': expected 'name' or 'name [unit]'")
            continue
        unit = re.search(r"\[(.*)\]", col)
        if per_metre and unit and unit.group(1) in PER_WIDTH:
            bad.append(f"{path}: column '{col}': a 2-D case gives it per metre of width ([{unit.group(1)}/m])")
print(f"check_csv_headers: {count} columns in {len(files)} files, {len(bad)} bad")
for b in bad:
    print(b)
sys.exit(1 if bad or not files else 0)
