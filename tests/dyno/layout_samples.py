"""Dyno logs in the layouts rigs write, made from the model: `python -m tests.dyno.layout_samples`.

Writes one small file per layout class into ``tests/data/dyno/layouts/`` (committed). The signal is
the preset ``cane-creek-double-barrel`` simulated over a 13 mm, 1.6 Hz sine of three cycles (the
first settles from rest, as on a rig) with 160 samples per cycle: x > 0 rod inserted, force > 0 in
compression (thesis conventions, Meissen, *Development and Validation of a Physical Model for a
Modern Twin Tube Damper*). Each layout converts those SI arrays into the units its rig would use,
rounds them as such a rig writes them, and says which hints the parser needs and what it must
detect (pinned in ``test_layouts.py``). Nothing here is taken from what the parser reads: the
layouts follow how DAQ software, loggers and old Excel exports look.
"""

from __future__ import annotations

import io
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

HERE = Path(__file__).resolve().parents[1] / "data" / "dyno" / "layouts"
G0 = 9.80665  # standard gravity [m/s^2], exact
LBF_N = 4.4482216152605  # exact by definition
INCH_M = 0.0254  # exact by definition
RATE_HZ = 1.6 * 160  # samples per second of the sine


@dataclass(frozen=True)
class Signal:
    """The model's log in SI."""

    t_s: np.ndarray
    x_m: np.ndarray
    v_m_s: np.ndarray
    force_n: np.ndarray
    temperature_k: np.ndarray


@dataclass
class Sample:
    """One layout: its file, the hints it needs, what the parser must detect, and the resolution
    of each quantity in the file [SI] (a round trip must come back within half of it)."""

    name: str
    content: bytes
    hints: dict[str, Any] = field(default_factory=dict)
    detected: dict[str, Any] = field(default_factory=dict)
    resolution: dict[str, float] = field(default_factory=dict)
    metadata: dict[str, str] = field(default_factory=dict)
    expected_x_m: np.ndarray | None = None  # when the file's signal differs from the model's (second sheet)
    expected_force_n: np.ndarray | None = None


def model_signal() -> Signal:
    from app.physics import AdjusterSettings, MotionArrays, SineMotion, load_preset, simulate

    motion = SineMotion(amplitude_m=0.013, frequency_hz=1.6, cycles=3, steps_per_cycle=160).sample()
    arrays = MotionArrays(motion.t_s, motion.x_m, motion.v_m_s, motion.a_m_s2, False, 1.0)
    # the load cell reads the static gas force too (nobody tares it away on a gas-charged damper)
    force = simulate(load_preset("cane-creek-double-barrel"), AdjusterSettings(), arrays).force_n
    # oil warming by 4 K over the run, as a logger's thermocouple sees it
    temperature = 298.15 + 4.0 * motion.t_s / motion.t_s[-1]
    return Signal(motion.t_s, motion.x_m, motion.v_m_s, np.asarray(force), temperature)


def turned(s: Signal, position_falls: bool, force_negative: bool) -> Signal:
    """The same test as a rig with the other sign conventions logs it: position read the other way
    (it falls as the rod goes in, so its velocity does too) and/or force negative in compression."""
    way = -1.0 if position_falls else 1.0
    return Signal(s.t_s, way * s.x_m, way * s.v_m_s, (-1.0 if force_negative else 1.0) * s.force_n, s.temperature_k)


def fmt(values: np.ndarray, decimals: int) -> list[str]:
    out = []
    for v in values:
        text = f"{v:.{decimals}f}"
        out.append(text[1:] if text.startswith("-") and float(text) == 0 else text)
    return out


def lines(*columns: list[str], sep: str) -> list[str]:
    return [sep.join(cells) for cells in zip(*columns, strict=True)]


def text(rows: list[str], newline: str = "\n") -> bytes:
    return (newline.join(rows) + newline).encode("utf-8")


