"""Shared pieces of the Python module's tests: the source tree, the command line, small cases."""
import os
import subprocess

import pytest

SOURCE = os.path.abspath(os.environ.get("COBEAM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", "..")))
BINARY = os.environ.get("COBEAM_BINARY", os.path.join(SOURCE, "build", "cobeam"))
EXAMPLE_01 = os.path.join(SOURCE, "examples", "01_silica_cte", "case.toml")


def cli(*args: str) -> subprocess.CompletedProcess:
    """The command line, as a user runs it."""
    return subprocess.run([BINARY, *args], capture_output=True, text=True)


@pytest.fixture
def small_silica():
    """Example 01 at 1000 spheres and half its duration: under a second."""
    import cobeam

    return cobeam.Case.load(EXAMPLE_01).update({"packing.ls.particles": 1000, "dynamics.duration": 3e-4})
