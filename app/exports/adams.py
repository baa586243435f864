"""An MSC Adams/Car damper property file (``.dpr``) of a characteristic, in the TeimOrbit format.

TeimOrbit, as the property-file readers document it: ``$`` starts a comment line; ``[NAME]`` opens
a block, which ends where the next block begins; ``(NAME)`` a sub-block; ``KEY = value`` a
parameter, its value a number or a quoted string; ``{ col col }`` a table header, followed by one
row of values per line until the next table, sub-block, block or comment. A damper file declares
its units in ``[UNITS]`` and holds its force-velocity table under ``[CURVE]`` as ``{ vel force }``,
velocity in LENGTH / TIME and force in FORCE.

What this file holds, in order:

- ``[MDI_HEADER]``: FILE_TYPE 'dpr', FILE_VERSION 4.0, FILE_FORMAT 'ASCII', and a (COMMENTS)
  sub-block naming the damper and the model.
- ``[UNITS]``: the units every number below is written in (mm, newton, second by default; velocity
  in mm/s). The numbers are converted from SI here and nowhere else.
- ``[MODEL]``: the damper, where it came from, the model version, how the curves were made, the
  passage effects, the sign convention (also as ``$`` comments, for a reader of the file).
- ``[TESTS]``: the sine tests behind every curve, ``{ vel amplitude frequency }``.
- ``[SETTINGS]``: one row per curve, ``{ setting <the adjuster settings> }``.
- one ``[CURVE]`` block per setting, in the order of ``[SETTINGS]``, each ``{ vel force }`` from
  velocity strictly increasing through (0, 0). Adams/Car reads the damper's velocity as the rate
  of change of its length, positive in extension, and the force as positive with it, so by default
  rebound is positive (``POSITIVE_VELOCITY = 'extension'``): the thesis's sign (docs/physics.md,
  compression positive) turned over on both axes. ``positive_velocity="compression"`` keeps the
  thesis's sign, for tools that read it that way. Adams/Car takes one curve a damper file, so give
  one setting per file for Adams; a file of several is for review.

Numbers are written with :data:`SIGNIFICANT_DIGITS` significant digits; text is kept to printable
ASCII on one line (a damper's free-text name cannot open a block of its own).
"""

from __future__ import annotations

import math
import textwrap
from typing import Literal, TextIO

from app.core.units import factor
from app.physics import AdjusterSettings

from .characteristic import METHOD, METHOD_TEXT, ORIGIN_TEXT, SIGN_TEXT, Characteristic
from .errors import ExportError

LengthUnit = Literal["mm", "cm", "meter", "inch"]
ForceUnit = Literal["newton", "knewton", "kg_force", "pound_force"]
LENGTH_UNITS: dict[LengthUnit, str] = {"mm": "mm", "cm": "cm", "meter": "m", "inch": "in"}
"""TeimOrbit LENGTH unit -> its spelling in the service's unit registry (app.core.units)."""
FORCE_UNITS: dict[ForceUnit, str] = {"newton": "N", "knewton": "kN", "kg_force": "kgf", "pound_force": "lbf"}
"""TeimOrbit FORCE unit -> its spelling in the service's unit registry (app.core.units)."""
TIME_UNIT = "second"
"""Every time and frequency is in seconds (1/second): the model's own unit."""
ANGLE_UNIT = "degrees"
MASS_UNIT = "kg"
FILE_VERSION = "4.0"
SIGNIFICANT_DIGITS = 8
MAX_TEXT_CHARS = 200
"""Longest quoted text value written [characters] (a comment: four times that, wrapped at 80);
longer ones end in '...'."""
_WIDTH = 80
_THESIS = "Meissen, Development and Validation of a Physical Model for a Modern Twin Tube Damper"