def daq_preamble(s: Signal) -> Sample:
    """A DAQ export: 11 lines of ``key: value`` run data, a blank line, then the table."""
    preamble = [
        "Test Report: Shock dyno DAQ export",
        "Operator: R. Engineer",
        "Date: 2026-03-14",
        "Rig: Linear electric dyno 7kN",
        "Damper: Cane Creek Double Barrel (preset)",
        "Settings: LSC 12, HSC 2, LSR 12, HSR 2",
        "Stroke: 26 mm",
        "Frequency: 1.6 Hz",
        "Samples: 480",
        "Channels: 3",
        "Comment: settle cycle first",
        "",
    ]
    body = lines(fmt(s.t_s, 6), fmt(s.x_m * 1e3 + 60.0, 3), fmt(s.force_n, 1), sep=",")
    return Sample(
        "daq_preamble.csv",
        text([*preamble, "Time [s],Position [mm],Force [N]", *body]),
        detected={"separator": "comma", "header_line": 13, "units_line": None, "columns_source": "header"},
        resolution={"time": 1e-6, "position": 1e-6, "force": 0.1},
        metadata={"Operator": "R. Engineer", "Rig": "Linear electric dyno 7kN", "Samples": "480"},
    )


def units_row_parentheses(s: Signal) -> Sample:
    """Names row, then a units row in parentheses; force in kgf; semicolons and decimal commas."""
    body = lines(fmt(s.t_s, 5), fmt(s.x_m * 1e3, 2), fmt(s.force_n / G0, 3), sep=";")
    body = [row.replace(".", ",") for row in body]
    return Sample(
        "units_row_parentheses.csv",
        text(["Zeit;Weg;Kraft", "(s);(mm);(kgf)", *body]),
        detected={
            "separator": "semicolon",
            "decimal": ",",
            "header_line": 1,
            "units_line": 2,
            "units": {
                "time": {"unit": "s", "source": "units row"},
                "position": {"unit": "mm", "source": "units row"},
                "force": {"unit": "kgf", "source": "units row"},
            },
        },
        resolution={"time": 1e-5, "position": 1e-5, "force": 1e-3 * G0},
    )


def headerless_mapped(s: Signal) -> Sample:
    """No names row, four tab-separated columns in the rig's own order: force, time, oil
    temperature, position. Only a mapping reads it."""
    body = lines(
        fmt(s.force_n, 2), fmt(s.t_s * 1e3, 3), fmt(s.temperature_k - 273.15, 2), fmt(s.x_m * 1e3, 3), sep="\t"
    )
    return Sample(
        "headerless_mapped.txt",
        text(body),
        hints={
            "columns": {"force": 1, "time": 2, "temperature": 3, "position": 4},
            "units": {"time": "ms", "position": "mm", "force": "N", "temperature": "degC"},
        },
        detected={
            "separator": "tab",
            "header_line": None,
            "columns_source": "mapping",
            "mapping": {"force": "column 1", "time": "column 2", "temperature": "column 3", "position": "column 4"},
        },
        resolution={"time": 1e-6, "position": 1e-6, "force": 0.01, "temperature": 0.01},
    )


def logger_events(s: Signal) -> Sample:
    """A logger that writes text rows into the data: event markers, a comment, a note."""
    body = lines(fmt(s.t_s, 6), fmt(s.x_m * 1e3, 3), fmt(s.force_n, 1), sep=",")
    inserts = {0: "EVENT: settle start", 160: "# cycle 2: valve warm", 320: "EVENT: ramp 1.6 Hz", 400: "Marker,,"}
    rows = ["Time [s],Position [mm],Force [N]"]
    event_lines = []
    for k, row in enumerate(body):
        if k in inserts:
            rows.append(inserts[k])
            event_lines.append(len(rows))
        rows.append(row)
    return Sample(
        "logger_events.csv",
        text(rows),
        detected={"header_line": 1, "skipped_lines": event_lines},
        resolution={"time": 1e-6, "position": 1e-6, "force": 0.1},
    )


def trailing_separators(s: Signal) -> Sample:
    """Every row, the names row too, ends in a separator (a spreadsheet's empty last column)."""
    body = lines(fmt(s.t_s, 6), fmt(s.x_m * 1e3, 3), fmt(s.force_n, 1), sep=";")
    return Sample(
        "trailing_separators.csv",
        text([row + ";" for row in ["Time [s];Position [mm];Force [N]", *body]], newline="\r\n"),
        detected={"separator": "semicolon", "trailing_separator": True, "header_line": 1},
        resolution={"time": 1e-6, "position": 1e-6, "force": 0.1},
    )


