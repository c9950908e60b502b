"""examples/python: the numpy packing runs and tells what it promises (the study script takes
minutes and draws the committed figure, so it is not run here)."""
import os
import re
import subprocess
import sys

from conftest import SOURCE


def test_the_numpy_packing_example(tmp_path):
    script = os.path.join(SOURCE, "examples", "python", "numpy_packing.py")
    out = subprocess.run([sys.executable, script], cwd=tmp_path, capture_output=True, text=True, env=os.environ)
    assert out.returncode == 0, out.stderr
    ratios = [float(v) for v in re.search(r"per axis: \[([^\]]*)\]", out.stdout).group(1).split()]
    assert all(0.995 < r < 1.0 for r in ratios)  # within the held faces' 0.1 % of the bond CTE, and below it
    stresses = [float(v) for v in re.findall(r"max \|tr sigma\| (\S+) Pa", out.stdout)]
    assert len(stresses) == 5 and stresses[-1] < 0.2 * stresses[0]  # the held layers' stress dies away inward
