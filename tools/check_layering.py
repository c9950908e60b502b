#!/usr/bin/env python3
"""Checks that no include in src/cobeam runs upward through the layers (docs/architecture.md):
app, then sim and fem, then io / damage / solver / calibrate, then physics / packing / measure / thermal /
geometry / analytic, then model, then core. A folder may include its own layer and those below.
Prints every offending line and exits 1 if there is one. Usage: tools/check_layering.py [ROOT]"""
import os
import re
import sys

LAYERS = [
    ["core"],
    ["model"],
    ["physics", "packing", "measure", "thermal", "geometry", "analytic"],
    ["io", "damage", "solver", "calibrate"],
    ["sim", "fem"],
]
RANK = {folder: rank for rank, folders in enumerate(LAYERS) for folder in folders}
INCLUDE = re.compile(r'\s*#\s*include\s+"cobeam/(\w+)/')


def main(root):
    src = os.path.join(root, "src", "cobeam")
    problems = []
    for folder in sorted(os.listdir(src)):
        if folder not in RANK:
            problems.append(f"src/cobeam/{folder}/: a folder no layer names (add it to tools/check_layering.py "
                            "and docs/architecture.md)")
            continue
        for name in sorted(os.listdir(os.path.join(src, folder))):
            path = os.path.join(src, folder, name)
            for number, line in enumerate(open(path, encoding="utf-8"), 1):
                m = INCLUDE.match(line)
                if m and RANK.get(m.group(1), len(LAYERS)) > RANK[folder]:
                    problems.append(f"src/cobeam/{folder}/{name}:{number}: {folder} includes {m.group(1)}, a higher layer")
    for p in problems:
        print(p)
    print(f"{len(problems)} include(s) against the layering" if problems else "layering holds")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
