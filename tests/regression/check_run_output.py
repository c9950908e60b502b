"""Opens a cobeam run folder with real readers: the ParaView series with meshio, series.csv with
numpy. Exits non-zero with a message on any inconsistency. Usage: check_run_output.py RUN_DIR"""
import json
import os
import sys
import xml.etree.ElementTree as ET

try:
    import meshio
    import numpy as np
except ImportError as e:  # a missing package is a failure, not a skip
    print(f"missing Python package ({e}): apt-get install python3-meshio python3-numpy")
    sys.exit(3)

run = sys.argv[1]
summary = json.load(open(os.path.join(run, "summary.json")))
n = summary["counts"]["particles"]
frames = ET.parse(os.path.join(run, "particles.pvd")).getroot().findall(".//DataSet")
if len(frames) < 2:
    sys.exit(f"expected at least 2 frames, found {len(frames)}")
last = None
for ds in frames:
    mesh = meshio.read(os.path.join(run, ds.get("file")))
    if mesh.points.shape != (n, 3):
        sys.exit(f"{ds.get('file')}: {mesh.points.shape[0]} points, summary says {n}")
    for field in ("displacement", "velocity", "radius", "phase", "alive", "stress", "stress_first_invariant"):
        if field not in mesh.point_data:
            sys.exit(f"{ds.get('file')}: no point field '{field}'")
    last = mesh
# The last frame's mean x displacement on the x_max layer must match series.csv's last row.
series = np.genfromtxt(os.path.join(run, "series.csv"), delimiter=",", names=True)
last_step = summary["steps"] if summary["solver"] == "explicit" else summary["increments"]  # static: one row per increment
if series["step"][-1] != last_step:
    sys.exit(f"series.csv ends at step {series['step'][-1]}, summary says {last_step}")
thickness = summary["face_layer_thickness"]
xmax = summary["box"]["hi"][0]
initial = last.points - last.point_data["displacement"]
layer = initial[:, 0] >= xmax - thickness
u_vtu = last.point_data["displacement"][layer, 0].mean()
u_csv = series["displacement_x_max_m"][-1]
if abs(u_vtu - u_csv) > 1e-9 * abs(u_csv):
    sys.exit(f"x_max displacement: VTU {u_vtu} vs series.csv {u_csv}")
print(f"ok: {len(frames)} frames of {n} particles, x_max displacement {u_vtu:.6g} m in both files")
