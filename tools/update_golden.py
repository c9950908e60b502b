#!/usr/bin/env python3
"""Rewrites tests/regression/golden/NAME/ from runs of ./build/cobeam, one per line of
tests/regression/golden/cases.txt. Usage: tools/update_golden.py [NAME ...] (default: all)."""
import json
import os
import shutil
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
golden = os.path.join(root, "tests", "regression", "golden")


def cases():
    for line in open(os.path.join(golden, "cases.txt")):
        if line.strip() and not line.startswith("#"):
            name, case, overrides = (f.strip() for f in line.split("|"))
            yield name, case, overrides.split()


def volatile_patterns():
    return [l.strip().split("/")[1:] for l in open(os.path.join(golden, "volatile_keys.txt"))
            if l.strip().startswith("/")]


def drop_volatile(node, path, patterns):
    """The JSON tree without the values whose pointer (a list of segments) a pattern covers."""
    def covered(p):
        return any(len(pat) <= len(p) and all(a in ("*", b) for a, b in zip(pat, p)) for pat in patterns)
    if isinstance(node, dict):
        return {k: drop_volatile(v, path + [k], patterns) for k, v in node.items() if not covered(path + [k])}
    if isinstance(node, list):
        return [drop_volatile(v, path + [str(i)], patterns) for i, v in enumerate(node)
                if not covered(path + [str(i)])]
    return node


def main(names):
    patterns = volatile_patterns()
    for name, case, overrides in cases():
        if names and name not in names:
            continue
        with tempfile.TemporaryDirectory() as out:
            cmd = [os.path.join(root, "build", "cobeam"), "run", os.path.join(root, case), "--out", out,
                   "--quiet", "--threads", "2"]
            for o in overrides:
                cmd += ["--set", o]
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            dest = os.path.join(golden, name)
            shutil.rmtree(dest, ignore_errors=True)
            os.makedirs(dest)
            shutil.copy(os.path.join(out, "series.csv"), dest)
            for f in ("removals.csv", "interface_springs.csv"):
                if os.path.exists(os.path.join(out, "damage", f)):
                    shutil.copy(os.path.join(out, "damage", f), dest)
            summary = drop_volatile(json.load(open(os.path.join(out, "summary.json"))), [], patterns)
            with open(os.path.join(dest, "summary.json"), "w") as f:
                json.dump(summary, f, indent=1)
                f.write("\n")
        print(f"{name}: written to {os.path.relpath(dest, root)}")


if __name__ == "__main__":
    main(sys.argv[1:])
