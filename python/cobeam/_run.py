"""Runs: cobeam.run() starts one, cobeam.read_run() opens a finished run folder; both give a Run."""
from __future__ import annotations

import csv
import json
import os
from typing import Any, Callable, Mapping, Optional, Union

import numpy as np

from . import _cobeam
from ._case import Case, as_case
from ._vtu import read_pvd, read_vtu

PathLike = Union[str, "os.PathLike[str]"]
ProgressCallback = Callable[[_cobeam.Progress], Any]


class RunInterrupted(KeyboardInterrupt):
    """An explicit run stopped by Ctrl-C (or stop_at_step) after writing its checkpoint;
    cobeam.resume(err.out) continues it."""

    def __init__(self, message: str, out: str) -> None:
        super().__init__(f"{message}; resume with cobeam.resume({out!r})")
        self.out = out


class Frame:
    """One VTU frame of a run, read when first asked for. Arrays are per particle, in the model's
    order (the "id" array), every particle including removed ones (alive = 0)."""

    def __init__(self, time: float, path: str) -> None:
        self.time = time
        self.path = path
        self._arrays: Optional[dict[str, np.ndarray]] = None
        self._fields: dict[str, float] = {}

    def _load(self) -> dict[str, np.ndarray]:
        if self._arrays is None:
            self._arrays, self._fields = read_vtu(self.path)
        return self._arrays

    @property
    def arrays(self) -> dict[str, np.ndarray]:
        """Every point array of the frame by its VTU name ("Points", "displacement", "stress", ...)."""
        return self._load()

    @property
    def positions(self) -> np.ndarray:
        """(N, 3) m."""
        return self._load()["Points"]

    @property
    def displacement(self) -> np.ndarray:
        """(N, 3) m, from the packing's positions."""
        return self._load()["displacement"]

    @property
    def stress(self) -> np.ndarray:
        """(N, 3, 3) Pa, each particle's stress tensor."""
        return self._load()["stress"].reshape(-1, 3, 3)

    @property
    def temperature(self) -> np.ndarray:
        """(N,) K, the temperature change of each particle (a uniform field repeated)."""
        arrays = self._load()
        if "temperature_change" in arrays:
            return arrays["temperature_change"]
        if "uniform_temperature_change" not in self._fields:
            raise KeyError(f"{self.path}: no temperature in this frame (written before cobeam recorded it)")
        return np.full(len(arrays["Points"]), self._fields["uniform_temperature_change"])

    @property
    def phase(self) -> np.ndarray:
        return self._load()["phase"]

    @property
    def alive(self) -> np.ndarray:
        return self._load()["alive"].astype(bool)

    def __repr__(self) -> str:
        return f"Frame(t = {self.time:.6g} s, {os.path.basename(self.path)})"


class Run:
    """A run folder: its summary.json, series.csv, VTU frames and probes."""

    def __init__(self, folder: PathLike) -> None:
        self.dir = os.path.abspath(os.fspath(folder))
        if not os.path.isfile(os.path.join(self.dir, "summary.json")):
            hint = " (stopped: cobeam.resume continues it)" if os.path.isdir(os.path.join(self.dir, "checkpoint")) else ""
            raise _cobeam.Error(f"'{self.dir}' holds no finished run: no summary.json{hint}")
        self._summary: Optional[dict[str, Any]] = None
        self._series: Any = None
        self._frames: Optional[list[Frame]] = None

    @property
    def summary(self) -> dict[str, Any]:
        if self._summary is None:
            with open(os.path.join(self.dir, "summary.json"), encoding="utf-8") as f:
                self._summary = json.load(f)
        return self._summary

    @property
    def series(self) -> Any:
        """series.csv: a pandas DataFrame when pandas is installed, otherwise a dict of numpy arrays
        (column name -> values); None when the run wrote none."""
        if self._series is None:
            path = os.path.join(self.dir, "series.csv")
            if not os.path.isfile(path):
                return None
            self._series = _read_series(path)
        return self._series

    @property
    def frames(self) -> list[Frame]:
        """The VTU frames of particles.pvd in time order, each read when first used."""
        if self._frames is None:
            pvd = os.path.join(self.dir, "particles.pvd")
            entries = read_pvd(pvd) if os.path.isfile(pvd) else []
            self._frames = [Frame(t, os.path.join(self.dir, f)) for t, f in entries]
        return self._frames

    @property
    def probes(self) -> dict[str, Any]:
        """The stress probes (tr sigma, tr sigma / 3, particles, ...) by name; empty without any."""
        return dict(self.summary.get("probes", {}))

    @property
    def cte(self) -> np.ndarray:
        """The macroscopic CTE per axis, 1/K."""
        c = self.summary["cte"]
        return np.array([c["x"], c["y"], c["z"]]) if isinstance(c, dict) else np.asarray(c, dtype=float)

    def __repr__(self) -> str:
        return f"Run({self.dir})"


