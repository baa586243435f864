"""The characteristic as one plain CSV table, in SI units, long form (a setting column).

First what made it, as ``# key=value`` comment lines (the form of the service's other CSV files:
spreadsheets can skip lines starting with '#'); then a header and one row per point of every
curve, setting by setting, each from the fastest rebound test through (0, 0) to the fastest
compression test:

    setting,ls_compression_clicks,hs_compression_turns,ls_rebound_clicks,hs_rebound_turns,
    direction,velocity_m_s,force_n,amplitude_m,frequency_hz

``setting`` counts from 1; ``direction`` is compression, rebound or rest (the (0, 0) point, which
has no test, so its amplitude and frequency are empty); velocity and force carry the thesis's sign
(compression positive, docs/physics.md). Numbers are written in full (Python's shortest repr), so
the table reads back to the very floats that were solved.
"""

from __future__ import annotations

import csv
from typing import TextIO

from app.physics import AdjusterSettings
from app.physics.tables import csv_cell

from .characteristic import METHOD, METHOD_TEXT, ORIGIN_TEXT, SIGN_TEXT, Characteristic

POINT_COLUMNS = ("direction", "velocity_m_s", "force_n", "amplitude_m", "frequency_hz")


def header() -> list[str]:
    return ["setting", *AdjusterSettings.model_fields, *POINT_COLUMNS]


def _comment(text: object) -> str:
    return " ".join(str(text).splitlines())


def write_characteristic_csv(characteristic: Characteristic, stream: TextIO) -> None:
    c = characteristic
    about = {
        "damper_name": c.damper_name,
        "damper_source": c.damper_source,
        "model_version": c.model_version,
        "method": METHOD,
        "made_by": METHOD_TEXT,
        "sign": SIGN_TEXT,
        "origin": ORIGIN_TEXT,
        "cycles": c.cycles,
        "steps_per_cycle": c.steps_per_cycle,
        "viscous": c.effects.viscous,
        "inertia": c.effects.inertia,
        "friction": c.effects.friction,
        "discharge": c.effects.discharge,
        "seat_leakage": c.effects.seat_leakage,
        "valve_dynamics": c.effects.valve_dynamics,
        "preload_spread": c.effects.preload_spread,
        **dict(c.notes),
    }
    for key, value in about.items():
        stream.write(f"# {_comment(key)}={_comment(csv_cell(value))}\n")
    writer = csv.writer(stream, lineterminator="\n")
    writer.writerow(header())
    tests = c.peak_velocity_m_s.size
    for index, curve in enumerate(c.curves):
        settings = [csv_cell(value) for value in curve.settings.model_dump().values()]
        velocity, force = c.signed_curve(index)
        for k, (v, f) in enumerate(zip(velocity, force, strict=True)):
            # signed_curve: tests - 1 .. 0 in rebound, the origin, then tests 0 .. tests - 1 in compression
            test = tests - 1 - k if k < tests else (k - tests - 1 if k > tests else None)
            direction = "rebound" if k < tests else ("compression" if k > tests else "rest")
            amplitude = "" if test is None else csv_cell(float(c.amplitude_m[test]))
            frequency = "" if test is None else csv_cell(float(c.frequency_hz[test]))
            writer.writerow(
                [index + 1, *settings, direction, csv_cell(float(v)), csv_cell(float(f)), amplitude, frequency]
            )