def sample_rate_column(s: Signal) -> Sample:
    """No time column: a sample-rate channel written on the first row only, empty below."""
    rate = [f"{RATE_HZ:g}"] + [""] * (s.t_s.size - 1)
    body = lines(fmt(s.x_m * 1e3, 3), fmt(s.force_n, 1), rate, sep=",")
    return Sample(
        "sample_rate_column.csv",
        text(["Position [mm],Force [N],Sample Rate [Hz]", *body]),
        detected={"time_format": "sample-rate column", "sample_rate_hz": RATE_HZ, "header_line": 1},
        resolution={"time": 1e-12, "position": 1e-6, "force": 0.1},
    )


def single_letters(s: Signal) -> Sample:
    """Channel letters only (A..D, D a spare channel): the mapping names them."""
    spare = np.zeros_like(s.t_s)
    body = lines(fmt(s.t_s, 6), fmt(s.force_n, 1), fmt(s.x_m * 1e3, 3), fmt(spare, 1), sep=",")
    return Sample(
        "single_letters.csv",
        text(["A,B,C,D", *body]),
        hints={"columns": {"time": "A", "force": "B", "position": "c"}, "units": {"time": "s", "position": "mm"}},
        detected={
            "columns_source": "header and mapping",
            "mapping": {"time": "A", "force": "B", "position": "C"},
            "columns": {"A": "time", "B": "force", "C": "position"},
        },
        resolution={"time": 1e-6, "position": 1e-6, "force": 0.1},
    )


COUNTS_PER_MM = 40.0  # a 16-bit encoder: 0.025 mm per count
LOAD_N_PER_COUNT = 0.5  # a load cell amplifier's ADC: 0.5 N per count, zero at count 2048


def raw_counts(s: Signal) -> Sample:
    """Raw ADC counts for position and load, with the calibration given as scale and offset."""
    x_counts = np.round(s.x_m * 1e3 * COUNTS_PER_MM) + 32768
    f_counts = np.round(s.force_n / LOAD_N_PER_COUNT) + 2048
    body = lines(fmt(s.t_s, 6), fmt(x_counts, 0), fmt(f_counts, 0), sep=",")
    return Sample(
        "raw_counts.csv",
        text(["Time [s],Disp [counts],Load [counts]", *body]),
        hints={
            "columns": {"position": "Disp", "force": "Load"},
            "units": {"position": "mm", "force": "N"},
            "scale": {"position": 1 / COUNTS_PER_MM, "force": LOAD_N_PER_COUNT},
            "offset": {"position": -32768 / COUNTS_PER_MM, "force": -2048 * LOAD_N_PER_COUNT},
        },
        detected={
            "calibration": {"force": {"scale": 0.5, "offset": -1024.0}, "position": {"scale": 0.025, "offset": -819.2}}
        },
        resolution={"time": 1e-6, "position": 1e-3 / COUNTS_PER_MM, "force": LOAD_N_PER_COUNT},
    )


def force_unit(name: str, header: str, per_n: float, decimals: int, unit: str) -> Callable[[Signal], Sample]:
    def make(s: Signal) -> Sample:
        body = lines(fmt(s.t_s, 6), fmt(s.x_m * 1e3, 3), fmt(s.force_n * per_n, decimals), sep=",")
        return Sample(
            name,
            text([f"Time [s],Position [mm],{header}", *body]),
            detected={"units": {"force": {"unit": unit, "source": "header"}}},
            resolution={"time": 1e-6, "position": 1e-6, "force": 10.0**-decimals / per_n},
        )

    make.__doc__ = f"Force logged as {header}."
    return make


def imperial(s: Signal) -> Sample:
    """An imperial rig: inches, inches per second (``ips``), pounds (``lbs``), milliseconds."""
    body = lines(
        fmt(s.t_s * 1e3, 3), fmt(s.x_m / INCH_M, 5), fmt(s.v_m_s / INCH_M, 4), fmt(s.force_n / LBF_N, 2), sep="\t"
    )
    return Sample(
        "imperial.tsv",
        text(["Time (ms)\tTravel (in)\tVelocity (ips)\tForce (lbs)", *body]),
        detected={
            "units": {
                "time": {"unit": "ms", "source": "header"},
                "position": {"unit": "in", "source": "header"},
                "velocity": {"unit": "in/s", "source": "header"},
                "force": {"unit": "lbf", "source": "header"},
            }
        },
        resolution={"time": 1e-6, "position": 1e-5 * INCH_M, "velocity": 1e-4 * INCH_M, "force": 0.01 * LBF_N},
    )


