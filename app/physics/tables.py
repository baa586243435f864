"""Plain tabular forms of results, shared by the CLI and the HTTP service: CSV cells, CSV tables
of per-step arrays and of summary rows, and JSON-safe values."""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping, Sequence
from dataclasses import fields, is_dataclass
from typing import TextIO

import numpy as np

from .arrays import AnyArray


def csv_cell(value: object) -> object:
    """A value as a CSV cell: None and non-finite numbers empty, booleans 0/1, lists joined."""
    if value is None:
        return ""
    if isinstance(value, list):
        return "; ".join(str(item) for item in value)
    if isinstance(value, (bool, np.bool_)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return repr(float(value)) if math.isfinite(value) else ""
    return value


def json_ready(value: object) -> object:
    """Plain JSON values: numpy scalars and arrays as Python ones, non-finite numbers as null,
    dataclasses and pydantic models as objects of their fields. The one sanitiser of the service:
    results, characterisations and stored rows all go through it."""
    if type(value) is float:  # by far the most common leaf (a sweep has ~20 a configuration): checked first
        return value if math.isfinite(value) else None
    kind = type(value)
    if kind is str or kind is int or kind is bool or value is None:
        return value
    if isinstance(value, dict):
        return {key: json_ready(item) for key, item in value.items()}
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        return [json_ready(item) for item in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if is_dataclass(value) and not isinstance(value, type):
        return {f.name: json_ready(getattr(value, f.name)) for f in fields(value)}
    dump = getattr(value, "model_dump", None)  # a pydantic model, without importing pydantic here
    if callable(dump):
        return json_ready(dump(mode="json"))
    return value


def write_arrays_csv(arrays: Mapping[str, AnyArray], summary: Mapping[str, object], stream: TextIO) -> None:
    """The summary as '# key=value' comment lines, then a header of array names and one row a step."""
    for key, value in summary.items():
        stream.write(f"# {key}={csv_cell(value)}\n")
    names = list(arrays)
    writer = csv.writer(stream, lineterminator="\n")
    writer.writerow(names)
    columns = [np.asarray(arrays[name]).tolist() for name in names]
    for row in zip(*columns, strict=True):
        writer.writerow([csv_cell(value) for value in row])


def write_rows_csv(rows: Sequence[Mapping[str, object]], stream: TextIO) -> None:
    """A header from the first row's keys and one line per row."""
    writer = csv.writer(stream, lineterminator="\n")
    if not rows:
        return
    writer.writerow(list(rows[0]))
    for row in rows:
        writer.writerow([csv_cell(value) for value in row.values()])
