"""The detection table of every dyno sample class: `python -m tests.dyno.detection_table`.

Reads every sample the repository makes (the committed files of ``tests/data/dyno/`` and
``samples/dyno/``, the layout classes with their sign variants, the direction samples written all
four ways, the coarse and non-periodic logs of the cycle tests, and the force-velocity tables and
constant-velocity logs where their generators exist) the way an upload reads it, and prints one
markdown row per sample: the hints it was given, how it was read, the directions decided and where
from, what kind of test the characterisation found, the static force, the warnings; or the
refusal, with its line and column. Nothing is asserted here (the tests pin each class); this is the
table for the issue's closing note and ``docs/dyno-samples.md``.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from app.dyno.characterise import CharacterisationError, CharacteriseOptions, characterise
from app.dyno.model import DynoFormatError, DynoLog, ParseHints
from app.dyno.parse import parse_dyno_file

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data" / "dyno"
FILE_HINTS: dict[str, dict[str, Any]] = {"headerless_2col.txt": {"sample_rate_hz": 160}}
"""Hints the committed sample files are read with in their tests (the rest are read with none)."""


@dataclass
class Case:
    """One sample: its class, its name, the bytes (or an in-memory log) and the hints."""

    cls: str
    name: str
    content: bytes | None = None
    log: DynoLog | None = None
    hints: dict[str, Any] = field(default_factory=dict)


def committed_files() -> Iterator[Case]:
    for folder, cls in ((DATA, "committed sample"), (ROOT / "samples" / "dyno", "shipped sample")):
        for path in sorted(folder.iterdir()):
            if path.suffix in {".csv", ".tsv", ".txt", ".xlsx", ".xls"}:
                yield Case(cls, path.name, path.read_bytes(), hints=FILE_HINTS.get(path.name, {}))


def layouts() -> Iterator[Case]:
    from . import layout_samples as L

    signal = L.model_signal()
    turns = {"": (False, False), " (position falls)": (True, False), " (force negative)": (False, True)}
    for suffix, (falls, negative) in turns.items():
        turned = L.turned(signal, falls, negative)
        for sample in L.samples(turned):
            yield Case("layout" + suffix, sample.name, sample.content, hints=sample.hints)


def directions() -> Iterator[Case]:
    from . import direction_samples as D

    for frequency_hz in (1.6, 3.2):
        for position in ("compression", "extension"):
            for force in ("compression", "extension"):
                sample = D.sample(frequency_hz, position, force)
                name = f"{frequency_hz:g} Hz, position grows in {position}, force + in {force}"
                yield Case("direction", name, sample.text.encode())
    yield Case("direction", "1.6 Hz, no gas charge", D.sample(1.6, gas_pressure_pa_gauge=0.0).text.encode())


def cycle_logs() -> Iterator[Case]:
    from . import cycle_samples as C

    run = (C.Run(1.5, 0.013, 9),)
    yield Case("coarse periodic", "100 Hz, 0.1 mm steps, 9 steady cycles", log=C.periodic_log(run, 100.0, 1e-4))
    yield Case("coarse periodic", "250 Hz, 0.01 mm, 4 Hz", log=C.periodic_log((C.Run(4.0, 0.013, 8),), 250.0, 1e-5))
    for kind in ("white_noise", "random_road"):
        yield Case("non-periodic", f"{kind} excitation, 500 Hz", log=C.random_log(kind, 500.0, 1e-5))
    yield Case("non-periodic", "chirp 0.5-5 Hz, 500 Hz", log=C.chirp_log(500.0, 1e-5))


def optional(module: str, function: str) -> Callable[[], Iterator[Case]]:
    """A generator of another sample module, when that module exists and offers ``detection_cases``."""

    def cases() -> Iterator[Case]:
        try:
            made = importlib.import_module(module)
        except ImportError:
            return
        for cls, name, content, hints in getattr(made, function)():
            yield Case(cls, name, content, hints=hints)

    return cases


SOURCES = (
    committed_files,
    layouts,
    directions,
    cycle_logs,
    optional("tests.dyno.table_samples", "detection_cases"),
    optional("tests.dyno.ramp_samples", "detection_cases"),
)


def _axis(direction: dict[str, Any] | None, axis: str) -> str:
    if not direction:
        return "-"
    record = direction[axis]
    return f"{record['value']} ({record['source']})"


def _row(case: Case) -> list[str]:
    hints = ", ".join(f"{k}={v}" for k, v in case.hints.items()) or "-"
    try:
        log = case.log or parse_dyno_file(case.content or b"", case.name, ParseHints(**case.hints))
    except DynoFormatError as exc:
        where = ", ".join(
            p for p in (f"line {exc.line}" if exc.line else "", f"col {exc.column}" if exc.column else "") if p
        )
        refused = f"**refused** ({where})" if where else "**refused**"
        return [case.cls, case.name, hints, refused, "-", exc.message[:90], "-", "-", "-", "-"]
    d = log.detected
    read_as = " ".join(str(p) for p in (d.get("format", "memory"), d.get("separator", ""), _header(d)) if p)
    test: str = log.kind
    static, warnings = "-", list(d.get("warnings", []))
    if log.kind == "time_series":
        try:
            c = characterise(log, CharacteriseOptions())
        except CharacterisationError as exc:
            test = f"refused: {str(exc)[:60]}"
        else:
            test = c.kind
            if c.kind == "periodic":
                test = f"periodic, {len(c.segments)} segment(s)"
            elif c.constant_velocity is not None:
                test = f"constant velocity, {len(c.constant_velocity.plateaus)} plateaus"
                if c.constant_velocity.static_force is not None:
                    static = f"{c.constant_velocity.static_force.static_force_n:.1f}"
            elif c.scatter is not None and c.scatter.static_friction is not None:
                static = f"{c.scatter.static_friction.static_force_n:.1f} (scatter)"
            if c.static_friction is not None:
                static = f"{c.static_friction.static_force_n:.1f}"
            warnings += list(c.warnings)
    table = d.get("table")
    if table:
        test = f"table ({table.get('shape')}): " + ", ".join(str(t.get("label")) for t in table.get("settings", []))
        sign = d.get("sign_convention") or {}
        return [
            case.cls,
            case.name,
            hints,
            read_as,
            log.kind,
            test,
            "-",
            f"{sign.get('value')} ({sign.get('source')})",
            "-",
            f"{len(warnings)}: {warnings[0][:70]}" if warnings else "0",
        ]
    direction = d.get("direction")
    return [
        case.cls,
        case.name,
        hints,
        read_as,
        log.kind,
        test,
        _axis(direction, "position_increases"),  # type: ignore[arg-type]
        _axis(direction, "force_positive"),  # type: ignore[arg-type]
        static,
        f"{len(warnings)}: {warnings[0][:70]}" if warnings else "0",
    ]


def _header(d: Any) -> str:
    line = d.get("header_line")
    return f"names row {line}" if line else ("headerless" if "header_line" in d else "")


HEADERS = (
    "class",
    "sample",
    "hints",
    "read as",
    "kind",
    "test",
    "position increases in",
    "force positive in",
    "static force [N]",
    "warnings",
)


def main() -> None:
    print("| " + " | ".join(HEADERS) + " |")
    print("|" + " --- |" * len(HEADERS))
    for source in SOURCES:
        for case in source():
            cells = [c.replace("|", "/").replace("\n", " ") for c in _row(case)]
            print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
