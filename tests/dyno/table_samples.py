"""Force-velocity tables made from the model, in every shape a rig or a vendor writes them.

The points are the model's exact peak-velocity points (``app.physics.diagrams.peak_velocity_diagram``,
the same sine tests ``app.dyno.pvp_points`` runs) of the preset ``cane-creek-double-barrel`` at two
adjuster settings, written as tables: velocity + compression + rebound columns, a velocity column
per direction with different speeds (blank cells where one direction has fewer), a C/R direction
column, signed velocity and force (both conventions), several settings side by side; in N and m/s,
lbf and in/s, kgf and mm/s; comma-separated or semicolon with decimal commas; with preambles and a
units row; with and without the static gas force. Speeds are round numbers of the file's unit,
forces rounded as a rig's export rounds them, so a reader that gets the points back does so within
half the last digit.

``manifest.json`` beside the samples says, per file, what the parser should detect (shape,
separator, decimal mark, units, settings with their adjusters, sign convention), the speeds written
[m/s], the model's unrounded forces [N] (compression positive, rebound negative, without the static
force) and the resolution of the file's numbers [m/s, N]; and, for the refused samples, the line,
column and words of the error.

    python -m tests.dyno.table_samples     # writes tests/data/dyno/tables/
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from app.dyno.pvp_points import MODEL_CYCLES, MODEL_STEPS_PER_CYCLE
from app.dyno.units import si_factor
from app.physics import AdjusterSettings, PeakVelocitySeries, load_preset
from app.physics.diagrams import peak_velocity_diagram

OUT = Path(__file__).resolve().parents[1] / "data" / "dyno" / "tables"
PRESET = "cane-creek-double-barrel"
AMPLITUDE_M = 0.0125
"""Half the 25 mm stroke of the crank tests behind the tables [m]."""
SETTINGS = {
    "12 clicks": AdjusterSettings(),
    "4 clicks": AdjusterSettings(
        ls_compression_clicks=4, ls_rebound_clicks=4, hs_compression_turns=1.0, hs_rebound_turns=1.0
    ),
}
"""Two adjuster settings of the preset: its default and a stiffer one (fewer clicks out, less preload)."""
GAS_FORCE_N = 150.0
"""Static force of the samples that include it [N]: large enough that slow rebound reads positive."""

SPEEDS = {
    "m/s": [0.025, 0.05, 0.1, 0.2, 0.3, 0.5, 0.8, 1.2],
    "in/s": [1.0, 2.0, 4.0, 8.0, 12.0, 20.0, 32.0, 48.0],
    "mm/s": [25.0, 50.0, 100.0, 200.0, 300.0, 500.0, 800.0, 1200.0],
}
DECIMALS = {"N": 1, "lbf": 2, "kgf": 2}
"""Decimals of a force in each unit, as exports round them."""


def model_forces(settings: AdjusterSettings, speeds_m_s: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    """The model's force at each peak speed [N]: (compression > 0, rebound < 0), no static force."""
    v = np.asarray(speeds_m_s, dtype=float)
    series = PeakVelocitySeries(
        amplitudes_m=[AMPLITUDE_M] * v.size,
        frequencies_hz=list(v / (2.0 * math.pi * AMPLITUDE_M)),
        cycles=MODEL_CYCLES,
        steps_per_cycle=MODEL_STEPS_PER_CYCLE,
    )
    pvp = peak_velocity_diagram(load_preset(PRESET), settings, series)
    return pvp.compression_force_n, pvp.rebound_force_n


def _si(unit: str, quantity: str) -> float:
    return si_factor(quantity, unit)[0]


