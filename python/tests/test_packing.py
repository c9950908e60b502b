"""cobeam.pack and cobeam.Packing: a generator's spheres as arrays, and spheres made in numpy run
as a case's packing."""
import numpy as np
import pytest

import cobeam
from conftest import EXAMPLE_01, cli


def test_pack_gives_the_generators_spheres(tmp_path):
    case = cobeam.Case.load(EXAMPLE_01).set("packing.ls.particles", 800)
    p = cobeam.pack(case, quiet=True)
    assert len(p) == 800 and p.centres.shape == (800, 3)
    assert p.box.tolist() == [[0, 0, 0], [0.1, 0.1, 0.1]]
    assert 0.55 < p.packing_fraction <= 0.60 + 1e-9  # at 800 spheres LS jams a little below its target 0.60
    mean = p.radii.mean()
    assert p.radii.min() >= 0.8 * mean * 0.99 and p.radii.max() <= 1.2 * mean * 1.01  # uniform, spread 0.2
    gaps = np.linalg.norm(p.centres[:, None, :] - p.centres[None, :, :], axis=2) - (p.radii[:, None] + p.radii[None, :])
    np.fill_diagonal(gaps, np.inf)
    assert gaps.min() > -1e-9 * mean  # no overlap
    # the command line's packing of the same case, written and read back: the same bits
    cmd = cli("pack", EXAMPLE_01, "--set", "packing.ls.particles=800", "--out", str(tmp_path / "p.cbp"), "--quiet")
    assert cmd.returncode == 0, cmd.stderr
    q = cobeam.Packing.load(tmp_path / "p.cbp")
    assert np.array_equal(q.centres, p.centres) and np.array_equal(q.radii, p.radii)


def simple_cubic(n, d):
    """n^3 touching spheres of diameter d on a simple cubic lattice filling its box."""
    axis = (np.arange(n) + 0.5) * d
    centres = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1).reshape(-1, 3)
    return cobeam.Packing(centres, np.full(len(centres), d / 2), [[0, 0, 0], [n * d] * 3])


def test_a_numpy_lattice_expands_by_the_bond_cte(tmp_path):
    # A free homogeneous solid expands by alpha on every axis whatever its lattice: a closed form.
    # The static solver meets it to its residual tolerance, far inside 1e-9 relative.
    packing = simple_cubic(6, 0.01)
    case = cobeam.Case.load(EXAMPLE_01).update({"solver": "static", "bonding.coordination": 6.0 * (1 - 1 / 6)})
    case.use_packing(packing)
    run = cobeam.run(case, tmp_path / "r", quiet=True)
    assert run.summary["counts"]["particles"] == 216
    assert np.allclose(run.cte, 2.25e-5, rtol=1e-9, atol=0)
    written = cobeam.Packing.load(tmp_path / "r" / "packing.cbp")
    assert np.array_equal(written.centres, packing.centres) and np.array_equal(written.radii, packing.radii)
    assert run.summary["case"]["packing"]["source"] == "file"


def test_bad_arrays_are_refused_with_the_first_bad_sphere():
    box = [[0, 0, 0], [1, 1, 1]]
    with pytest.raises(ValueError, match=r"radius 1 \(0.0\) must be a number > 0"):
        cobeam.Packing([[0.5, 0.5, 0.5], [0.2, 0.2, 0.2]], [0.1, 0.0], box)
    with pytest.raises(ValueError, match=r"centre 0 .* lies outside the box"):
        cobeam.Packing([[1.5, 0.5, 0.5]], [0.1], box)
    with pytest.raises(ValueError, match=r"shape \(N, 3\)"):
        cobeam.Packing([0.5, 0.5, 0.5], [0.1], box)
    with pytest.raises(ValueError, match="above its min"):
        cobeam.Packing([[0.5, 0.5, 0.5]], [0.1], [[0, 0, 0], [1, 0, 1]])