def number(value: float) -> str:
    """A value with SIGNIFICANT_DIGITS significant digits ('-0' written '0')."""
    if not math.isfinite(value):
        raise ExportError("curve", value, "every number written must be finite")
    text = f"{value:.{SIGNIFICANT_DIGITS}g}"
    return "0" if text == "-0" else text


def plain_text(value: object, limit: int = MAX_TEXT_CHARS) -> str:
    """Printable ASCII on one line, at most ``limit`` characters: anything else becomes '?'."""
    text = "".join(c if " " <= c <= "~" else "?" for c in str(value))
    return text if len(text) <= limit else text[: limit - 3] + "..."


def comment_lines(text: str) -> list[str]:
    """``$`` comment lines of printable ASCII, wrapped at 80 characters (continuations indented)."""
    lines = textwrap.wrap(
        plain_text(text, 4 * MAX_TEXT_CHARS), _WIDTH - 2, subsequent_indent="  ", break_on_hyphens=False
    )
    return [f"$ {line}" for line in lines]


def quoted(value: object) -> str:
    """A TeimOrbit quoted string (no escapes exist: a single quote inside becomes a backquote)."""
    return "'" + plain_text(value).replace("'", "`") + "'"


def banner(name: str) -> str:
    """``$-----...NAME``, 80 characters, the section rule of property files."""
    return "$" + "-" * max(3, _WIDTH - 1 - len(name)) + name


def setting_text(settings: AdjusterSettings) -> str:
    return ", ".join(f"{name} = {value:g}" for name, value in settings.model_dump().items())


PositiveVelocity = Literal["extension", "compression"]
POSITIVE_VELOCITY_TEXT: dict[str, str] = {
    "extension": "velocity > 0 and force > 0 are rebound (extension, rod moving out: the rate of change of "
    "the damper's length, as Adams/Car reads it); compression is negative",
    "compression": SIGN_TEXT,
}