@dataclass(frozen=True)
class Style:
    """How a file writes its numbers and rows."""

    separator: str = ","
    decimal_comma: bool = False
    velocity_unit: str = "m/s"
    force_unit: str = "N"
    preamble: tuple[str, ...] = ()

    def number(self, value: float | None, decimals: int) -> str:
        if value is None:
            return ""
        text = f"{value:.{decimals}f}"
        return text.replace(".", ",") if self.decimal_comma else text

    def velocity(self, value_si: float) -> str:
        value = value_si / _si(self.velocity_unit, "velocity")
        return self.number(value, 6 if abs(value - round(value, 3)) > 1e-9 else 3)

    def force(self, value_n: float) -> str:
        return self.number(value_n / _si(self.force_unit, "force"), DECIMALS[self.force_unit])

    @property
    def force_resolution_n(self) -> float:
        return 0.5 * 10.0 ** -DECIMALS[self.force_unit] * _si(self.force_unit, "force")

    @property
    def speeds_m_s(self) -> list[float]:
        return [s * _si(self.velocity_unit, "velocity") for s in SPEEDS[self.velocity_unit]]

    def text(self, rows: Sequence[Sequence[str]]) -> str:
        return "\n".join([*self.preamble, *(self.separator.join(r) for r in rows)]) + "\n"


def _points(labels: Sequence[str], speeds_c: Sequence[float], speeds_r: Sequence[float] | None = None) -> dict:
    speeds_r = speeds_c if speeds_r is None else speeds_r
    out = {}
    for label in labels:
        comp, _ = model_forces(SETTINGS[label], speeds_c)
        _, reb = model_forces(SETTINGS[label], speeds_r)
        out[label] = {
            "compression_velocity_m_s": list(speeds_c),
            "compression_force_n": comp.tolist(),
            "rebound_velocity_m_s": list(speeds_r),
            "rebound_force_n": reb.tolist(),
        }
    return out


def _entry(style: Style, shape: str, points: dict, names: dict[str, str], **extra: Any) -> dict[str, Any]:
    return {
        "shape": shape,
        "separator": "comma" if style.separator == "," else "semicolon",
        "decimal": "," if style.decimal_comma else ".",
        "header_line": len(style.preamble) + 1,
        "units": {"velocity": style.velocity_unit, "force": style.force_unit},
        "settings": {names.get(label, label): SETTINGS[label].model_dump() for label in points},
        "points": {names.get(label, label): p for label, p in points.items()},
        "force_resolution_n": style.force_resolution_n,
        "hints": {},
        "static_force_n": 0.0,
        **extra,
    }


def compression_rebound(
    style: Style,
    header: Sequence[str],
    magnitudes: bool = False,
    negate: bool = False,
    gas_n: float = 0.0,
    label: str = "12 clicks",
) -> tuple[str, dict]:
    """Velocity + compression + rebound force of one setting."""
    points = _points([label], style.speeds_m_s)[label]
    rows = [list(header)]
    sign = -1.0 if negate else 1.0
    for v, c, r in zip(
        points["compression_velocity_m_s"], points["compression_force_n"], points["rebound_force_n"], strict=True
    ):
        reb = -(r + gas_n) if magnitudes else r + gas_n
        rows.append([style.velocity(v), style.force(sign * (c + gas_n)), style.force(sign * reb)])
    return style.text(rows), {label: points}


def per_direction(style: Style) -> tuple[str, dict]:
    """v_comp, F_comp, v_reb, F_reb: rebound tested at more, other speeds than compression."""
    unit = _si(style.velocity_unit, "velocity")
    speeds = SPEEDS[style.velocity_unit]
    comp_speeds = [s * unit for s in speeds[::2]]
    reb_speeds = [s * unit * 1.5 for s in speeds[:-1]]
    label = "12 clicks"
    points = _points([label], comp_speeds, reb_speeds)[label]
    u, f = style.velocity_unit, style.force_unit
    rows = [[f"v_comp [{u}]", f"F_comp [{f}]", f"v_reb [{u}]", f"F_reb [{f}]"]]
    for k in range(max(len(comp_speeds), len(reb_speeds))):
        row = ["", "", "", ""]
        if k < len(comp_speeds):
            row[:2] = [style.velocity(comp_speeds[k]), style.force(points["compression_force_n"][k])]
        if k < len(reb_speeds):
            row[2:] = [style.velocity(reb_speeds[k]), style.force(points["rebound_force_n"][k])]
        rows.append(row)
    return style.text(rows), {label: points}