def _read_series(path: str) -> Any:
    try:
        import pandas
    except ImportError:
        pandas = None
    if pandas is not None:
        return pandas.read_csv(path)
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    names, values = rows[0], np.array(rows[1:], dtype=float).reshape(-1, len(rows[0]))
    return {name: values[:, k] for k, name in enumerate(names)}


def run(
    case: Union[Case, PathLike, Mapping[str, Any]],
    out: PathLike,
    threads: int = 0,
    progress: Optional[ProgressCallback] = None,
    progress_interval: float = 1.0,
    max_steps: int = 0,
    stop_at_step: int = 0,
    quiet: bool = False,
) -> Run:
    """Runs the case into the folder `out` (as `cobeam run CASE --out OUT`) and returns its Run.

    threads: OpenMP threads (0: all cores). progress(p) hears every `progress_interval` seconds and
    at the end (p.stage, p.done, p.total, p.simulated_time, p.wall_seconds). Ctrl-C stops an explicit
    run at a checkpoint (RunInterrupted; cobeam.resume(out) continues it) and a static run after its
    increment (KeyboardInterrupt). quiet: only warnings on stderr."""
    c = as_case(case)
    c.check()
    folder = os.path.abspath(os.fspath(out))
    file, overrides = c._as_file(folder)
    try:
        _cobeam.run(file, overrides, folder, threads, max_steps, stop_at_step, progress, progress_interval, quiet)
    except _cobeam.RunInterrupted as e:
        raise RunInterrupted(str(e), folder) from None
    return Run(folder)


def resume(
    out: PathLike,
    threads: int = 0,
    progress: Optional[ProgressCallback] = None,
    progress_interval: float = 1.0,
    stop_at_step: int = 0,
    quiet: bool = False,
) -> Run:
    """Continues the stopped run in `out` from its checkpoint (as `cobeam resume OUT`)."""
    folder = os.path.abspath(os.fspath(out))
    try:
        _cobeam.resume(folder, threads, stop_at_step, progress, progress_interval, quiet)
    except _cobeam.RunInterrupted as e:
        raise RunInterrupted(str(e), folder) from None
    return Run(folder)


def read_run(folder: PathLike) -> Run:
    """The Run of a finished run folder (made by cobeam.run or `cobeam run`)."""
    return Run(folder)


def calibrate(
    case: Union[Case, PathLike, Mapping[str, Any]], out: PathLike, threads: int = 0, quiet: bool = False
) -> dict[str, Any]:
    """Calibrates every material with macro targets (as `cobeam calibrate`): writes
    out/calibration.json and returns it (per material: "micro", "check", "error", ...)."""
    c = as_case(case)
    folder = os.path.abspath(os.fspath(out))
    file, overrides = c._as_file(folder)
    return json.loads(_cobeam.calibrate(file, overrides, folder, threads, quiet))
