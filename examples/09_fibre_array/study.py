"""Effective CTEs of 25 random fibres in a periodic cell at fibre fractions 0.3 and 0.5 and contrasts
3 and 10, under both interface stiffness rules, against `cobeam fem` on the same cell (periodic,
0.003 m quadratic tetrahedra), the composite-cylinder (CCA) values and the Rosen-Hashin bounds over
every transversely isotropic arrangement: study.csv and study.png.

    PYTHONPATH=build/python python3 examples/09_fibre_array/study.py   # about 12 minutes on 2 cores
    ... study.py --no-fem                                              # the DEM alone, about 4 minutes
"""
import argparse
import csv
import json
import os
import subprocess
import matplotlib; matplotlib.use("Agg")
import matplotlib.pyplot as plt
import cobeam

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--no-fem", action="store_true", help="leave out the FE twin")
parser.add_argument("--cobeam", default=os.path.join(here, "..", "..", "build", "cobeam"))
args = parser.parse_args()
alpha_m = 7.5e-6


def fem(fraction, contrast):
    """cobeam fem on the same cell (the fibres follow from the same seed): axial, transverse / alpha_m."""
    out = f"out/09_study/fem_f{fraction}_c{contrast}"
    run = subprocess.run([args.cobeam, "fem", os.path.join(here, "case.toml"), "--out", out, "--mesh-size", "0.003",
                          "--quiet", "--set", f"phases.fibres.fraction={fraction}",
                          "--set", f"materials.metal.cte={contrast * alpha_m}"], stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    if run.returncode != 0:  # at f = 0.5 the 2 mm ligaments between fibres fold gmsh's curved elements
        print(f"fem at f = {fraction}, c = {contrast} failed: {run.stderr.strip()}")
        return "", ""
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    return s["cte_axial_relative"], s["cte_transverse_relative"]


rows = []
for fraction in (0.3, 0.5):
    case = cobeam.Case.load(os.path.join(here, "case.toml")).set("phases.fibres.fraction", fraction)
    case.use_packing(cobeam.pack(case, quiet=True))  # one packing per fraction; the fibres do not move it
    for contrast in (3, 10):
        fem_axial, fem_transverse = ("", "") if args.no_fem else fem(fraction, contrast)
        for rule in ("harmonic", "rigidity"):
            case.update({"materials.metal.cte": contrast * alpha_m, "phases.mixing.stiffness": rule})
            s = cobeam.run(case, f"out/09_study/f{fraction}_c{contrast}_{rule}", quiet=True).summary
            a = s["analytic"]
            rows.append({"fraction": fraction, "contrast": contrast, "rule": rule,
                         "axial": s["cte_axial_relative"], "transverse": s["cte_transverse_relative"],
                         "cca_axial": a["cca_axial"] / alpha_m, "cca_transverse": a["cca_transverse"] / alpha_m,
                         "axial_lower": a["ud_axial_lower"] / alpha_m, "axial_upper": a["ud_axial_upper"] / alpha_m,
                         "transverse_lower": a["ud_transverse_lower"] / alpha_m,
                         "transverse_upper": a["ud_transverse_upper"] / alpha_m,
                         "fem_axial": fem_axial, "fem_transverse": fem_transverse,
                         "smallest_gap": s["fibre_array"]["smallest_gap"]})
            print({k: round(v, 4) if isinstance(v, float) else v for k, v in rows[-1].items()})
with open(os.path.join(here, "study.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)

fig, axes = plt.subplots(1, 2, figsize=(10, 4.5))
for ax, which in zip(axes, ("axial", "transverse")):
    for k, (fraction, contrast) in enumerate([(0.3, 3), (0.3, 10), (0.5, 3), (0.5, 10)]):
        group = [r for r in rows if r["fraction"] == fraction and r["contrast"] == contrast]
        ref = group[0]
        ax.plot([k - 0.3, k + 0.3], [ref[f"{which}_lower"]] * 2, "k-", lw=1)
        ax.plot([k - 0.3, k + 0.3], [ref[f"{which}_upper"]] * 2, "k-", lw=1)
        ax.plot([k - 0.3, k + 0.3], [ref[f"cca_{which}"]] * 2, "k--", lw=1, label="CCA" if k == 0 else None)
        if ref[f"fem_{which}"] != "":
            ax.plot(k, ref[f"fem_{which}"], "kx", ms=9, mew=2, label="FE, periodic" if k == 0 else None)
        for r, marker, dx in zip(group, ("o", "s"), (-0.1, 0.1)):
            ax.plot(k + dx, r[which], marker, color="C0" if r["rule"] == "harmonic" else "C1",
                    label=f"DEM, {r['rule']}" if k == 0 else None)
    ax.set_xticks(range(4), ["f 0.3, c 3", "f 0.3, c 10", "f 0.5, c 3", "f 0.5, c 10"])
    ax.set(ylabel=f"{which} CTE / matrix CTE", title=f"{which} (lines: Rosen-Hashin bounds)")
    ax.grid(True, alpha=0.3)
axes[0].legend(fontsize=8)
fig.suptitle("25 random fibres in a periodic cell (30 000 spheres), heated by 10 K under zero mean stress")
fig.tight_layout()
fig.savefig(os.path.join(here, "study.png"), dpi=120)
