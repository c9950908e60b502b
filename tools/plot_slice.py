#!/usr/bin/env python3
"""Draws a cobeam cutting-plane slab (a slice CSV) as a stress map like the paper's Fig. 7.

Each particle of the slab is a filled circle at its in-plane coordinates (u, v) with its radius to
scale, coloured by a Zhou stress field in MPa (or, with --field temperature, the temperature change
in K: a conducting run's field): the first invariant tr(sigma) (default; drawn as its
positive part max(0, tr), as the paper does), the mean stress tr(sigma)/3 or von Mises, on the
perceptually uniform viridis scale. Removed particles (alive = 0) are light grey. --outline-phases
outlines the particles of every phase but the default one (phase 0), which shows the inclusion's
boundary. The title is the case's `title` (from RUN_DIR/summary.json, the slice being in
RUN_DIR/slices/; else the run folder's name) over the slab's step, time and temperature change.

Usage: tools/plot_slice.py FILE.csv [--out FILE.png|FILE.pdf|FILE.svg] [--field first_invariant|mean|von_mises|temperature]
                           [--positive-part | --no-positive-part] [--outline-phases] [--vmin MPA] [--vmax MPA]
Needs python3-numpy and python3-matplotlib (Debian)."""
import argparse
import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

from figure_style import FIELD_MAP, case_title, check_out, read_summary, save  # noqa: E402

# field: (column, name, scale to the unit drawn, unit)
FIELDS = {
    "first_invariant": ("stress_first_invariant_Pa", "tr(σ)", 1e-6, "MPa"),
    "mean": ("stress_mean_Pa", "tr(σ)/3", 1e-6, "MPa"),
    "von_mises": ("stress_von_mises_Pa", "von Mises stress", 1e-6, "MPa"),
    "temperature": ("temperature_change_K", "temperature change ΔT", 1.0, "K"),
}
GEOMETRY = ("u_m", "v_m", "radius_m", "phase", "alive")


def fail(message):
    sys.exit(f"plot_slice.py: error: {message}")


def read_slice(path, field_column):
    """Returns (comment, {column: np.array}); every cell must be a number."""
    if not os.path.isfile(path):
        fail(f"no slice file '{path}'")
    with open(path, newline="") as f:
        lines = f.read().splitlines()
    if not lines or not lines[0].startswith("# "):
        fail(f"{path}:1: expected the comment line '# slice normal ...'")
    if len(lines) < 2:
        fail(f"{path}:2: expected the header line (id,u_m,v_m,...)")
    header = next(csv.reader([lines[1]]))
    needed = GEOMETRY + (field_column,)
    missing = [c for c in needed if c not in header]
    if missing:
        fail(f"{path}:2: the header lacks {', '.join(missing)}")
    data = {c: [] for c in header}
    for line, row in enumerate(csv.reader(lines[2:]), start=3):
        if not row:
            continue  # a trailing blank line
        if len(row) != len(header):
            fail(f"{path}:{line}: {len(row)} cells for {len(header)} columns")
        for c, cell in zip(header, row):
            try:
                data[c].append(float(cell))
            except ValueError:
                fail(f"{path}:{line}: column '{c}': '{cell}' is not a number")
    if not data["u_m"]:
        fail(f"{path}: no particles in the slab")
    data = {c: np.array(v) for c, v in data.items()}
    if np.any(data["radius_m"] <= 0):
        line = 3 + int(np.argmax(data["radius_m"] <= 0))
        fail(f"{path}:{line}: radius_m must be > 0")
    return lines[0][2:].strip(), data


def slab_caption(comment):
    """The slab's place and moment from the CSV's comment line, in words."""
    found = re.search(r"slice normal (\w+) at (\S+) m, thickness (\S+) m, step (\d+), time (\S+) s, "
                      r"temperature_change (\S+) K", comment)
    if not found:
        return comment
    normal, at, thickness, step, time, dT = found.groups()
    return (f"slab {normal} = {float(at) * 1e3:g} mm ({float(thickness) * 1e3:.3g} mm thick), step {step}, "
            f"t = {float(time) * 1e3:.4g} ms, ΔT = {float(dT):+.4g} K")


