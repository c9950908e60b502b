"""A packing made in numpy and run: a jittered FCC lattice of silica spheres, heated by 10 K with
symmetric faces x, y, z = 0 and the others free. A homogeneous solid so held would expand by its
bond CTE and carry no stress, if the held face were flat. The symmetric faces hold every particle
of their layer at zero normal displacement, and the jitter puts those particles at different
depths, which a uniform expansion would move by different amounts: the cube falls about 0.1 %
short of the bond CTE, and the stress this builds in the held layers dies away into the interior.

    PYTHONPATH=build/python python3 examples/python/numpy_packing.py   # a few seconds
"""
import os
import numpy as np
import cobeam

rng = np.random.default_rng(7)
n, a = 8, 0.0125  # FCC cells per edge and the cell size (m): a 0.1 m cube, 2048 sites
cell = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]]) + 0.25
sites = (np.stack(np.meshgrid(*[np.arange(n)] * 3, indexing="ij"), -1).reshape(-1, 1, 3) + cell).reshape(-1, 3) * a
jitter = 0.04 * a
centres = sites + rng.uniform(-jitter, jitter, sites.shape)
radii = np.full(len(centres), a / (2 * np.sqrt(2)) - np.sqrt(3) * jitter)  # no two spheres overlap
packing = cobeam.Packing(centres, radii, [[0, 0, 0], [n * a] * 3])
print(packing)

here = os.path.dirname(os.path.abspath(__file__))
case = cobeam.Case.load(os.path.join(here, "..", "01_silica_cte", "case.toml")).set("solver", "static")
run = cobeam.run(case.use_packing(packing), "out/python_numpy_packing", quiet=True)
alpha = case.get("materials.silica.cte")
print(f"CTE / bond CTE per axis: {run.cte / alpha}")
frame = run.frames[-1]
trace, depth = np.trace(frame.stress, axis1=1, axis2=2), frame.positions.min(axis=1)  # from the held faces
print(f"{len(trace)} particles at dT = {frame.temperature[0]:g} K; E alpha dT = {71e9 * alpha * 10:.3g} Pa (silica, E 71 GPa)")
for lo, hi in [(0, 0.005), (0.005, 0.01), (0.01, 0.02), (0.02, 0.03), (0.03, 0.1)]:
    band = (depth >= lo) & (depth < hi)
    print(f"  {lo * 1e3:4.0f}-{hi * 1e3:3.0f} mm from the held faces: max |tr sigma| {np.abs(trace[band]).max():.3g} Pa")
