"""Case: a case file, or a dict, with --set overrides on top, checked by the same reader as the
command line (every problem at once, with its key and line, and the did-you-mean)."""
from __future__ import annotations

import copy
import json
import os
from typing import Any, Mapping, Optional

from . import _cobeam
from ._packing import Packing


def _json_default(value: Any) -> Any:
    # numpy scalars and arrays (without importing numpy here)
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"{type(value).__name__} has no TOML value")


def _to_json(value: Any) -> str:
    return json.dumps(value, default=_json_default, allow_nan=True)


class Case:
    """A cobeam case. Make one with Case.load(path), Case.from_dict(d) or Case.from_toml(text)."""

    def __init__(self, *, file: Optional[str] = None, text: Optional[str] = None) -> None:
        if (file is None) == (text is None):
            raise ValueError("a Case comes from a file or from text: use Case.load, Case.from_dict or Case.from_toml")
        self._file = None if file is None else os.path.abspath(file)
        self._text = text
        self._overrides: list[str] = []
        self._packing: Optional[Packing] = None

    # --- making one ---
    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> "Case":
        """The case file at `path`; its relative paths stay relative to its folder."""
        path = os.fspath(path)
        if not os.path.isfile(path):
            raise _cobeam.CaseError(f"cannot open case file '{path}': no such file")
        case = cls(file=path)
        case._check_keys()
        return case

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Case":
        """A case from nested dicts (tables) and lists; relative paths in it are read from the
        working directory."""
        try:
            text = _cobeam.toml_document(_to_json(d))
        except TypeError as e:
            raise _cobeam.CaseError(str(e)) from None
        return cls.from_toml(text)

    @classmethod
    def from_toml(cls, text: str) -> "Case":
        """A case from TOML text; relative paths in it are read from the working directory."""
        case = cls(text=text)
        case._check_keys()
        return case

    # --- changing one ---
    def set(self, key: str, value: Any) -> "Case":
        """Sets one key, as `--set key=value` does on the command line; a dict sets each of its keys
        under `key`. The key, the value's type and its range are checked now (CaseError), the checks
        between keys at check() or run(). Returns the case, so calls chain."""
        return self.update({key: value})

    def update(self, values: Mapping[str, Any]) -> "Case":
        """Sets several keys at once (checked together): {"packing.ls.particles": 30000, ...}."""
        new = list(self._overrides)
        for key, value in _flatten(values):
            try:
                new.append(f"{key}={_cobeam.toml_literal(_to_json(value))}")
            except TypeError as e:
                raise _cobeam.CaseError(f"{key}: {e}") from None
        _cobeam.resolved_case(self._file, self._text, new, False, False)
        self._overrides = new
        return self

    def _check_keys(self) -> None:
        _cobeam.resolved_case(self._file, self._text, self._overrides, False, False)

    def use_packing(self, packing: Packing) -> "Case":
        """Runs on these spheres instead of the case's packing source (written into the run folder
        as packing.cbp, and the case's packing.source set to "file")."""
        if not isinstance(packing, Packing):
            raise TypeError("use_packing takes a cobeam.Packing (cobeam.Packing(centres, radii, box))")
        self._packing = packing
        return self

    def copy(self) -> "Case":
        return copy.deepcopy(self)

    # --- reading one ---
    def check(self) -> None:
        """Every check a run makes before it starts; CaseError lists every problem. (Loading and
        set() check the keys, their types and ranges; a case only for calibrate() need not pass
        this.)"""
        _cobeam.resolved_case(self._file, self._text, self._overrides, True, False)

    def to_dict(self, defaults: bool = False) -> dict[str, Any]:
        """The case as given, with the overrides applied: Case.from_dict takes it back. With
        defaults=True every default is filled in, as summary.json records the case; that dict also
        holds the defaults of components the case does not choose, so it is a record, not an input."""
        return json.loads(_cobeam.resolved_case(self._file, self._text, self._overrides, False, defaults))

    def get(self, key: str) -> Any:
        """One key's value, its default if the case does not give it (None where it has none)."""
        node: Any = self.to_dict(defaults=True)
        for part in key.split("."):
            if isinstance(node, list) and part.isdigit() and int(part) < len(node):
                node = node[int(part)]
            elif isinstance(node, dict) and part in node:
                node = node[part]
            else:
                return None
        return node

    @property
    def file(self) -> Optional[str]:
        """The case file (absolute), or None for a case made from a dict or text."""
        return self._file

    @property
    def overrides(self) -> list[str]:
        """The key=value overrides set() added, as --set would take them."""
        return list(self._overrides)

    @property
    def packing(self) -> Optional[Packing]:
        return self._packing

    def command_line(self) -> str:
        """The `cobeam run` command of a case from a file (its overrides as --set)."""
        if self._file is None:
            raise ValueError("a case made from a dict or text has no file: run() writes it into the run folder")
        sets = "".join(f" --set '{o}'" for o in self._overrides)
        return f"cobeam run {self._file}{sets}"

    def __repr__(self) -> str:
        source = self._file if self._file is not None else "a dict"
        extra = f", {len(self._overrides)} override(s)" if self._overrides else ""
        return f"Case({source}{extra})"

    # --- for run(), pack() and calibrate() ---
    def _as_file(self, folder: str) -> tuple[str, list[str]]:
        """A case file and overrides that read as this case from any process: the case's own file,
        or (from a dict or text) `folder`/case.toml, written with every default and absolute paths.
        A given packing is written to `folder`/packing.cbp first."""
        os.makedirs(folder, exist_ok=True)
        overrides = list(self._overrides)
        if self._packing is not None:
            path = os.path.abspath(os.path.join(folder, "packing.cbp"))
            self._packing.save(path, comment="given to cobeam from Python (Case.use_packing)")
            overrides += ['packing.source="file"', f"packing.file={_cobeam.toml_literal(_to_json(path))}"]
        if self._file is not None:
            return self._file, overrides
        path = os.path.abspath(os.path.join(folder, "case.toml"))
        _cobeam.write_standalone_case(self._text, overrides, os.getcwd(), path)
        return path, []


def _flatten(values: Mapping[str, Any], prefix: str = "") -> list[tuple[str, Any]]:
    out: list[tuple[str, Any]] = []
    for key, value in values.items():
        full = f"{prefix}{key}"
        if isinstance(value, Mapping):
            out += _flatten(value, full + ".")
        else:
            out.append((full, value))
    return out


def as_case(case: "Case | str | os.PathLike[str] | Mapping[str, Any]") -> Case:
    """A Case from a Case, a case file's path or a dict."""
    if isinstance(case, Case):
        return case
    if isinstance(case, Mapping):
        return Case.from_dict(case)
    return Case.load(case)
