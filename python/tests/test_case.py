"""Case: reading, setting and checking keys, with the command line's messages; dicts and TOML
round trips."""
import glob
import math
import os

import pytest

import cobeam
from conftest import EXAMPLE_01, SOURCE, cli


def test_load_gives_every_default():
    case = cobeam.Case.load(EXAMPLE_01)
    d = case.to_dict()
    assert d["packing"]["ls"]["particles"] == 4000
    assert "duration" not in d["temperature"] and "safety_factor" in case.to_dict(defaults=True)["dynamics"]
    assert case.get("materials.silica.cte") == 2.25e-5
    assert case.get("dynamics.damping.kind") == "local"
    assert case.get("no.such.key") is None
    assert case.file == os.path.abspath(EXAMPLE_01)


def test_set_is_an_override_the_command_line_takes():
    case = cobeam.Case.load(EXAMPLE_01).set("packing.ls.particles", 30000).set("materials.silica", {"cte": 1e-5})
    assert case.get("packing.ls.particles") == 30000
    assert case.get("materials.silica.cte") == 1e-5
    assert case.overrides == ["packing.ls.particles=30000", "materials.silica.cte=1e-05"]
    assert case.command_line().endswith("--set 'packing.ls.particles=30000' --set 'materials.silica.cte=1e-05'")


def test_an_unknown_key_is_refused_with_the_command_lines_message():
    case = cobeam.Case.load(EXAMPLE_01)
    with pytest.raises(cobeam.CaseError) as err:
        case.set("packing.ls.particle", 100)
    cmd = cli("run", EXAMPLE_01, "--set", "packing.ls.particle=100", "--out", "/tmp/cobeam_pytest_unused")
    assert cmd.returncode == 2
    assert cmd.stderr.strip() == "error: " + str(err.value)
    assert "did you mean 'particles'" in str(err.value)
    assert case.overrides == []  # a refused value is not kept


def test_a_bad_file_reports_every_problem_with_its_line(tmp_path):
    text = open(EXAMPLE_01).read().replace("particles = 4000", "particles = -5").replace("[dynamics]", "[dynamcs]")
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    with pytest.raises(cobeam.CaseError) as err:
        cobeam.Case.load(bad)
    message = str(err.value)
    assert "(2 problems)" in message
    assert f"{bad}:15:" in message and "packing.ls.particles" in message
    assert "did you mean 'dynamics'" in message
    assert cli("run", str(bad)).stderr.strip() == "error: " + message
    assert isinstance(err.value, cobeam.Error)


def test_type_and_range_are_checked_at_set_the_rest_at_check():
    case = cobeam.Case.load(EXAMPLE_01)
    with pytest.raises(cobeam.CaseError, match="dynamics.duration"):
        case.set("dynamics.duration", "long")
    with pytest.raises(cobeam.CaseError, match="dynamics.duration"):
        case.set("dynamics.duration", -1.0)
    case.set("packing.source", "file")  # needs packing.file: a check between keys, made later
    with pytest.raises(cobeam.CaseError, match="packing.file"):
        case.check()


@pytest.mark.parametrize("path", sorted(glob.glob(os.path.join(SOURCE, "examples", "*", "*.toml"))))
def test_every_example_survives_dict_and_toml(path):
    d = cobeam.Case.load(path).to_dict()
    # from a dict the relative paths are read from the working directory: run it from the case's
    old = os.getcwd()
    os.chdir(os.path.dirname(path))
    try:
        again = cobeam.Case.from_dict(d)
        assert again.to_dict() == d
    finally:
        os.chdir(old)


def test_numbers_keep_every_bit_and_integers_stay_integers():
    values = [0.1 + 0.2, 1e-5, 2.25e-5 / 3, 9999.999999999998, 5e-324, -0.0]
    case = cobeam.Case.load(EXAMPLE_01)
    for v in values:
        case.set("temperature.ramp_to", v)
        got = case.get("temperature.ramp_to")
        assert got == v and math.copysign(1, got) == math.copysign(1, v)
    d = case.to_dict()
    d["temperature"]["ramp_to"] = 0.1 + 0.2
    assert cobeam.Case.from_dict(d).get("temperature.ramp_to") == 0.1 + 0.2
    assert isinstance(cobeam.Case.from_dict(d).get("packing.ls.particles"), int)


def test_numpy_values_are_taken():
    np = pytest.importorskip("numpy")
    case = cobeam.Case.load(EXAMPLE_01).set("packing.ls.particles", np.int64(2000))
    case.set("packing.box", np.array([0, 0, 0, 0.1, 0.1, 0.2]))
    assert case.get("packing.ls.particles") == 2000
    assert case.get("packing.box") == [0, 0, 0, 0.1, 0.1, 0.2]


def test_none_and_bad_dicts_are_case_errors():
    with pytest.raises(cobeam.CaseError, match="None"):
        cobeam.Case.from_dict({"packing": {"seed": None}})
    with pytest.raises(cobeam.CaseError):
        cobeam.Case.from_dict({"packing": {"source": "nowhere"}})
    with pytest.raises(cobeam.CaseError, match="no such file"):
        cobeam.Case.load("/nonexistent/case.toml")
