#!/usr/bin/env python3
"""Checks that docs/theory/measurements.md names every summary.json key and series.csv column of
the given run folders. The page names keys in backticks; in a name, {a,b} stands for each of a
and b, "…" or "NAME" for any one part, and a trailing ".*" for everything below. Prints each key
the page does not name and exits 1 if there is one.
Usage: tools/check_measurements_doc.py DOC RUN_DIR [RUN_DIR ...]"""
import csv
import itertools
import json
import re
import sys


def expand(token):
    """A documented name -> the regular expressions it stands for."""
    parts = re.split(r"(\{[^}]*\})", token)
    choices = []
    for part in parts:
        if part.startswith("{"):
            alts = [a.strip() for a in part[1:-1].split(",")]
            choices.append(["[^.]+" if a in ("…", "...") else re.escape(a) for a in alts])
        else:
            choices.append([re.escape(part)])
    out = []
    for combo in itertools.product(*choices):
        rx = "".join(combo).replace("NAME", "[^.]+").replace(re.escape("…"), "[^.]+")
        rx = rx.replace(r"\.\*", r"(\..+)?")
        out.append(re.compile(rx + "$"))
    return out


def documented(doc_text):
    patterns = []
    for token in re.findall(r"`([^`\s]+)`", doc_text):
        patterns.extend(expand(token))
    return patterns


def keys_of(value, prefix=""):
    if isinstance(value, dict):
        for k, v in value.items():
            yield from keys_of(v, f"{prefix}.{k}" if prefix else k)
    elif isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
        for v in value:
            yield from keys_of(v, prefix + ".[]")
    else:
        yield prefix


def main(doc, runs):
    patterns = documented(open(doc, encoding="utf-8").read())
    missing = set()
    for run in runs:
        summary = json.load(open(f"{run}/summary.json"))
        summary.pop("case", None)  # the input: docs/input.md
        names = set(keys_of(summary))
        with open(f"{run}/series.csv") as f:
            names |= set(next(csv.reader(f)))
        missing |= {n for n in names if not any(p.match(n) for p in patterns)}
    for name in sorted(missing):
        print(f"{doc} does not name '{name}'")
    print(f"{len(missing)} name(s) missing" if missing else "every key and column is named")
    return 1 if missing else 0


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2:]))
