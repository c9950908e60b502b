"""cobeam from Python: cases as objects, runs as calls, results as numpy arrays.

    import cobeam
    case = cobeam.Case.load("examples/04_composite_stress/case.toml")
    case.set("packing.ls.particles", 30000)
    run = cobeam.run(case, out="/tmp/c4", threads=2)
    print(run.summary["cte"], run.series["cte_x_per_K"][-1])

docs/python.md describes every call.
"""
from ._cobeam import CaseError, Error, Progress, __version__
from ._case import Case
from ._packing import Packing, pack
from ._run import Frame, Run, RunInterrupted, calibrate, read_run, resume, run

__all__ = [
    "Case",
    "CaseError",
    "Error",
    "Frame",
    "Packing",
    "Progress",
    "Run",
    "RunInterrupted",
    "__version__",
    "calibrate",
    "pack",
    "read_run",
    "resume",
    "run",
]
