#!/usr/bin/python3
"""Runs every command of docs/user_guide.md, in order, in a fresh copy of the repository.

The commands are the guide's indented code blocks, run in the guide's order as one bash
script (set -euo pipefail, so the first failing command stops it and is named); a Python
block (starting with `import`) runs in its place with Debian's python3.

  run_user_guide.py ROOT WORKDIR --build BUILD_DIR --cap T   (default suite)
      the copy gets BUILD_DIR's surge on PATH instead of running scripts/setup.sh and
      scripts/build.sh, and ROOT's .deps (ParaView's modules, as setup.sh unpacks them);
      every `--tmax X` and `--time X` above T becomes T, and a `surge run` without --tmax
      gets --tmax T;
  run_user_guide.py ROOT WORKDIR --full                       (label validation)
      every command exactly as written, setup and build included.

The copy holds what a clone would: the files git tracks (and untracked ones it does not
ignore), without build outputs. Exit code 0 when every command succeeded.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import time


def guide_blocks(path):
    """The indented code blocks of a Markdown file, as lists of lines (indent removed)."""
    blocks, current = [], []
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("    ") and line.strip():
                current.append(line[4:].rstrip("\n"))
            elif line.strip() == "" and current:
                current.append("")
            else:
                if current:
                    blocks.append([l for l in current])
                current = []
    if current:
        blocks.append(current)
    return [[l for l in b if l.strip()] for b in blocks if any(l.strip() for l in b)]


def cap_command(line, cap):
    """--tmax/--time values above cap become cap; `surge run` gets --tmax cap if it has none."""
    def lower(match):
        return f"{match.group(1)} {min(float(match.group(2)), cap):g}"
    line = re.sub(r"(--tmax|--time)\s+([0-9.eE+-]+)", lower, line)
    if re.match(r"\s*surge run\b", line) and "--tmax" not in line:
        line += f" --tmax {cap:g}"
    return line


def fresh_copy(root, dest):
    listed = subprocess.run(["git", "-C", root, "ls-files", "-co", "--exclude-standard", "-z"],
                            capture_output=True, check=True).stdout.decode().split("\0")
    for rel in filter(None, listed):
        src = os.path.join(root, rel)
        if not os.path.isfile(src):
            continue  # deleted in the working tree
        os.makedirs(os.path.dirname(os.path.join(dest, rel)), exist_ok=True)
        shutil.copy2(src, os.path.join(dest, rel))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("root")
    parser.add_argument("workdir")
    parser.add_argument("--build", help="use this build's surge instead of setup/build")
    parser.add_argument("--cap", type=float, help="cap simulated times at this many seconds")
    parser.add_argument("--full", action="store_true", help="run every command as written")
    args = parser.parse_args()
    if args.full == bool(args.build):
        parser.error("give --full or --build DIR")
    root = os.path.abspath(args.root)
    work = os.path.abspath(args.workdir)
    if os.path.exists(work):
        shutil.rmtree(work)
    os.makedirs(work)
    fresh_copy(root, work)
    shell = ["set -euo pipefail", 'trap \'echo "guide: FAILED: $BASH_COMMAND" >&2\' ERR']
    if args.build:
        deps = os.path.join(root, ".deps")
        if os.path.isdir(deps):
            os.symlink(os.path.realpath(deps), os.path.join(work, ".deps"))
        shell.append(f'export PATH="{os.path.join(os.path.abspath(args.build), "cli")}:$PATH"')
    count, python_blocks = 0, 0
    for block in guide_blocks(os.path.join(root, "docs", "user_guide.md")):
        if block[0].startswith("import "):
            # In its place among the commands, with Debian's python3, from a here-document.
            python_blocks += 1
            shell.append(f'echo "guide [$SECONDS s]\\$ (Python block {python_blocks})"')
            shell.append("/usr/bin/python3 - <<'SURGE_GUIDE_PYTHON'\n" + "\n".join(block)
                         + "\nSURGE_GUIDE_PYTHON")
            continue
        for line in block:
            if args.build and re.match(r"scripts/(setup|build)\.sh\b|export PATH=", line):
                continue  # the test build stands in for these
            if args.cap:
                line = cap_command(line, args.cap)
            shell.append(f'echo "guide [$SECONDS s]\\$ {line.replace(chr(34), chr(92) + chr(34))}"')
            shell.append(line)
            count += 1
    start = time.time()
    result = subprocess.run(["bash", "-c", "\n".join(shell) + "\n"], cwd=work)
    if result.returncode != 0:
        print(f"run_user_guide: the guide's commands failed (exit code {result.returncode})")
        return 1
    print(f"run_user_guide: {count} shell commands and {python_blocks} Python block(s) of "
          f"docs/user_guide.md ran in order in {work} in {time.time() - start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
