"""Mutated layout samples never break the parser: it reads them or refuses them with the named
errors (``DynoFormatError``, ``ReadLimitExceeded``), never any other exception. Mutations: lines
cut or dropped, cells swapped, junk bytes, huge and non-finite numbers, a truncated file."""

from __future__ import annotations

import json

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from app.core.read_limits import ReadLimitExceeded, ReadLimits
from app.dyno.model import DynoFormatError, ParseHints
from app.dyno.parse import parse_dyno_file

from . import layout_samples as L

TABLES = L.HERE.parent / "tables"
TEXT = {
    p.name: p.read_bytes()
    for folder in (L.HERE, TABLES)
    for p in sorted(folder.iterdir())
    if p.suffix in (".csv", ".txt", ".tsv")
}
BOOKS = {p.name: p.read_bytes() for p in sorted(L.HERE.iterdir()) if p.suffix in (".xls", ".xlsx")}
HINTS = {s.name: s.hints for s in L.samples(L.model_signal())} | {
    name: dict(entry.get("hints") or {})
    for group in ("samples", "refused")
    for name, entry in json.loads((TABLES / "manifest.json").read_text())[group].items()
}
LIMITS = ReadLimits(max_dyno_rows=5_000, max_file_columns=64)
HUGE = [b"1e308", b"-1e309", b"9" * 400, b"nan", b"inf", b"-0", b"1e-320", b"0x1F", b"1,5e3"]


def _parse(content: bytes, name: str, hints: dict) -> None:
    try:
        log = parse_dyno_file(content, name, ParseHints(**hints), LIMITS)
    except (DynoFormatError, ReadLimitExceeded):
        return
    arrays = [a for a in (log.t_s, log.x_m, log.force_n, log.v_m_s) if a is not None]
    for table in log.tables:  # a force-velocity table: speeds are magnitudes, forces finite
        assert np.all(table.compression_velocity_m_s >= 0) and np.all(table.rebound_velocity_m_s >= 0)
        arrays += [table.compression_force_n, table.rebound_force_n]
    assert all(np.isfinite(a).all() for a in arrays)  # what is read is finite
    if log.t_s is not None:
        assert np.all(np.diff(log.t_s) > 0)


@st.composite
def mutated(draw: st.DrawFn) -> tuple[str, bytes]:
    name = draw(st.sampled_from(sorted(TEXT)))
    lines = TEXT[name].split(b"\n")
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["cut", "drop", "swap", "junk", "huge", "truncate", "duplicate"]))
        k = draw(st.integers(0, len(lines) - 1))
        line = lines[k]
        if kind == "cut":
            lines[k] = line[: draw(st.integers(0, max(0, len(line))))]
        elif kind == "drop":
            del lines[k : k + draw(st.integers(1, 50))]
        elif kind == "swap":
            sep = next((s for s in (b",", b";", b"\t") if s in line), b",")
            cells = line.split(sep)
            if len(cells) >= 2:
                i, j = draw(st.integers(0, len(cells) - 1)), draw(st.integers(0, len(cells) - 1))
                cells[i], cells[j] = cells[j], cells[i]
                lines[k] = sep.join(cells)
        elif kind == "junk":
            junk = draw(st.binary(min_size=1, max_size=12))
            at = draw(st.integers(0, len(line)))
            lines[k] = line[:at] + junk + line[at:]
        elif kind == "huge":
            sep = next((s for s in (b",", b";", b"\t") if s in line), b",")
            cells = line.split(sep)
            cells[draw(st.integers(0, len(cells) - 1))] = draw(st.sampled_from(HUGE))
            lines[k] = sep.join(cells)
        elif kind == "truncate":
            lines = lines[: k + 1]
        else:
            lines.insert(k, line)
        if not lines:
            lines = [b""]
    return name, b"\n".join(lines)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mutated())
def test_mutated_text_samples_parse_or_are_refused_by_name(case):
    name, content = case
    _parse(content, name, HINTS[name])
    _parse(content, name, {})  # and without the sample's hints


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(sorted(BOOKS)), st.data())
def test_damaged_workbooks_are_refused_by_name(name, data):
    content = bytearray(BOOKS[name])
    if data.draw(st.booleans()):
        content = content[: data.draw(st.integers(8, len(content)))]
    for _ in range(data.draw(st.integers(1, 8))):
        content[data.draw(st.integers(0, len(content) - 1))] = data.draw(st.integers(0, 255))
    _parse(bytes(content), name, HINTS[name])
