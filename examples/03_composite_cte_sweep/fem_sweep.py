#!/usr/bin/env python3
"""The FE cross-check of the sweep: `cobeam fem` on case.toml at each contrast of sweep_100k.csv,
into OUT/c_<value>/, and the table fem_sweep.csv beside this script.

    examples/03_composite_cte_sweep/fem_sweep.py [--dem DEM_SWEEP_DIR] [--mesh-size 0.005] [--out out/03fem]

With --dem (a `cobeam sweep` folder of the same values), each FE run is compared with the DEM run
of its value (`--compare`), and the table also holds the FE field read on that run's face-layer
planes (at_gauge, as the DEM reads its own) and the DEM's values. At the default mesh (0.005 m,
about 39 000 quadratic tetrahedra) a run takes about a minute on 2 cores; the CTEs are within
0.2 % of a 1.4 times finer mesh at c = 100 (docs/fem.md).

--case and --csv run the same contrasts on another case, such as example 08's periodic cell:

    examples/03_composite_cte_sweep/fem_sweep.py --case examples/08_periodic_cell/case.toml \
        --dem out/08sweep --csv examples/08_periodic_cell/fem_sweep.csv --out out/08fem"""
import argparse
import csv
import json
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--dem", help="a cobeam sweep folder of the same values (run_<index>_<value>/)")
parser.add_argument("--mesh-size", default="0.005")
parser.add_argument("--out", default="out/03fem")
parser.add_argument("--cobeam", default=os.path.join(here, "..", "..", "build", "cobeam"))
parser.add_argument("--case", default=os.path.join(here, "case.toml"))
parser.add_argument("--csv", default=os.path.join(here, "fem_sweep.csv"), help="the table written")
args = parser.parse_args()

with open(os.path.join(here, "sweep_100k.csv"), newline="") as f:
    values = [row["value"] for row in csv.DictReader(f)]
dem_runs = {}
if args.dem:
    with open(os.path.join(args.dem, "sweep.csv"), newline="") as f:
        dem_runs = {row["value"]: os.path.join(args.dem, row["run_dir"]) for row in csv.DictReader(f)}
columns = ["contrast", "fem_axial_relative", "fem_transverse_relative", "fem_axial_relative_at_gauge",
           "fem_transverse_relative_at_gauge", "dem_axial_relative", "dem_transverse_relative", "elements"]
rows = []
for value in values:
    out = os.path.join(args.out, f"c_{value}")
    cmd = [args.cobeam, "fem", args.case, "--out", out, "--mesh-size", args.mesh_size,
           "--set", f"materials.metal.cte={value}", "--quiet"]
    if value in dem_runs:
        cmd += ["--compare", dem_runs[value]]
    if subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode != 0:
        sys.exit(f"fem_sweep.py: {' '.join(cmd)} failed")
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    gauge, compare = s.get("at_gauge", {}), s.get("compare", {})
    row = [float(value) / 7.5e-6, s["cte_axial_relative"], s["cte_transverse_relative"],
           gauge.get("cte_axial_relative", ""), gauge.get("cte_transverse_relative", ""),
           compare.get("cte_axial_relative", {}).get("dem", ""),
           compare.get("cte_transverse_relative", {}).get("dem", ""), s["mesh"]["elements"]]
    rows.append(row)
    print(", ".join(f"{name} {v:.6g}" if isinstance(v, float) else f"{name} {v}" for name, v in zip(columns, row)))
with open(args.csv, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(columns)
    w.writerows(rows)
