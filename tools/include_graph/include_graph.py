#!/usr/bin/env python3
"""Prints the include graph between the project's top-level folders and fails on an arrow
against the data flow: runtime/ may include only runtime/ (and system or package headers);
hal/ may include hal/ and runtime/; firmware/ and tools/ may include hal/ and runtime/
(tools/ also its own tools/), never each other's. tests/ may include anything.

    tools/include_graph/include_graph.py [ROOT] [--detail]

An #include "X" is resolved the way the build's include roots do: next to the including
file, then the repository root, runtime/, hal/include/. Includes that resolve to none of them
are a package's or the system's and are not arrows. Exit 0: no arrow against the flow; 1: the
arrows against it are listed; 2: usage."""
import pathlib
import re
import sys
from collections import defaultdict

FOLDERS = ["runtime", "hal", "firmware", "tools", "tests"]
ALLOWED = {
    "runtime": {"runtime"},
    "hal": {"hal", "runtime"},
    "firmware": {"firmware", "hal", "runtime"},
    "tools": {"tools", "hal", "runtime"},
    "tests": set(FOLDERS),
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.MULTILINE)
SOURCES = (".cpp", ".hpp", ".h", ".cc")


def top_folder(root, path):
    parts = path.relative_to(root).parts
    return parts[0] if parts and parts[0] in FOLDERS else None


def resolve(root, including, name):
    for base in (including.parent, root, root / "runtime", root / "hal" / "include"):
        candidate = (base / name).resolve()
        if candidate.is_file() and root in candidate.parents:
            return candidate
    return None


def arrows(root):
    found = defaultdict(list)  # (from, to) -> [(file, include)]
    for folder in FOLDERS:
        for path in sorted((root / folder).rglob("*")):
            if path.suffix not in SOURCES or "build" in path.relative_to(root).parts:
                continue
            text = path.read_text(errors="replace")
            for name in INCLUDE.findall(text):
                target = resolve(root, path, name)
                to = top_folder(root, target) if target else None
                if to and to != folder:
                    found[(folder, to)].append((path.relative_to(root), name))
    return found


def main(argv):
    args = [a for a in argv if not a.startswith("--")]
    if len(args) > 1 or any(a not in ("--detail",) for a in argv if a.startswith("--")):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    root = pathlib.Path(args[0] if args else pathlib.Path(__file__).parents[2]).resolve()
    found = arrows(root)
    bad = []
    print("include graph between top-level folders (includes per arrow):")
    for (src, dst), uses in sorted(found.items()):
        wrong = dst not in ALLOWED[src]
        print(f"  {src:9} -> {dst:9} {len(uses):5}{'   AGAINST THE DATA FLOW' if wrong else ''}")
        if wrong:
            bad.extend((src, dst, f, n) for f, n in uses)
        if "--detail" in argv:
            for f, n in uses:
                print(f"      {f}: \"{n}\"")
    for src, dst, f, n in bad:
        print(f"include_graph: {f}: includes \"{n}\" ({src}/ -> {dst}/ is against the data flow)", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