def legacy_xls(s: Signal) -> Sample | None:
    """An Excel 97-2003 workbook as old dyno software saved it (a preamble, then the table)."""
    try:
        import xlwt
    except ImportError:  # the test then says the sample is missing
        return None
    book = xlwt.Workbook()
    sheet = book.add_sheet("Dyno")
    sheet.write(0, 0, "Rig")
    sheet.write(0, 1, "Roehrig 2VS")
    sheet.write(1, 0, "Run")
    sheet.write(1, 1, "CCDB baseline")
    for j, name in enumerate(["Time (s)", "Position (mm)", "Force (N)"]):
        sheet.write(3, j, name)
    for k in range(s.t_s.size):
        sheet.write(4 + k, 0, round(float(s.t_s[k]), 6))
        sheet.write(4 + k, 1, round(float(s.x_m[k] * 1e3), 3))
        sheet.write(4 + k, 2, round(float(s.force_n[k]), 1))
    buffer = io.BytesIO()
    book.save(buffer)
    return Sample(
        "legacy.xls",
        buffer.getvalue(),
        detected={"format": "xls", "sheet": "Dyno", "header_line": 4},
        resolution={"time": 1e-6, "position": 1e-6, "force": 0.1},
        metadata={"Rig": "Roehrig 2VS", "Run": "CCDB baseline"},
    )


def two_sheets(s: Signal, sheet: str | int) -> Sample:
    """Two runs in one workbook; the second (twice the force, 5 mm further in) is chosen."""
    import openpyxl

    book = openpyxl.Workbook()
    first = book.active
    first.title = "Run 1"
    second = book.create_sheet("Run 2")
    for ws, gain, shift_mm in ((first, 1.0, 0.0), (second, 2.0, 5.0)):
        ws.append(["Time [s]", "Position [mm]", "Force [N]"])
        for t, x, f in zip(s.t_s, s.x_m, s.force_n, strict=True):
            ws.append([round(float(t), 6), round(float(x * 1e3 + shift_mm), 3), round(float(f * gain), 1)])
    buffer = io.BytesIO()
    book.save(buffer)
    return Sample(
        f"two_sheets_by_{'name' if isinstance(sheet, str) else 'number'}.xlsx",
        buffer.getvalue(),
        hints={"sheet": sheet},
        detected={"format": "xlsx", "sheet": "Run 2", "sheets": ["Run 1", "Run 2"]},
        resolution={"time": 1e-6, "position": 1e-6, "force": 0.1},
        expected_x_m=s.x_m + 5e-3,
        expected_force_n=s.force_n * 2.0,
    )


MAKERS: list[Callable[[Signal], Sample | None]] = [
    daq_preamble,
    units_row_parentheses,
    headerless_mapped,
    logger_events,
    trailing_separators,
    sample_rate_column,
    single_letters,
    raw_counts,
    force_unit("force_grams.csv", "Load [g]", 1000.0 / G0, 0, "g"),
    force_unit("force_kgf.csv", "Force (kgf)", 1.0 / G0, 3, "kgf"),
    force_unit("force_lbs.csv", "Force [lbs]", 1.0 / LBF_N, 2, "lbf"),
    force_unit("force_kp.csv", "Kraft [kp]", 1.0 / G0, 3, "kgf"),
    imperial,
    legacy_xls,
    lambda s: two_sheets(s, "run 2"),
    lambda s: two_sheets(s, 2),
]


def samples(signal: Signal | None = None) -> list[Sample]:
    signal = signal or model_signal()
    return [sample for make in MAKERS if (sample := make(signal)) is not None]


def main() -> None:
    HERE.mkdir(parents=True, exist_ok=True)
    for sample in samples():
        (HERE / sample.name).write_bytes(sample.content)
        print(f"wrote {sample.name} ({len(sample.content)} bytes)")


if __name__ == "__main__":
    main()
