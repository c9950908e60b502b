"""cobeam.calibrate: the micro parameters and their check, as `cobeam calibrate` writes them."""
import json
import os

import cobeam
from conftest import SOURCE


def test_calibration_meets_its_targets_on_its_own_check(tmp_path):
    # examples/02 at 1500 spheres; the check is a fresh set of tensile tests with the parameters
    # found, so E within 1 % and nu within the search's tolerance 0.005 is the calibration's claim.
    case = cobeam.Case.load(os.path.join(SOURCE, "examples", "02_calibrate_silica", "case.toml"))
    case.set("packing.ls.particles", 1500)
    record = cobeam.calibrate(case, tmp_path, quiet=True)
    with open(tmp_path / "calibration.json") as f:
        assert json.load(f) == record
    silica = record["materials"]["silica"]
    assert abs(silica["check"]["youngs_modulus"] / 71e9 - 1) < 0.01
    assert abs(silica["check"]["poisson_ratio"] - 0.15) < 0.005
    assert silica["micro"]["youngs_modulus"] > 0 and silica["micro"]["radius_ratio"] > 0
