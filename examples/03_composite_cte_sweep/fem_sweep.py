#!/usr/bin/env python3
"""The FE cross-check of the sweep: `cobeam fem` on case.toml at each contrast of sweep_100k.csv,
into OUT/c_<contrast>/, and the table fem_sweep.csv (contrast, axial and transverse CTE / alpha_m).

    examples/03_composite_cte_sweep/fem_sweep.py [--mesh-size 0.008] [--out out/03fem]

At --mesh-size 0.008 (about 11 000 quadratic tetrahedra) each run takes some 15 s on 2 cores, and
the CTEs are within 0.1 % of the finest mesh of docs/fem.md's refinement."""
import argparse
import csv
import json
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--mesh-size", default="0.008")
parser.add_argument("--out", default="out/03fem")
parser.add_argument("--cobeam", default=os.path.join(here, "..", "..", "build", "cobeam"))
args = parser.parse_args()

with open(os.path.join(here, "sweep_100k.csv"), newline="") as f:
    values = [row["value"] for row in csv.DictReader(f)]
rows = []
for value in values:
    out = os.path.join(args.out, f"c_{value}")
    cmd = [args.cobeam, "fem", os.path.join(here, "case.toml"), "--out", out, "--mesh-size", args.mesh_size,
           "--set", f"materials.metal.cte={value}", "--quiet"]
    if subprocess.run(cmd).returncode != 0:
        sys.exit(f"fem_sweep.py: {' '.join(cmd)} failed")
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    rows.append([float(value) / 7.5e-6, s["cte_axial_relative"], s["cte_transverse_relative"], s["mesh"]["elements"]])
    print(f"c = {rows[-1][0]:g}: FE axial {rows[-1][1]:.5f}, transverse {rows[-1][2]:.5f} alpha_m")
with open(os.path.join(here, "fem_sweep.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["contrast", "fem_axial_relative", "fem_transverse_relative", "elements"])
    w.writerows(rows)
