#!/usr/bin/python3
"""Runs a command and checks what it did: exit code, text on stdout/stderr, files written.

Usage: check_output.py [--rc N] [--stdout-has TEXT ...] [--stderr-has TEXT ...]
           [--file PATH ...] [--png PATH --min-bytes N [--size WxH] [--min-ink F]]
           -- COMMAND [ARGS ...]

Every --file/--png is deleted before the command runs, so a file left by an earlier run
cannot pass. --min-ink is the fraction of pixels that differ from the commonest colour
(the background): an image that shows nothing but its frame has little of it.
"""

import argparse
import os
import subprocess
import sys


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def ink_fraction(path):
    import matplotlib.image
    import numpy as np
    image = matplotlib.image.imread(path)
    pixels = (np.round(image[..., :3] * 255).astype(np.int32) @ [65536, 256, 1]).ravel()
    values, counts = np.unique(pixels, return_counts=True)
    return 1.0 - counts.max() / pixels.size


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--rc", type=int, default=0)
    parser.add_argument("--stdout-has", action="append", default=[])
    parser.add_argument("--stderr-has", action="append", default=[])
    parser.add_argument("--file", action="append", default=[])
    parser.add_argument("--png")
    parser.add_argument("--min-bytes", type=int, default=1)
    parser.add_argument("--size")
    parser.add_argument("--min-ink", type=float, default=0.0)
    parser.add_argument("--timeout", type=float, default=300)
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        parser.error("no command after --")

    outputs = args.file + ([args.png] if args.png else [])
    for path in outputs:
        if os.path.exists(path):
            os.remove(path)
    result = subprocess.run(command, capture_output=True, text=True, encoding="utf-8",
                            errors="replace", timeout=args.timeout)
    sys.stdout.write(result.stdout)
    sys.stderr.write(result.stderr)

    failures = []
    if result.returncode != args.rc:
        failures.append(f"exit code {result.returncode}, expected {args.rc}")
    for stream, name, wanted in ((result.stdout, "stdout", args.stdout_has),
                                 (result.stderr, "stderr", args.stderr_has)):
        failures += [f"{name} lacks '{text}'" for text in wanted if text not in stream]
    for path in outputs:
        if not os.path.isfile(path) or os.path.getsize(path) == 0:
            failures.append(f"{path} was not written (or is empty)")
    if args.png and os.path.isfile(args.png):
        size = os.path.getsize(args.png)
        dimensions = png_size(args.png)
        if size < args.min_bytes:
            failures.append(f"{args.png}: {size} bytes, expected at least {args.min_bytes}")
        if dimensions is None:
            failures.append(f"{args.png}: not a PNG file")
        else:
            print(f"check: {args.png}: {size} bytes, {dimensions[0]}x{dimensions[1]}")
            if args.size and "x".join(map(str, dimensions)) != args.size:
                failures.append(f"{args.png}: {dimensions[0]}x{dimensions[1]}, expected {args.size}")
            if args.min_ink > 0:
                ink = ink_fraction(args.png)
                print(f"check: {args.png}: ink {ink:.4f} (at least {args.min_ink})")
                if ink < args.min_ink:
                    failures.append(f"{args.png}: only {ink:.4f} of the pixels differ from the "
                                    f"background, expected at least {args.min_ink}")
    for failure in failures:
        print(f"check failed: {failure}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
