"""Packing: sphere centres, radii and the box, as numpy arrays."""
from __future__ import annotations

import os
import tempfile
from typing import TYPE_CHECKING, Any, Mapping, Union

import numpy as np

from . import _cobeam

if TYPE_CHECKING:
    from ._case import Case


class Packing:
    """Spheres in a box: centres (N, 3) and radii (N,) in metres, box [[xmin, ymin, zmin],
    [xmax, ymax, zmax]]. The constructor checks what a packing file's reader checks: finite
    values, positive radii, every centre inside the box."""

    def __init__(self, centres: Any, radii: Any, box: Any) -> None:
        self.centres = np.ascontiguousarray(centres, dtype=np.float64)
        self.radii = np.ascontiguousarray(radii, dtype=np.float64)
        self.box = np.ascontiguousarray(box, dtype=np.float64)
        n = len(self.centres)
        if self.centres.ndim != 2 or self.centres.shape[1] != 3:
            raise ValueError(f"centres must have the shape (N, 3), not {self.centres.shape}")
        if self.radii.shape != (n,):
            raise ValueError(f"radii must have the shape ({n},), one per centre, not {self.radii.shape}")
        if self.box.shape != (2, 3):
            raise ValueError(f"box must be [[xmin, ymin, zmin], [xmax, ymax, zmax]], not of shape {self.box.shape}")
        if not np.all(np.isfinite(self.box)) or np.any(self.box[1] <= self.box[0]):
            raise ValueError(f"box {self.box.tolist()}: every max must be finite and above its min")
        _first_bad("centre", ~np.all(np.isfinite(self.centres), axis=1), self.centres, "is not finite")
        _first_bad("radius", ~(np.isfinite(self.radii) & (self.radii > 0)), self.radii, "must be a number > 0")
        outside = np.any((self.centres < self.box[0]) | (self.centres > self.box[1]), axis=1)
        _first_bad("centre", outside, self.centres, f"lies outside the box {self.box.tolist()}")

    @classmethod
    def load(cls, path: Union[str, os.PathLike[str]]) -> "Packing":
        """A packing file: text, or binary when its name ends in .cbp (docs/packing-format.md)."""
        centres, radii, lo, hi = _cobeam.read_packing(os.fspath(path))
        return cls(centres, radii, np.array([lo, hi]))

    def save(self, path: Union[str, os.PathLike[str]], comment: str = "") -> None:
        """Writes a packing file that `cobeam run` reads (packing.source = "file")."""
        _cobeam.write_packing(os.fspath(path), self.centres, self.radii, self.box[0], self.box[1], comment)

    def __len__(self) -> int:
        return len(self.radii)

    @property
    def packing_fraction(self) -> float:
        """Solid volume over the box's volume."""
        return float(4.0 / 3.0 * np.pi * np.sum(self.radii**3) / np.prod(self.box[1] - self.box[0]))

    def __repr__(self) -> str:
        return f"Packing({len(self)} spheres, box {self.box.tolist()}, fraction {self.packing_fraction:.4f})"


def _first_bad(what: str, bad: np.ndarray, values: np.ndarray, problem: str) -> None:
    if np.any(bad):
        i = int(np.argmax(bad))
        raise ValueError(f"{what} {i} ({values[i].tolist()}) {problem} ({int(np.sum(bad))} such in all)")


def pack(case: "Case | str | os.PathLike[str] | Mapping[str, Any]", threads: int = 0, quiet: bool = False) -> Packing:
    """The case's packing source run on its own (as `cobeam pack`), as arrays."""
    from ._case import as_case

    c = as_case(case)
    with tempfile.TemporaryDirectory(prefix="cobeam-pack-") as folder:
        file, overrides = c._as_file(folder)
        centres, radii, lo, hi = _cobeam.pack(file, overrides, threads, quiet)
    return Packing(centres, radii, np.array([lo, hi]))


