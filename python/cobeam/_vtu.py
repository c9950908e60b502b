"""Reads cobeam's VTU frames (XML header, raw appended block, zlib blocks or raw values) into numpy
arrays, without VTK."""
from __future__ import annotations

import re
import zlib
from typing import Any

import numpy as np

_DTYPES = {
    "Int8": "<i1", "UInt8": "<u1", "Int16": "<i2", "UInt16": "<u2", "Int32": "<i4", "UInt32": "<u4",
    "Int64": "<i8", "UInt64": "<u8", "Float32": "<f4", "Float64": "<f8",
}
_ATTRIBUTE = re.compile(r'(\w+)="([^"]*)"')
_ARRAY = re.compile(r"<DataArray\s([^>]*?)(/>|>([^<]*)</DataArray>)", re.S)


def read_vtu(path: str) -> tuple[dict[str, np.ndarray], dict[str, float]]:
    """The point arrays (Points as "Points", each DataArray of PointData by its name, cell arrays
    left out) and the FieldData numbers of one frame."""
    with open(path, "rb") as f:
        data = f.read()
    marker = data.find(b"<AppendedData")
    if marker < 0:
        raise ValueError(f"{path}: not a VTU file with appended data (cobeam writes every frame so)")
    header = data[:marker].decode("utf-8")
    if 'header_type="UInt64"' not in header or 'byte_order="LittleEndian"' not in header:
        raise ValueError(f"{path}: expected a little-endian VTU with UInt64 headers")
    compressed = "vtkZLibDataCompressor" in header
    block = data[data.index(b"_", marker) + 1 :]
    point_data = header[header.find("<PointData") : header.find("</PointData>")]
    points = header[header.find("<Points>") : header.find("</Points>")]
    field_data = header[header.find("<FieldData>") : header.find("</FieldData>")] if "<FieldData>" in header else ""
    arrays: dict[str, np.ndarray] = {}
    for section in (points, point_data):
        for match in _ARRAY.finditer(section):
            a = dict(_ATTRIBUTE.findall(match.group(1)))
            raw = _payload(block, int(a["offset"]), compressed)
            values = np.frombuffer(raw, dtype=_DTYPES[a["type"]])
            components = int(a.get("NumberOfComponents", "1"))
            arrays[a["Name"]] = values.reshape(-1, components) if components > 1 else values
    fields: dict[str, float] = {}
    for match in _ARRAY.finditer(field_data):
        a = dict(_ATTRIBUTE.findall(match.group(1)))
        fields[a["Name"]] = float(match.group(3))
    return arrays, fields


def _payload(block: bytes, offset: int, compressed: bool) -> bytes:
    u64 = np.dtype("<u8")
    if not compressed:
        size = int(np.frombuffer(block, u64, 1, offset)[0])
        return block[offset + 8 : offset + 8 + size]
    blocks = int(np.frombuffer(block, u64, 1, offset)[0])
    sizes = np.frombuffer(block, u64, blocks, offset + 24) if blocks else np.zeros(0, dtype=u64)
    start = offset + 24 + 8 * blocks
    parts = []
    for size in sizes:
        parts.append(zlib.decompress(block[start : start + int(size)]))
        start += int(size)
    return b"".join(parts)


def read_pvd(path: str) -> list[tuple[float, str]]:
    """(time, file) of every DataSet of a .pvd collection, files relative to the .pvd's folder."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    out = []
    for match in re.finditer(r"<DataSet\s([^>]*)/>", text):
        a: dict[str, Any] = dict(_ATTRIBUTE.findall(match.group(1)))
        out.append((float(a["timestep"]), a["file"]))
    return out