def write_dpr(
    characteristic: Characteristic,
    stream: TextIO,
    *,
    length_unit: LengthUnit = "mm",
    force_unit: ForceUnit = "newton",
    positive_velocity: PositiveVelocity = "extension",
) -> None:
    """Write ``characteristic`` as a damper property file in the given LENGTH and FORCE units, with
    rebound (``"extension"``, Adams/Car's reading) or compression positive."""
    if positive_velocity not in POSITIVE_VELOCITY_TEXT:
        raise ExportError("positive_velocity", positive_velocity, "must be 'extension' or 'compression'")
    flip = positive_velocity == "extension"
    if length_unit not in LENGTH_UNITS:
        raise ExportError("length_unit", length_unit, f"must be one of {', '.join(LENGTH_UNITS)}")
    if force_unit not in FORCE_UNITS:
        raise ExportError("force_unit", force_unit, f"must be one of {', '.join(FORCE_UNITS)}")
    # numbers in the file per SI unit [1/m], [1/N]: the registry's exact definitions
    per_length = 1.0 / factor(LENGTH_UNITS[length_unit], "position")
    per_force = 1.0 / factor(FORCE_UNITS[force_unit], "force")
    c = characteristic
    lines = [
        banner("MDI_HEADER"),
        "[MDI_HEADER]",
        "FILE_TYPE = 'dpr'",
        f"FILE_VERSION = {FILE_VERSION}",
        "FILE_FORMAT = 'ASCII'",
        "(COMMENTS)",
        "{comment_string}",
        quoted(f"Damper force-velocity characteristic: {c.damper_name} ({c.damper_source})"),
        quoted(f"Damper model of {_THESIS}, version {c.model_version}"),
        banner("UNITS"),
        f"$ velocity in {length_unit}/{TIME_UNIT}, force in {force_unit}",
        "[UNITS]",
        f"LENGTH = '{length_unit}'",
        f"ANGLE = '{ANGLE_UNIT}'",
        f"FORCE = '{force_unit}'",
        f"MASS = '{MASS_UNIT}'",
        f"TIME = '{TIME_UNIT}'",
        banner("MODEL"),
        *(
            comment
            for line in (
                f"damper: {c.damper_name} ({c.damper_source})",
                f"model: {_THESIS}; model version {c.model_version}",
                f"made by: {METHOD_TEXT}",
                f"tests: {c.peak_velocity_m_s.size} velocities, {c.cycles} cycle(s) of {c.steps_per_cycle} steps each",
                f"passage effects: viscous {'on' if c.effects.viscous else 'off'}, inertia "
                + ("on" if c.effects.inertia else "off"),
                f"friction: {c.effects.friction} (effects.friction)",
                f"discharge: {c.effects.discharge} (effects.discharge)",
                f"seat leakage: {'on' if c.effects.seat_leakage else 'off'} (effects.seat_leakage)",
                f"valve dynamics: {'on' if c.effects.valve_dynamics else 'off'} (effects.valve_dynamics)",
                f"preload spread: {'on' if c.effects.preload_spread else 'off'} (effects.preload_spread)",
                f"sign: {POSITIVE_VELOCITY_TEXT[positive_velocity]}",
                ORIGIN_TEXT,
                *(f"{name}: {text}" for name, text in c.notes),
            )
            for comment in comment_lines(line)
        ),
        "[MODEL]",
        f"DAMPER_NAME = {quoted(c.damper_name)}",
        f"DAMPER_SOURCE = {quoted(c.damper_source)}",
        f"MODEL_VERSION = {quoted(c.model_version)}",
        f"METHOD = '{METHOD}'",
        f"VISCOUS = '{'yes' if c.effects.viscous else 'no'}'",
        f"INERTIA = '{'yes' if c.effects.inertia else 'no'}'",
        f"POSITIVE_VELOCITY = '{positive_velocity}'",
        f"CYCLES = {c.cycles}",
        f"STEPS_PER_CYCLE = {c.steps_per_cycle}",
        *(f"{_key(name)} = {quoted(text)}" for name, text in c.notes),
        banner("TESTS"),
        *comment_lines(
            f"one sine test per velocity: vel [{length_unit}/{TIME_UNIT}], amplitude [{length_unit}], "
            f"frequency [1/{TIME_UNIT}]"
        ),
        "[TESTS]",
        "{ vel amplitude frequency }",
        *(
            _row(v * per_length, a * per_length, f)
            for v, a, f in zip(c.peak_velocity_m_s, c.amplitude_m, c.frequency_hz, strict=True)
        ),
    ]
    names = list(AdjusterSettings.model_fields)
    lines += [
        banner("SETTINGS"),
        "$ one row per [CURVE] block below, in order",
        "[SETTINGS]",
        "{ setting " + " ".join(names) + " }",
    ]
    lines += [_row(i + 1, *(getattr(curve.settings, name) for name in names)) for i, curve in enumerate(c.curves)]
    for i, curve in enumerate(c.curves):
        velocity, force = c.signed_curve(i)
        if flip:  # both axes turn over; reversed so that velocity still increases
            velocity, force = -velocity[::-1], -force[::-1]
        title = f"setting {i + 1} of {len(c.curves)}: {setting_text(curve.settings)}"
        lines += [
            banner("CURVE"),
            *comment_lines(title),
            *comment_lines(f"vel [{length_unit}/{TIME_UNIT}], force [{force_unit}]: {positive_velocity} positive"),
            "[CURVE]",
            "{ vel force }",
        ]
        lines += [_row(v * per_length, f * per_force) for v, f in zip(velocity, force, strict=True)]
    stream.write("\n".join(lines) + "\n")


def _row(*values: float) -> str:
    return " ".join(f"{number(float(v)):>16}" for v in values)


def _key(name: str) -> str:
    """A note's name as a parameter key: upper case letters, digits and underscores."""
    return "".join(c if c.isascii() and c.isalnum() else "_" for c in name).upper() or "NOTE"