def circles(ax, u, v, r, **style):
    """Circles of radius r in data units (they scale with the axes, unlike scatter markers)."""
    d = 2 * r
    coll = EllipseCollection(d, d, np.zeros_like(d), units="xy", offsets=np.column_stack([u, v]),
                             offset_transform=ax.transData, **style)
    ax.add_collection(coll)
    return coll


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("slice_csv", help="slice CSV written by cobeam (first line a '# ' comment, then the header)")
    parser.add_argument("--out", help="PNG, PDF or SVG file (default: the CSV's name with .png)")
    parser.add_argument("--field", choices=FIELDS, default="first_invariant",
                        help="stress field, or the temperature change (default %(default)s)")
    parser.add_argument("--positive-part", action=argparse.BooleanOptionalAction, default=None,
                        help="draw max(0, value) (default: on for first_invariant, as in the paper; off otherwise)")
    parser.add_argument("--outline-phases", action="store_true", help="outline particles of phase != 0")
    parser.add_argument("--vmin", type=float, help="colour scale minimum (MPa; K for the temperature)")
    parser.add_argument("--vmax", type=float, help="colour scale maximum (MPa; K for the temperature)")
    args = parser.parse_args()
    out = args.out or os.path.splitext(args.slice_csv)[0] + ".png"
    check_out("plot_slice.py", out)

    column, name, scale, unit = FIELDS[args.field]
    positive = args.field == "first_invariant" if args.positive_part is None else args.positive_part
    comment, d = read_slice(args.slice_csv, column)
    value = d[column] * scale
    if positive:
        value = np.maximum(value, 0.0)
    alive = d["alive"] != 0
    u, v, r = d["u_m"], d["v_m"], d["radius_m"]

    # The figure follows the slab's shape (a thin plate's section is wide and low), 7 x 6 in at most.
    aspect = np.ptp(v) / max(np.ptp(u), 1e-300) if len(u) > 1 else 1.0
    fig, ax = plt.subplots(figsize=(7, min(6.0, max(3.0, 5.95 * aspect + 1.6))), constrained_layout=True)
    live = circles(ax, u[alive], v[alive], r[alive], cmap=FIELD_MAP, linewidths=0)
    live.set_array(value[alive])
    vmin = args.vmin if args.vmin is not None else (value[alive].min() if alive.any() else 0.0)
    vmax = args.vmax if args.vmax is not None else (value[alive].max() if alive.any() else 1.0)
    live.set_clim(vmin, vmax if vmax > vmin else vmin + 1e-12)
    if (~alive).any():
        circles(ax, u[~alive], v[~alive], r[~alive], facecolors="0.85", linewidths=0)
    if args.outline_phases:
        other = d["phase"] != 0
        if other.any():
            circles(ax, u[other], v[other], r[other], facecolors="none", edgecolors="0.45", linewidths=0.6)
    # Collections do not enter autoscaling: set the limits from the circles' extent.
    pad = 0.02 * max(np.ptp(u + r), np.ptp(v + r), r.max())
    ax.set_xlim((u - r).min() - pad, (u + r).max() + pad)
    ax.set_ylim((v - r).min() - pad, (v + r).max() + pad)
    ax.set_aspect("equal")
    axes = re.search(r"in-plane axes (\w+) (\w+)", comment)
    ax.set_xlabel(f"{axes.group(1) if axes else 'u'} (m)")
    ax.set_ylabel(f"{axes.group(2) if axes else 'v'} (m)")
    label = f"positive part of {name}" if positive else name
    fig.colorbar(live, ax=ax, label=f"{label} ({unit})")
    removed = int((~alive).sum())
    if removed:
        ax.legend(handles=[Patch(facecolor="0.85", label=f"removed ({removed})")], loc="upper left",
                  bbox_to_anchor=(0.0, -0.08), frameon=False, fontsize=9)
    run_dir = os.path.dirname(os.path.dirname(os.path.abspath(args.slice_csv)))
    ax.set_title(f"{case_title(read_summary(run_dir), run_dir)}\n{slab_caption(comment)}", fontsize=10)
    save(fig, out)


if __name__ == "__main__":
    main()