def direction_column(style: Style, words: tuple[str, str] = ("C", "R")) -> tuple[str, dict]:
    """Direction, velocity, force magnitude: the rows of each direction one after the other."""
    label = "12 clicks"
    points = _points([label], style.speeds_m_s)[label]
    rows = [["Direction", f"Velocity ({style.velocity_unit})", f"Force ({style.force_unit})"]]
    for word, key in zip(words, ("compression", "rebound"), strict=True):
        for v, force in zip(points[f"{key}_velocity_m_s"], points[f"{key}_force_n"], strict=True):
            rows.append([word, style.velocity(v), style.force(abs(force))])
    return style.text(rows), {label: points}


def signed(
    style: Style,
    header: Sequence[str],
    labels: Sequence[str] = ("12 clicks",),
    velocity_sign: float = 1.0,
    force_sign: float = 1.0,
    gas_n: float = 0.0,
) -> tuple[str, dict]:
    """Signed velocity and force, slowest rebound first to fastest compression: the sign of a
    compression speed is ``velocity_sign``, of a compression force ``force_sign`` (thesis: both +1)."""
    points = _points(labels, style.speeds_m_s)
    first = points[labels[0]]
    order = [("rebound", k) for k in reversed(range(len(first["rebound_velocity_m_s"])))] + [
        ("compression", k) for k in range(len(first["compression_velocity_m_s"]))
    ]
    rows = [list(header)]
    for key, k in order:
        direction = 1.0 if key == "compression" else -1.0
        v = first[f"{key}_velocity_m_s"][k]
        row = [style.velocity(velocity_sign * direction * v)]
        for label in labels:
            row.append(style.force(force_sign * (points[label][f"{key}_force_n"][k] + gas_n)))
        rows.append(row)
    return style.text(rows), points


def side_by_side(style: Style, header: Sequence[str], units_row: Sequence[str] | None = None) -> tuple[str, dict]:
    """One velocity column, then compression and rebound of each setting."""
    labels = list(SETTINGS)
    points = _points(labels, style.speeds_m_s)
    rows = [list(header)] + ([list(units_row)] if units_row else [])
    for k, v in enumerate(style.speeds_m_s):
        row = [style.velocity(v)]
        for label in labels:
            row += [
                style.force(points[label]["compression_force_n"][k]),
                style.force(points[label]["rebound_force_n"][k]),
            ]
        rows.append(row)
    return style.text(rows), points


PREAMBLE = ("Customer;Example Racing", "Damper;Cane Creek Double Barrel", "Date;2024-03-14", "")
PREAMBLE_COMMA = ("Test: CVP table", "Operator: J. Doe", "")


