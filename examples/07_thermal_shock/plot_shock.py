#!/usr/bin/env python3
"""Thermal shock of example 07: surface cracks against the quench dT, with Hasselman's estimate.

Reads a sweep of case.toml over temperature.faces.z_max.ambient (`cobeam sweep ... --out DIR`) and
the equibiaxial strength run of strength.toml (`cobeam run strength.toml --out S`). Per run: the
RDEF removals (damage/removals.csv, orphans left out), grouped into cracks: removed particles
closer than 1.5 mean diameters are linked, and a group of 3 or more is a crack; its depth is the
distance of its deepest centre below the cooled face. The strength is the peak of the mean of the
two pulled faces' reactions over their sections.

Hasselman's critical quench: dT_c = sigma_f (1 - nu) / (E alpha) / s*(Bi), Bi = h a / lambda (a the
plate's half thickness, the box's z size), with the plate's largest surface stress over its
value at Bi -> infinity, s*(Bi) = 1 / (1.5 + 3.25 / Bi - 0.5 exp(-16 / Bi)) (Manson's fit).

The figure: (a) cracks and removed particles against the quench dT, (b) the deepest and the mean
crack depth, (c) the cooled face seen from above at one quench (--map K; default: the largest dT
of the sweep): every removal at its (x, y), coloured by its depth.

Writes DIR/shock.csv and DIR/shock.png (or --out FILE.png|.pdf|.svg).
Usage: plot_shock.py SWEEP_DIR --strength-run S [--map K] [--out FILE]
Needs python3-numpy and python3-matplotlib (Debian)."""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from figure_style import FIELD_MAP, case_title, check_out, read_summary, save  # noqa: E402

LINK = 1.5        # mean diameters: removed particles this close belong to one crack
SMALLEST = 3      # particles in the smallest group counted as a crack


def fail(message):
    sys.exit(f"plot_shock.py: error: {message}")


def cracks(points, link):
    """Groups of points closer than `link` (union-find on all pairs: the removals are few)."""
    parent = list(range(len(points)))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i in range(len(points)):
        close = np.nonzero(np.linalg.norm(points[i + 1:] - points[i], axis=1) < link)[0]
        for j in close + i + 1:
            parent[root(i)] = root(int(j))
    groups = {}
    for i in range(len(points)):
        groups.setdefault(root(i), []).append(i)
    return [g for g in groups.values() if len(g) >= SMALLEST]


def run_record(run_dir):
    summary = read_summary(run_dir)
    if not summary:
        fail(f"{run_dir}: no summary.json (the run did not finish)")
    diameter = 2 * summary["mean_radius"]
    face = summary["box"]["hi"][2]
    path = os.path.join(run_dir, "damage", "removals.csv")
    rows = [r for r in csv.DictReader(open(path))] if os.path.isfile(path) else []
    rows = [r for r in rows if r["orphan"] == "0"]
    points = np.array([[float(r["x_m"]), float(r["y_m"]), float(r["z_m"])] for r in rows]).reshape(-1, 3)
    groups = cracks(points, LINK * diameter)
    depths = [face - points[g, 2].min() for g in groups]
    return points, face, {"removed": len(rows), "cracks": len(groups),
            "max_depth_mm": 1e3 * max(depths) if depths else 0.0,
            "mean_depth_mm": 1e3 * float(np.mean(depths)) if depths else 0.0,
            "first_removal_s": min((float(r["time_s"]) for r in rows), default=float("nan")),
            "diameter_mm": 1e3 * diameter}


def strength(run_dir):
    """Peak equibiaxial stress of the strength run, Pa, and the removals at the peak."""
    summary = read_summary(run_dir)
    if not summary:
        fail(f"{run_dir}: no summary.json (run strength.toml first)")
    lo, hi = summary["box"]["lo"], summary["box"]["hi"]
    size = [h - l for h, l in zip(hi, lo)]
    rows = list(csv.DictReader(open(os.path.join(run_dir, "series.csv"))))
    stress = [0.5 * (float(r["reaction_x_max_N"]) / (size[1] * size[2]) +
                     float(r["reaction_y_max_N"]) / (size[0] * size[2])) for r in rows]
    k = int(np.argmax(stress))
    return stress[k], int(rows[k]["removed_particles"])


