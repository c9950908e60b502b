#!/usr/bin/env python3
"""Plots a cobeam run's series.csv like the paper's Figs. 3-4: temperature change, macroscopic CTE
per axis (normalised by the bond CTE), free-face displacements and the reactions of the
constrained faces, against time.

Usage: tools/plot_series.py RUN_DIR [--out FILE.png|FILE.pdf|FILE.svg]
The title is the case's `title` key (else the run folder's name).
Needs python3-numpy and python3-matplotlib (Debian)."""
import argparse
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from figure_style import case_title, check_out, save  # noqa: E402

FACES = ["x_min", "x_max", "y_min", "y_max", "z_min", "z_max"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--out", help="PNG, PDF or SVG file (default RUN_DIR/series.png)")
    args = parser.parse_args()
    out = args.out or os.path.join(args.run_dir, "series.png")
    check_out("plot_series.py", out)
    s = np.genfromtxt(os.path.join(args.run_dir, "series.csv"), delimiter=",", names=True)
    summary = json.load(open(os.path.join(args.run_dir, "summary.json")))
    case = summary["case"]
    material = case["materials"][case["phases"]["default"]]
    alpha = material["cte"]
    t_ms = s["time_s"] * 1e3
    faces = case.get("boundary", {})
    kind = {f: faces.get(f, {}).get("type", "free") for f in FACES}

    fig, ax = plt.subplots(2, 2, figsize=(10, 7), constrained_layout=True)
    ax[0, 0].plot(t_ms, s["temperature_change_K"], "k")
    ax[0, 0].set(xlabel="time (ms)", ylabel="ΔT (K)", title="(a) temperature change")
    heated = np.abs(s["temperature_change_K"]) > 1e-3 * np.max(np.abs(s["temperature_change_K"]))
    for axis, colour in zip("xyz", ["C0", "C1", "C2"]):
        ax[0, 1].plot(t_ms[heated], s[f"cte_{axis}_per_K"][heated] / alpha, colour, label=f"α_{axis}")
    ax[0, 1].axhline(1.0, color="k", lw=0.8, ls="--", label="α_μ")
    ax[0, 1].set(xlabel="time (ms)", ylabel="α / α_μ", title="(b) macroscopic CTE")
    ax[0, 1].legend()
    for f in FACES:
        if kind[f] == "free":
            ax[1, 0].plot(t_ms, s[f"displacement_{f}_m"] * 1e6, label=f)
        else:
            ax[1, 1].plot(t_ms, s[f"reaction_{f}_N"], label=f)
    ax[1, 0].set(xlabel="time (ms)", ylabel="mean normal displacement (µm)", title="(c) free faces")
    ax[1, 1].set(xlabel="time (ms)", ylabel="reaction (N)", title="(d) constrained faces")
    for a in (ax[1, 0], ax[1, 1]):
        if a.lines:
            a.legend()
    n = summary["counts"]["particles"]
    if "dt" in summary:
        solver = f"explicit, dt = {summary['dt']:.3g} s"
    else:  # a static run: one row per equilibrium, drawn as points
        solver = f"static solver, {summary['increments']} increment(s) (time = the load time)"
        for a in ax.flat:
            a.set_xlabel("load time (ms)")
            for line in a.lines:
                if line.get_linestyle() != "--":
                    line.set_marker("o")
    fig.suptitle(f"{case_title(summary, args.run_dir)}\n{n} particles, {summary['counts']['bonds']} bonds; {solver}")
    save(fig, out)


if __name__ == "__main__":
    main()
