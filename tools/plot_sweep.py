#!/usr/bin/env python3
"""Plots a cobeam sweep (DIR/sweep.csv, written by `cobeam sweep`) like the paper's Fig. 6.

For a composite sweep (the table has the analytic.* columns): x = contrast c = alpha_i/alpha_m (log
scale), y = effective CTE / alpha_m; the DEM axial and transverse CTEs as markers, the
composite-cylinder (CCA) axial and transverse CTEs as lines, the unidirectional bounds as shaded bands
and the isotropic Hashin-Shtrikman/Levin bounds as dashed lines, each drawn when its columns exist.
When the contrast spans both sides of 1 the figure has two panels, c <= 1 and c >= 1, as in the paper.
For a homogeneous sweep (no analytic columns): cte_x/y/z against the swept value.

The legend sits beside the axes, so that it covers no data; the swept key labels the x axis with
its unit (sweep.json's param_unit); the title is the case's `title` (from the first run's
summary.json; else the folder of the case file).

With --fem FILE (a table with the columns contrast, fem_axial_relative, fem_transverse_relative,
such as examples/03_composite_cte_sweep/fem_sweep.py writes from `cobeam fem`) the FE cross-check
is drawn too, as dark dash-dotted lines with crosses; where the table also has fem_*_relative_at_gauge (the FE field
read on the DEM's face-layer planes, as the DEM reads its own), those as thin dashed lines.

Usage: tools/plot_sweep.py DIR [--fem FEM.csv] [--out FILE.png|FILE.pdf|FILE.svg]   (default DIR/sweep.png)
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

from figure_style import case_file_title, case_title, check_out, read_summary, save  # noqa: E402

TEXT_COLUMNS = ("value", "run_dir")


def fail(message):
    sys.exit(f"plot_sweep.py: error: {message}")


def read_table(path):
    """Returns (columns, {name: np.array}) with text columns as lists; empty cells are NaN."""
    if not os.path.isfile(path):
        fail(f"no sweep table '{path}' (made by `cobeam sweep CASE --param KEY --values ... --out DIR`)")
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        fail(f"{path}: empty file (no header)")
    header = rows[0]
    for required in ("index", "value"):
        if required not in header:
            fail(f"{path}:1: no '{required}' column in the header; is this a sweep.csv?")
    if len(rows) < 2:
        fail(f"{path}: the header has no rows under it (no run finished yet)")
    data = {name: [] for name in header}
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            fail(f"{path}:{line}: {len(row)} cells for {len(header)} columns")
        for name, cell in zip(header, row):
            if name in TEXT_COLUMNS:
                data[name].append(cell)
                continue
            try:
                data[name].append(float(cell) if cell.strip() else math.nan)
            except ValueError:
                fail(f"{path}:{line}: column '{name}': '{cell}' is not a number")
    return header, {k: (v if k in TEXT_COLUMNS else np.array(v)) for k, v in data.items()}


def has(data, name):
    return name in data and not isinstance(data[name], list) and np.any(np.isfinite(data[name]))


def matrix_cte(data):
    """alpha_m per run: analytic.matrix_cte, else recovered from the relative CTE."""
    if has(data, "analytic.matrix_cte"):
        return data["analytic.matrix_cte"]
    for axis in ("axial", "transverse"):
        if has(data, f"cte_{axis}_per_K") and has(data, f"cte_{axis}_relative"):
            return data[f"cte_{axis}_per_K"] / data[f"cte_{axis}_relative"]
    return None


def relative_dem(data, axis, alpha_m):
    if has(data, f"cte_{axis}_relative"):
        return data[f"cte_{axis}_relative"]
    return data[f"cte_{axis}_per_K"] / alpha_m


def read_fem(path):
    """The FE table: {"contrast", "axial", "transverse"} arrays sorted by contrast."""
    if not os.path.isfile(path):
        fail(f"--fem {path}: no such file")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    need = ("contrast", "fem_axial_relative", "fem_transverse_relative")
    if not rows or any(k not in rows[0] for k in need):
        fail(f"--fem {path}: expected the columns {', '.join(need)} and at least one row")
    try:
        table = np.array([[float(r[k]) for k in need] for r in rows])
    except ValueError as e:
        fail(f"--fem {path}: {e}")
    order = np.argsort(table[:, 0])
    fem = {"contrast": table[order, 0], "axial": table[order, 1], "transverse": table[order, 2]}
    for axis in ("axial", "transverse"):
        name = f"fem_{axis}_relative_at_gauge"
        if name in rows[0] and all(r[name].strip() for r in rows):
            fem[f"{axis}_at_gauge"] = np.array([float(r[name]) for r in rows])[order]
    return fem


def draw_fem(ax, fem, keep_contrast):
    keep = keep_contrast(fem["contrast"])
    for axis, colour in (("axial", "navy"), ("transverse", "darkred")):  # darker than the DEM's and CCA's
        ax.plot(fem["contrast"][keep], fem[axis][keep], "x-.", color=colour, lw=1, ms=6, label=f"FE {axis}")
        if f"{axis}_at_gauge" in fem:
            ax.plot(fem["contrast"][keep], fem[f"{axis}_at_gauge"][keep], "--", color=colour, lw=0.8,
                    label=f"FE {axis}, on the DEM's layer planes")


def draw_composite(ax, c, data, alpha_m, keep):
    o = np.argsort(c[keep])
    x = c[keep][o]

    def rel(name):
        return (data[name] / alpha_m)[keep][o]

    colours = {"axial": "C0", "transverse": "C3"}
    for axis, colour in colours.items():
        lo, hi = f"analytic.ud_{axis}_lower", f"analytic.ud_{axis}_upper"
        if has(data, lo) and has(data, hi):
            ax.fill_between(x, rel(lo), rel(hi), color=colour, alpha=0.15, lw=0, label=f"UD bounds, {axis}")
        if has(data, f"analytic.cca_{axis}"):
            ax.plot(x, rel(f"analytic.cca_{axis}"), "-", color=colour, lw=1.5, label=f"CCA {axis}")
        if has(data, f"analytic.schapery_{axis}"):
            ax.plot(x, rel(f"analytic.schapery_{axis}"), ":", color=colour, lw=1, label=f"Schapery {axis}")
    for name, label in (("analytic.hs_lower", "HS/Levin lower"), ("analytic.hs_upper", "HS/Levin upper")):
        if has(data, name):
            ax.plot(x, rel(name), "--", color="k", lw=1, label=label)
    for axis, colour in colours.items():
        if has(data, f"cte_{axis}_per_K") or has(data, f"cte_{axis}_relative"):
            y = relative_dem(data, axis, alpha_m)[keep][o]
            marker = "o" if axis == "axial" else "s"
            ax.plot(x, y, marker, color=colour, mfc="none", ms=6, label=f"DEM {axis}")
    ax.set_xscale("log")
    ax.set(xlabel="contrast c = α_i / α_m", ylabel="α_e / α_m")
    ax.grid(True, which="both", lw=0.3)


def plot_composite(data, fem=None):
    alpha_m = matrix_cte(data)
    if alpha_m is None:
        fail("the table has analytic columns but neither analytic.matrix_cte nor a relative CTE to normalise by")
    c = data["contrast"]
    if not np.all(np.isfinite(c)) or np.any(c <= 0):
        fail("the contrast column has empty or non-positive cells; it must be alpha_i/alpha_m > 0 for every run")
    below, above = c <= 1, c >= 1
    panels = [below, above] if np.any(c < 1) and np.any(c > 1) else [np.ones_like(c, dtype=bool)]
    fig, axes = plt.subplots(1, len(panels), figsize=(6 * len(panels), 4.8), constrained_layout=True, squeeze=False)
    for ax, keep, tag in zip(axes[0], panels, "ab"):
        draw_composite(ax, c, data, alpha_m, keep)
        if fem is not None:
            lo, hi = c[keep].min(), c[keep].max()
            draw_fem(ax, fem, lambda x: (x >= lo * (1 - 1e-9)) & (x <= hi * (1 + 1e-9)))
        if len(panels) == 2:
            ax.set_title(f"({tag}) c {'≤' if keep is below else '≥'} 1")
    axes[0][-1].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)
    return fig


def plot_homogeneous(data, param, unit):
    labels = data["value"]
    try:
        x = np.array([float(v) for v in labels])
        numeric = True
    except ValueError:
        x = data["index"]
        numeric = False
    # Sweeping a homogeneous sample's bond CTE: the macroscopic CTE must equal it, so the ratio is
    # shown beside the CTE itself.
    ratio = numeric and param.endswith(".cte") and np.all(x != 0)
    fig, axes = plt.subplots(1, 2 if ratio else 1, figsize=(12 if ratio else 6.4, 4.8), constrained_layout=True,
                             squeeze=False)
    ax = axes[0][0]
    o = np.argsort(x)
    for axis, colour, marker in zip("xyz", ("C0", "C1", "C2"), "o^s"):
        name = f"cte_{axis}_per_K"
        if has(data, name):
            ax.plot(x[o], data[name][o], marker + "-", color=colour, mfc="none", label=f"α_{axis}")
            if ratio:
                axes[0][1].plot(x[o], data[name][o] / x[o], marker + "-", color=colour, mfc="none", label=f"α_{axis}")
    if ratio:
        ax.plot(x[o], x[o], "k--", lw=0.8, label="bond CTE")
        axes[0][1].axhline(1.0, color="k", ls="--", lw=0.8, label="bond CTE")
        axes[0][1].set(xlabel=axis_label(param, unit), ylabel="macroscopic CTE / bond CTE")
    if numeric and np.all(x > 0) and x.max() / x.min() >= 10:
        for a in axes[0]:
            a.set_xscale("log")
        ax.set_yscale("log")
    if not numeric:
        ax.set_xticks(x, labels)
    ax.set(xlabel=axis_label(param, unit), ylabel="macroscopic CTE (1/K)")
    for a in axes[0]:
        a.grid(True, lw=0.3)
    if axes[0][-1].lines:
        axes[0][-1].legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)
    return fig


def axis_label(param, unit):
    """The swept key with its unit: "materials.silica.cte (1/K)"."""
    name = param or "value"
    return f"{name} ({unit})" if unit else name


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep_dir", help="the sweep's output folder (holds sweep.csv)")
    parser.add_argument("--fem", help="FE values to draw beside the DEM (contrast, fem_axial_relative, fem_transverse_relative)")
    parser.add_argument("--out", help="PNG, PDF or SVG file (default SWEEP_DIR/sweep.png)")
    args = parser.parse_args()
    out = args.out or os.path.join(args.sweep_dir, "sweep.png")
    check_out("plot_sweep.py", out)
    path = os.path.join(args.sweep_dir, "sweep.csv")
    header, data = read_table(path)
    record = {}
    try:
        with open(os.path.join(args.sweep_dir, "sweep.json")) as f:
            record = json.load(f)
    except (OSError, ValueError):
        pass  # the table alone is enough; the record only labels the axes and the title
    param, unit = record.get("param", ""), record.get("param_unit", "")
    first_run = os.path.join(args.sweep_dir, data["run_dir"][0]) if data.get("run_dir") else args.sweep_dir
    case_dir = os.path.dirname(os.path.abspath(record["case"])) if record.get("case") else args.sweep_dir
    summary = read_summary(first_run)
    title = case_title(summary, case_dir)
    if not summary and record.get("case"):
        title = case_file_title(record["case"]) or title
    analytic = [h for h in header if h.startswith("analytic.") and has(data, h)]
    if analytic and has(data, "contrast"):
        fig = plot_composite(data, read_fem(args.fem) if args.fem else None)
    else:
        if args.fem:
            fail("--fem needs a composite sweep (a table with the analytic columns and a contrast)")
        fig = plot_homogeneous(data, param, unit)
    n = len(data["value"])
    fig.suptitle(f"{title}\nsweep of {param or 'a key'}: {n} run{'s' if n != 1 else ''}")
    save(fig, out)


if __name__ == "__main__":
    main()
