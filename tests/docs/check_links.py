#!/usr/bin/python3
"""Checks that every relative link and every repository path named in the documentation
exists: README.md, docs/*.md and bench/README.md (or the files given).

- Markdown links [text](target): a target that is not a URL (http:, https:, mailto:) must
  be an existing file or folder relative to the document; a #anchor must be a heading of
  the target (GitHub's slugs: lower case, punctuation dropped, spaces to hyphens).
- Paths anywhere in the text (prose, `code`, code blocks) that start with a top-level
  folder of the repository (core/, gencase/, solver/, post/, campaign/, cli/, tests/,
  examples/, scripts/, bench/, docs/) must exist relative to the repository root; `*`
  globs must match something. In the libraries (core ... cli) a short name such as
  solver/floating_system.hpp may leave out the folders between the library and the file
  (solver/include/surge/solver/, solver/src/): it must then name a file that exists
  somewhere under that library.

With --sources, the repository's code instead (the C++, Python, shell and CMake files git
tracks, but for tests/docs/, which holds broken references on purpose): every document it
cites as docs/NAME.md, bench/NAME.md or a top-level NAME.md in capitals (README.md) must
exist relative to the repository root.

Prints one line per missing target, FILE:LINE: what is missing; exit code 1 if any.
"""

import glob
import os
import re
import subprocess
import sys

TOP = ("core", "gencase", "solver", "post", "campaign", "cli", "tests", "examples",
       "scripts", "bench", "docs")
LIBRARIES = ("core", "gencase", "solver", "post", "campaign", "cli")
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
PATH = re.compile(r"(?<![\w/.$-])((?:%s)/[\w.*/-]*[\w*])" % "|".join(TOP))
HEADING = re.compile(r"^#{1,6}\s+(.*?)\s*#*\s*$")


def slug(heading):
    """GitHub's anchor of a heading: lower case, only letters, digits, '_', '-' and
    spaces kept, spaces to hyphens."""
    text = re.sub(r"[^\w\- ]", "", heading.lower())
    return text.replace(" ", "-")


def anchors(path):
    found = set()
    with open(path, encoding="utf-8") as f:
        in_fence = False
        for line in f:
            if line.lstrip().startswith("```"):
                in_fence = not in_fence
            match = None if in_fence else HEADING.match(line)
            if match:
                found.add(slug(match.group(1)))
    return found


def library_short_name_exists(root, path):
    """solver/x.hpp: some file x.hpp below solver/ (the folders between may be left out)."""
    library, rest = path.split("/", 1)
    if library not in LIBRARIES:
        return False
    pattern = os.path.join(root, library, "**", rest)
    return bool(glob.glob(pattern, recursive=True))


def path_exists(root, path):
    full = os.path.join(root, path)
    if "*" in path:
        return bool(glob.glob(full)) or library_short_name_exists(root, path)
    return os.path.exists(full) or library_short_name_exists(root, path)


def check(root, doc):
    problems = []
    folder = os.path.dirname(doc)
    name = os.path.relpath(doc, root)
    with open(doc, encoding="utf-8") as f:
        lines = f.readlines()
    for number, line in enumerate(lines, start=1):
        for target in LINK.findall(line):
            if re.match(r"^[a-z]+:", target):
                continue
            file_part, _, anchor = target.partition("#")
            target_path = os.path.normpath(os.path.join(folder, file_part)) if file_part else doc
            if not os.path.exists(target_path):
                problems.append(f"{name}:{number}: link to {target}: no such file")
            elif anchor and target_path.endswith(".md") and anchor not in anchors(target_path):
                problems.append(f"{name}:{number}: link to {target}: no heading "
                                f"'#{anchor}' in {os.path.relpath(target_path, root)}")
        for path in PATH.findall(line):
            path = path.rstrip(".")
            if not path_exists(root, path):
                problems.append(f"{name}:{number}: {path}: no such file or folder in the repository")
    return problems


SOURCE_DOC = re.compile(r"(?<![\w/.$-])((?:docs|bench)/[\w./-]*\.md|[A-Z][A-Z_]*\.md)\b")
SOURCE_SUFFIXES = (".cpp", ".hpp", ".h", ".py", ".sh", ".txt", ".cmake")


def check_sources(root):
    """The documents the code cites: (problems, count)."""
    listed = subprocess.run(["git", "-C", root, "ls-files", "-z"], capture_output=True,
                            check=True).stdout.decode().split("\0")
    problems, count = [], 0
    for rel in sorted(filter(None, listed)):
        if not rel.endswith(SOURCE_SUFFIXES) or rel.startswith("tests/docs/"):
            continue
        path = os.path.join(root, rel)
        if not os.path.isfile(path):
            continue
        with open(path, encoding="utf-8", errors="replace") as f:
            for number, line in enumerate(f, start=1):
                for doc in SOURCE_DOC.findall(line):
                    count += 1
                    if not os.path.isfile(os.path.join(root, doc)):
                        problems.append(f"{rel}:{number}: {doc}: no such document in the repository")
    return problems, count


def main():
    if len(sys.argv) == 3 and sys.argv[2] == "--sources":
        problems, count = check_sources(os.path.abspath(sys.argv[1]))
        for p in problems:
            print(p)
        print(f"check_links: {count} documents cited in the code, {len(problems)} missing")
        return 1 if problems else 0
    if len(sys.argv) < 2:
        print("usage: check_links.py REPO_ROOT [FILE.md ... | --sources]", file=sys.stderr)
        return 2
    root = os.path.abspath(sys.argv[1])
    docs = [os.path.abspath(d) for d in sys.argv[2:]]
    if not docs:
        docs = [os.path.join(root, "README.md"), os.path.join(root, "bench", "README.md")]
        docs += sorted(glob.glob(os.path.join(root, "docs", "*.md")))
    problems, links = [], 0
    for doc in docs:
        if not os.path.isfile(doc):
            problems.append(f"{doc}: no such document")
            continue
        problems += check(root, doc)
        with open(doc, encoding="utf-8") as f:
            text = f.read()
        links += len(LINK.findall(text)) + len(PATH.findall(text))
    for p in problems:
        print(p)
    print(f"check_links: {len(docs)} documents, {links} links and paths, {len(problems)} missing")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