def hasselman(case, sigma_f):
    """dT_c at Bi -> infinity (R) and at the case's Biot number, and Bi."""
    material = next(iter(case["materials"].values()))
    e, nu, alpha, lam = (material[k] for k in ("youngs_modulus", "poisson_ratio", "cte", "conductivity"))
    h = case["temperature"]["faces"]["z_max"]["h"]
    a = case["packing"]["box"][5] - case["packing"]["box"][2]
    bi = h * a / lam
    s_star = 1 / (1.5 + 3.25 / bi - 0.5 * math.exp(-16 / bi))
    r = sigma_f * (1 - nu) / (e * alpha)
    return r, r / s_star, bi


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("sweep_dir")
    p.add_argument("--strength-run", required=True, help="run folder of strength.toml")
    p.add_argument("--map", type=float, help="quench dT (K) of the run whose cooled face panel (c) shows")
    p.add_argument("--out", help="figure file (default SWEEP_DIR/shock.png)")
    a = p.parse_args()
    out = a.out or os.path.join(a.sweep_dir, "shock.png")
    check_out("plot_shock.py", out)
    sweep = json.load(open(os.path.join(a.sweep_dir, "sweep.json")))
    if sweep.get("param") != "temperature.faces.z_max.ambient":
        fail(f"{a.sweep_dir}: a sweep of temperature.faces.z_max.ambient is needed, not {sweep.get('param')}")
    runs = [r for r in sweep["runs"] if os.path.isfile(os.path.join(a.sweep_dir, r["run_dir"], "summary.json"))]
    if not runs:
        fail(f"{a.sweep_dir}: no finished run")
    records, removals = [], {}
    for r in runs:
        points, face, rec = run_record(os.path.join(a.sweep_dir, r["run_dir"]))
        rec["quench_K"] = -float(r["value"])
        records.append(rec)
        removals[rec["quench_K"]] = (points, face)
    records.sort(key=lambda rec: rec["quench_K"])
    shown = a.map if a.map is not None else max(removals)
    if shown not in removals:
        fail(f"--map {shown:g}: no run of the sweep at that quench (have {sorted(removals)})")
    first = read_summary(os.path.join(a.sweep_dir, runs[0]["run_dir"]))
    sigma_f, at_peak = strength(a.strength_run)
    r_inf, r_bi, bi = hasselman(first["case"], sigma_f)

    with open(os.path.join(a.sweep_dir, "shock.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(records[0].keys()))
        w.writeheader()
        w.writerows(records)
    print(f"equibiaxial strength {sigma_f / 1e6:.1f} MPa ({at_peak} removals at the peak); Bi = {bi:.2f}; "
          f"Hasselman R = {r_inf:.1f} K, with the Biot correction {r_bi:.1f} K")
    for rec in records:
        print(f"quench {rec['quench_K']:5.0f} K: {rec['removed']:4d} removed, {rec['cracks']:3d} cracks, "
              f"deepest {rec['max_depth_mm']:.2f} mm, mean {rec['mean_depth_mm']:.2f} mm")

    dT = [rec["quench_K"] for rec in records]
    fig, (left, right, top) = plt.subplots(1, 3, figsize=(15, 4.3), constrained_layout=True,
                                           gridspec_kw={"width_ratios": [1, 1, 0.9]})
    for ax in (left, right):
        ax.axvspan(180, 220, color="0.85", label="alumina into water, experiments (about 200 K)")
        ax.axvline(r_bi, color="C3", ls="--", label=f"Hasselman R / s*(Bi = {bi:.1f}) = {r_bi:.0f} K")
        ax.set_xlabel("quench dT = T0 - T_water (K)")
    left.plot(dT, [rec["cracks"] for rec in records], "o-", color="C0", label="cracks (3 or more removals)")
    left.set_ylabel("cracks")
    twin = left.twinx()
    twin.plot(dT, [rec["removed"] for rec in records], "s:", color="C2", label="removed particles")
    twin.set_ylabel("removed particles", color="C2")
    lines, labels = left.get_legend_handles_labels()
    more, more_labels = twin.get_legend_handles_labels()
    left.legend(lines + more, labels + more_labels, fontsize=7, loc="upper left")
    right.plot(dT, [rec["max_depth_mm"] for rec in records], "o-", label="deepest crack")
    right.plot(dT, [rec["mean_depth_mm"] for rec in records], "s--", label="mean crack depth")
    right.set_ylabel("depth below the cooled face (mm)")
    right.legend(fontsize=7, loc="upper left")
    points, face = removals[shown]
    box = first["box"]
    dots = top.scatter(1e3 * points[:, 0], 1e3 * points[:, 1], c=1e3 * (face - points[:, 2]), s=6, cmap=FIELD_MAP,
                       vmin=0)
    top.set_xlim(1e3 * box["lo"][0], 1e3 * box["hi"][0])
    top.set_ylim(1e3 * box["lo"][1], 1e3 * box["hi"][1])
    top.set_aspect("equal")
    top.set_xlabel("x (mm)")
    top.set_ylabel("y (mm)")
    top.set_title(f"removals seen from the cooled face, quench {shown:g} K", fontsize=8)
    fig.colorbar(dots, ax=top, label="depth below the cooled face (mm)")
    for ax, letter in zip((left, right, top), "abc"):
        ax.text(0.0, 1.02, f"({letter})", transform=ax.transAxes, fontsize=9)
    fig.suptitle(f"{case_title(first, a.sweep_dir)}: strength {sigma_f / 1e6:.0f} MPa, "
                 f"diameter {records[0]['diameter_mm']:.2f} mm", fontsize=9)
    save(fig, out)
    print(f"wrote {out} and {os.path.join(a.sweep_dir, 'shock.csv')}")


if __name__ == "__main__":
    main()