def samples() -> tuple[dict[str, tuple[str, dict[str, Any]]], dict[str, tuple[str, dict[str, Any]]]]:
    """{file name: (text, manifest entry)} of the readable samples and of the refused ones."""
    good: dict[str, tuple[str, dict[str, Any]]] = {}

    def add(
        name: str, style: Style, shape: str, made: tuple[str, dict], names: dict[str, str] | None = None, **extra: Any
    ) -> None:
        text, points = made
        good[name] = (text, _entry(style, shape, points, names or {}, **extra))

    si = Style()
    add(
        "cr_si.csv",
        si,
        "compression_rebound",
        compression_rebound(si, ["Velocity [m/s]", "Compression [N]", "Rebound [N]"]),
        {"12 clicks": "cr_si"},
        sign={"value": "compression_positive", "source": "detected"},
    )
    imperial = Style(velocity_unit="in/s", force_unit="lbf", preamble=PREAMBLE_COMMA)
    add(
        "cr_imperial_magnitudes.csv",
        imperial,
        "compression_rebound",
        compression_rebound(imperial, ["Velocity (in/s)", "Comp (lbf)", "Reb (lbf)"], magnitudes=True),
        {"12 clicks": "cr_imperial_magnitudes"},
        sign={"value": "compression_positive", "source": "detected"},
        rebound_note="given as magnitudes: made negative",
    )
    metric = Style(separator=";", decimal_comma=True, velocity_unit="mm/s", force_unit="kgf", preamble=PREAMBLE)
    add(
        "cr_kgf_semicolon.csv",
        metric,
        "compression_rebound",
        compression_rebound(metric, ["v [mm/s]", "F_bump [kgf]", "F_rebound [kgf]"]),
        {"12 clicks": "cr_kgf_semicolon"},
        sign={"value": "compression_positive", "source": "detected"},
    )
    add(
        "cr_compression_negative.csv",
        si,
        "compression_rebound",
        compression_rebound(si, ["Velocity [m/s]", "Comp [N]", "Reb [N]"], negate=True),
        {"12 clicks": "cr_compression_negative"},
        sign={"value": "compression_negative", "source": "detected"},
    )
    add(
        "cr_with_gas.csv",
        imperial,
        "compression_rebound",
        compression_rebound(imperial, ["Velocity (in/s)", "Comp (lbf)", "Reb (lbf)"], gas_n=GAS_FORCE_N),
        {"12 clicks": "cr_with_gas"},
        static_force_n=GAS_FORCE_N,
        sign={"value": "compression_positive", "source": "detected"},
    )
    add(
        "per_direction_lbf.csv",
        Style(separator=";", velocity_unit="in/s", force_unit="lbf"),
        "per_direction",
        per_direction(Style(separator=";", velocity_unit="in/s", force_unit="lbf")),
        {"12 clicks": "per_direction_lbf"},
        sign={"value": "compression_positive", "source": "detected"},
    )
    add(
        "per_direction_si_comma.csv",
        Style(separator=";", decimal_comma=True),
        "per_direction",
        per_direction(Style(separator=";", decimal_comma=True)),
        {"12 clicks": "per_direction_si_comma"},
        sign={"value": "compression_positive", "source": "detected"},
    )
    kgf = Style(velocity_unit="mm/s", force_unit="kgf", preamble=PREAMBLE_COMMA)
    add(
        "direction_column_kgf.csv",
        kgf,
        "direction_column",
        direction_column(kgf),
        {"12 clicks": "direction_column_kgf"},
        sign={"value": "compression_positive", "source": "detected"},
        rebound_note="given as magnitudes: made negative",
    )
    add(
        "direction_column_words.csv",
        si,
        "direction_column",
        direction_column(si, ("bump", "rebound")),
        {"12 clicks": "direction_column_words"},
        sign={"value": "compression_positive", "source": "detected"},
    )
    add(
        "signed_si.csv",
        si,
        "signed",
        signed(si, ["Velocity [m/s]", "Force [N]"]),
        {"12 clicks": "signed_si"},
        sign={"value": "compression_positive", "source": "undetermined"},
    )
    add(
        "signed_with_gas_lbf.csv",
        imperial,
        "signed",
        signed(imperial, ["Velocity (in/s)", "Force (lbf)"], gas_n=GAS_FORCE_N),
        {"12 clicks": "signed_with_gas_lbf"},
        static_force_n=GAS_FORCE_N,
        sign={"value": "compression_positive", "source": "undetermined"},
    )
    # a rig whose positive is rebound for both channels: the same numbers as the thesis, negated
    add(
        "signed_extension_positive.csv",
        si,
        "signed",
        signed(si, ["Velocity [m/s]", "Force [N]"], velocity_sign=-1.0, force_sign=-1.0),
        {"12 clicks": "signed_extension_positive"},
        hints={"force_positive": "extension"},
        sign={"value": "compression_negative", "source": "hint"},
    )
    # velocity positive in compression but force positive in rebound: readable with the hint only
    semicolon = Style(separator=";", decimal_comma=True, preamble=PREAMBLE)
    add(
        "signed_opposite_semicolon.csv",
        semicolon,
        "signed",
        signed(semicolon, ["v [m/s]", "F [N]"], force_sign=-1.0),
        {"12 clicks": "signed_opposite_semicolon"},
        hints={"force_positive": "extension"},
        sign={"value": "compression_negative", "source": "hint"},
    )
    clicks = Style(velocity_unit="in/s", force_unit="lbf")
    add(
        "settings_clicks_lbf.csv",
        clicks,
        "compression_rebound",
        side_by_side(
            clicks,
            ["Velocity (in/s)", "Comp 12 clicks", "Reb 12 clicks", "Comp 4 clicks", "Reb 4 clicks"],
            ["in/s", "lbf", "lbf", "lbf", "lbf"],
        ),
        sign={"value": "compression_positive", "source": "detected"},
        units_line=2,
    )
    lsc = Style(separator=";", decimal_comma=True)
    add(
        "settings_lsc_hsc.csv",
        lsc,
        "compression_rebound",
        side_by_side(lsc, ["v [m/s]", "LSC12/HSC2 C [N]", "LSC12/HSC2 R [N]", "LSC4/HSC1 C [N]", "LSC4/HSC1 R [N]"]),
        {"12 clicks": "LSC12/HSC2", "4 clicks": "LSC4/HSC1"},
        sign={"value": "compression_positive", "source": "detected"},
    )
    sign_ab = Style(preamble=PREAMBLE_COMMA)
    add(
        "settings_signed.csv",
        sign_ab,
        "signed",
        signed(sign_ab, ["Velocity", "Setting A", "Setting B"], labels=("12 clicks", "4 clicks")),
        {"12 clicks": "Setting A", "4 clicks": "Setting B"},
        units={"velocity": "m/s", "force": "N"},
        sign={"value": "compression_positive", "source": "undetermined"},
    )

    refused: dict[str, tuple[str, dict[str, Any]]] = {}
    text, _ = signed(si, ["Velocity [m/s]", "Force [N]"], force_sign=-1.0)
    refused["refused_signed_opposite.csv"] = (
        text,
        {"hints": {}, "line": 2, "column": 2, "fragment": "set ParseHints.force_positive"},
    )
    text, _ = per_direction(Style())
    lines = text.splitlines()
    cells = lines[3].split(",")
    cells[3] = ""  # the rebound force of line 4 is blank, its velocity is not
    lines[3] = ",".join(cells)
    refused["refused_blank_force.csv"] = (
        "\n".join(lines) + "\n",
        {"hints": {}, "line": 4, "column": 4, "fragment": "blank beside"},
    )
    text, _ = direction_column(si)
    lines = text.splitlines()
    lines[5] = "X" + lines[5][1:]
    refused["refused_direction_cell.csv"] = (
        "\n".join(lines) + "\n",
        {"hints": {}, "line": 6, "column": 1, "fragment": "expected a direction"},
    )
    text, _ = side_by_side(si, ["Velocity [m/s]", "Comp [N]", "Reb [N]", "Comp [N]", "Reb [N]"])
    refused["refused_two_compression.csv"] = (
        text,
        {"hints": {}, "line": 1, "column": 4, "fragment": "ParseHints.columns"},
    )
    refused["refused_no_velocity.csv"] = (
        "Comp [N],Reb [N]\n100,-80\n200,-150\n",
        {"hints": {}, "line": 1, "column": None, "fragment": "no velocity column"},
    )
    return good, refused


def write(out: Path = OUT) -> None:
    out.mkdir(parents=True, exist_ok=True)
    good, refused = samples()
    for name, (text, _) in {**good, **refused}.items():
        (out / name).write_text(text, encoding="utf-8")
    manifest = {
        "preset": PRESET,
        "amplitude_m": AMPLITUDE_M,
        "samples": {name: entry for name, (_, entry) in good.items()},
        "refused": {name: entry for name, (_, entry) in refused.items()},
    }
    (out / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n", encoding="utf-8")


if __name__ == "__main__":
    write()


def detection_cases() -> list[tuple[str, str, bytes, dict[str, Any]]]:
    """(class, name, bytes, hints) of every committed table sample, for tests/dyno/detection_table.py."""
    manifest = json.loads((OUT / "manifest.json").read_text())
    cases = []
    for group, cls in (("samples", "force-velocity table"), ("refused", "force-velocity table (refused)")):
        for name, entry in manifest[group].items():
            cases.append((cls, name, (OUT / name).read_bytes(), dict(entry.get("hints") or {})))
    return cases
