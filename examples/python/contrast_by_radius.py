"""Effective CTE of the fibre composite against the contrast c = alpha_i / alpha_m, for three fibre
radii (two keys swept from Python; the paper's Fig. 6 with the radius as the second key).

    PYTHONPATH=build/python python3 examples/python/contrast_by_radius.py   # about 2 minutes on 2 cores
"""
import os
import matplotlib; matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import cobeam

here = os.path.dirname(os.path.abspath(__file__))
case = cobeam.Case.load(os.path.join(here, "..", "03_composite_cte_sweep", "quick.toml")).set("solver", "static")
case.use_packing(cobeam.pack(case, quiet=True))  # one packing for every run; phases follow the radius
contrasts, radii = np.geomspace(0.01, 100, 9), [0.0125, 0.025, 0.0375]
fig, axes = plt.subplots(1, 2, figsize=(10, 4.8))
for radius, colour in zip(radii, ["C0", "C1", "C2"]):
    rows = []
    for c in contrasts:
        case.update({"materials.metal.cte": c * 7.5e-6, "phases.inclusions.0.radius": radius})
        s = cobeam.run(case, f"out/python_study/r{radius}_c{c:.3g}", quiet=True).summary
        rows.append([s["cte_axial_relative"], s["cte_transverse_relative"]])
    rows = np.array(rows)
    f = np.pi * radius**2 / 0.1**2
    for ax, low in zip(axes, [contrasts <= 1, contrasts >= 1]):
        ax.plot(contrasts[low], rows[low, 0], "o-", color=colour, label=f"axial, f = {f:.3f}")
        ax.plot(contrasts[low], rows[low, 1], "s--", color=colour, label=f"transverse, f = {f:.3f}")
for ax, title in zip(axes, ["(a) $c_\\alpha < 1$", "(b) $c_\\alpha > 1$"]):
    ax.set(xscale="log", xlabel="$c_\\alpha = \\alpha_i / \\alpha_m$", ylabel="$\\alpha_e / \\alpha_m$", title=title)
    ax.grid(True, which="both", alpha=0.3)
axes[1].set_yscale("log"), fig.legend(*axes[1].get_legend_handles_labels(), loc="lower center", ncol=3, fontsize=8)
fig.suptitle("Fibre along x in the free cube (symmetric faces x, y, z = 0): 5000 spheres, static solver")
fig.tight_layout(rect=(0, 0.12, 1, 1)), fig.savefig(os.path.join(here, "contrast_by_radius.png"), dpi=120)
