"""Type hints of the compiled half of the package (python/src/); use the package `cobeam`."""
from typing import Any, Callable, Optional

import numpy as np

__version__: str
git_commit: str

class Error(RuntimeError):
    """A mistake in the input or the run folder (the command line's exit code 2)."""

class CaseError(Error):
    """Every problem of a case at once, each with its file, line and key."""

class RunInterrupted(KeyboardInterrupt): ...

class Progress:
    stage: str
    done: int
    total: int
    simulated_time: float
    wall_seconds: float

def resolved_case(file: Optional[str], text: Optional[str], overrides: list[str], full: bool, defaults: bool) -> str: ...
def toml_document(json: str) -> str: ...
def toml_literal(json: str) -> str: ...
def write_standalone_case(text: str, overrides: list[str], base: str, out_path: str) -> None: ...
def run(
    file: str,
    overrides: list[str],
    out: str,
    threads: int,
    max_steps: int,
    stop_at_step: int,
    progress: Optional[Callable[[Progress], Any]],
    interval: float,
    quiet: bool,
) -> None: ...
def resume(
    out: str, threads: int, stop_at_step: int, progress: Optional[Callable[[Progress], Any]], interval: float, quiet: bool
) -> None: ...
def pack(
    file: str, overrides: list[str], threads: int, quiet: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]: ...
def calibrate(file: str, overrides: list[str], out: str, threads: int, quiet: bool) -> str: ...
def read_packing(path: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]: ...
def write_packing(
    path: str, centres: np.ndarray, radii: np.ndarray, lo: np.ndarray, hi: np.ndarray, comment: str
) -> None: ...
