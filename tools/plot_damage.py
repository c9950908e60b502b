#!/usr/bin/env python3
"""Draws the damage history of a cobeam run (RDEF: particles removed when their stress exceeds a limit).

Reads RUN_DIR/series.csv and, if present, RUN_DIR/damage/removals.csv and RUN_DIR/summary.json, and
draws one figure:
  (a) damage counts against the step or the temperature change: removed_particles, broken_bonds,
      interface_springs_damaged, interface_springs_broken (those present and not all zero);
  (b) energies against the same x: elastic, kinetic, thermal work, damping dissipation, removal,
      breakage and interface dissipation (those present);
  (c) when there are removals: a polar scatter of the removed matrix particles (polar angle about the
      inclusion's axis, radial distance in mm) coloured by the temperature change at removal, with the
      interface radius (summary.json damage.crack_analysis.interface_radius) when known.
The matrix phase is summary.json damage.crack_analysis.options.matrix_phase, else 0.
See docs/damage_crack_analysis.md.

With --x temperature, a run that cools is drawn against the cooling -ΔT, so that the loading
runs left to right in every case. The title is the case's `title` (else the run folder's name).

Usage: tools/plot_damage.py RUN_DIR [--out FILE.png|FILE.pdf|FILE.svg] [--x step|temperature]
Default output RUN_DIR/damage.png. A missing series.csv exits with code 2.
Needs python3-numpy and python3-matplotlib (Debian)."""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from figure_style import FIELD_MAP, case_title, check_out, save  # noqa: E402

COUNTS = ("removed_particles", "broken_bonds", "interface_springs_damaged", "interface_springs_broken")
ENERGIES = ("elastic_energy_J", "kinetic_energy_J", "thermal_work_J", "damping_dissipation_J", "removal_energy_J",
            "breakage_energy_J", "interface_dissipation_J")
X_COLUMNS = {"step": ("step", "step"), "temperature": ("temperature_change_K", "temperature change ΔT (K)")}
REMOVAL_COLUMNS = ("phase", "polar_angle_rad", "radial_distance_m", "temperature_change_K")


def fail(message):
    print(f"plot_damage.py: error: {message}", file=sys.stderr)
    sys.exit(2)


def read_table(path):
    """{column: np.array of floats}; a cell that is not a number is NaN, a short row is padded."""
    with open(path, newline="") as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    if not rows:
        fail(f"'{path}' is empty (expected a header line)")
    header, body = rows[0], [r for r in rows[1:] if r]
    data = {}
    for k, name in enumerate(header):
        values = []
        for r in body:
            try:
                values.append(float(r[k]) if k < len(r) else np.nan)
            except ValueError:
                values.append(np.nan)
        data[name.strip()] = np.array(values, dtype=float)
    return data


def read_summary(run_dir):
    """(summary.json as a dict, its damage.crack_analysis); {} for what is missing."""
    path = os.path.join(run_dir, "summary.json")
    if not os.path.isfile(path):
        return {}, {}
    try:
        with open(path) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        print(f"plot_damage.py: warning: cannot read '{path}' ({e}); drawing without it", file=sys.stderr)
        return {}, {}
    if not isinstance(summary, dict):
        return {}, {}
    crack = summary.get("damage", {}).get("crack_analysis", {})
    return summary, crack if isinstance(crack, dict) else {}


def drawable(values):
    finite = values[np.isfinite(values)]
    return finite.size > 0 and np.any(finite != 0)


def line_panel(ax, x, x_label, series, columns, empty_text, y_label, title):
    """Draws series[c] against x for each (column, label), or empty_text when there is none."""
    for c, label in columns:
        ax.plot(x, series[c], label=label)
    if columns:
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, empty_text, ha="center", va="center", transform=ax.transAxes)
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    ax.set_title(title)
    ax.grid(alpha=0.3)


def main():
    parser = argparse.ArgumentParser(description="Damage counts, energies and removed particles of a cobeam run.")
    parser.add_argument("run_dir", metavar="RUN_DIR", help="a cobeam run folder (with series.csv)")
    parser.add_argument("--out", help="PNG, PDF or SVG file (default RUN_DIR/damage.png)")
    parser.add_argument("--x", choices=sorted(X_COLUMNS), default="step", help="abscissa of (a) and (b)")
    args = parser.parse_args()
    out = args.out or os.path.join(args.run_dir, "damage.png")
    check_out("plot_damage.py", out)

    series_path = os.path.join(args.run_dir, "series.csv")
    if not os.path.isfile(series_path):
        fail(f"no series file '{series_path}'")
    series = read_table(series_path)
    x_column, x_label = X_COLUMNS[args.x]
    if x_column not in series:
        fail(f"'{series_path}' has no column '{x_column}' for --x {args.x}")
    x = series[x_column]
    if args.x == "temperature" and np.nanmax(x) <= 0 < -np.nanmin(x):  # a cooling run
        x, x_label = -x, "cooling −ΔT (K)"

    summary, crack = read_summary(args.run_dir)
    removals = None
    removals_path = os.path.join(args.run_dir, "damage", "removals.csv")
    if os.path.isfile(removals_path):
        removals = read_table(removals_path)
        missing = [c for c in REMOVAL_COLUMNS if c not in removals]
        if missing:
            fail(f"'{removals_path}' lacks the column(s) {', '.join(missing)}")
        matrix_phase = crack.get("options", {}).get("matrix_phase", 0)
        keep = removals["phase"] == matrix_phase
        removals = {c: v[keep] for c, v in removals.items()}
        if removals["phase"].size == 0:
            removals = None

    panels = 3 if removals is not None else 2
    fig = plt.figure(figsize=(5.2 * panels, 4.4))
    line_panel(fig.add_subplot(1, panels, 1), x, x_label, series,
               [(c, c.replace("_", " ")) for c in COUNTS if c in series and drawable(series[c])],
               "no damage", "count", "(a) damage")
    line_panel(fig.add_subplot(1, panels, 2), x, x_label, series,
               [(c, c[: -len("_J")].replace("_", " ")) for c in ENERGIES if c in series and drawable(series[c])],
               "no energy columns", "energy (J)", "(b) energies")

    if removals is not None:
        ax_polar = fig.add_subplot(1, panels, 3, projection="polar")
        r_mm = removals["radial_distance_m"] * 1e3
        points = ax_polar.scatter(removals["polar_angle_rad"], r_mm, c=removals["temperature_change_K"], s=6,
                                  cmap=FIELD_MAP)
        fig.colorbar(points, ax=ax_polar, pad=0.1, label="ΔT at removal (K)")
        radius = crack.get("interface_radius")
        if isinstance(radius, (int, float)) and radius > 0:
            theta = np.linspace(0, 2 * np.pi, 361)
            ax_polar.plot(theta, np.full_like(theta, radius * 1e3), "k--", lw=1, label="interface")
            ax_polar.legend(fontsize=8, loc="lower left", bbox_to_anchor=(-0.15, -0.15))
        finite = r_mm[np.isfinite(r_mm)]
        r_top = max(finite.max() if finite.size else 0.0, radius * 1e3 if isinstance(radius, (int, float)) else 0.0)
        ax_polar.set_rlim(0, 1.05 * r_top if r_top > 0 else 1.0)
        ax_polar.set_title(f"(c) removed matrix particles ({r_mm.size}), r in mm", fontsize=10)

    fig.suptitle(case_title(summary, args.run_dir))
    fig.tight_layout()
    save(fig, out)


if __name__ == "__main__":
    main()
