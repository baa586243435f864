"""The units the edges of the service read and write (dyno logs, setup sheets, exports), defined once.

Every non-SI unit comes from one pint registry (pint's own definitions, which hold the exact ones:
1 in = 0.0254 m, 1 lbf = 0.45359237 kg x 9.80665 m/s^2, 1 kgf = 9.80665 N), plus one alias table
for what test rigs write that pint spells otherwise or reads as something else (``lbs``, ``kp``,
``ips``, ``C`` for degrees Celsius rather than coulombs, ``F`` for Fahrenheit rather than farads).

Conversions are asked once per column, never per value: :func:`to_si` gives the ``(factor,
offset)`` of ``si = value * factor + offset`` for a unit spelling and a quantity, and the caller
applies it to a whole numpy array. A mass unit given for a force (``g``, ``kg``, ``lb``: the load
cells that read in grams or kilograms) is its weight under standard gravity, as rigs mean it.

pint is imported on the first conversion (its import and registry take ~0.3 s), so modules that
only name units stay cheap to import.
"""

from __future__ import annotations

import functools
import re
from typing import TYPE_CHECKING, Final

if TYPE_CHECKING:  # pragma: no cover
    import pint

QUANTITIES: Final = ("time", "position", "velocity", "force", "temperature", "pressure", "sample_rate")
"""The quantities a dyno or sheet column can be, and their SI units below."""

SI_UNITS: Final[dict[str, str]] = {
    "time": "s",
    "position": "m",
    "velocity": "m/s",
    "force": "N",
    "temperature": "K",
    "pressure": "Pa",
    "sample_rate": "Hz",
}
_DIMENSIONS: Final[dict[str, str]] = {
    "time": "[time]",
    "position": "[length]",
    "velocity": "[length] / [time]",
    "force": "[force]",
    "temperature": "[temperature]",
    "pressure": "[pressure]",
    "sample_rate": "1 / [time]",
}

ALIASES: Final[dict[str, str]] = {
    # force: what rigs write for pound-force, kilogram-force and kilopond
    "lbs": "lbf",
    "lbsf": "lbf",
    "kp": "kgf",
    "kgf": "kgf",
    "kilopond": "kgf",
    "kn": "kN",
    "n": "N",
    "newton": "N",
    "newtons": "N",
    # lengths and velocities
    "inch": "inch",
    "inches": "inch",
    "ips": "inch / s",
    "in/s": "inch / s",
    "in/sec": "inch / s",
    "mm/sec": "mm / s",
    "m/sec": "m / s",
    "mps": "m / s",
    "cm/sec": "cm / s",
    "metre": "m",
    "meter": "m",
    # time
    "sec": "s",
    "secs": "s",
    "msec": "ms",
    # temperatures: pint reads C as coulomb and F as farad
    "c": "degC",
    "degc": "degC",
    "deg c": "degC",
    "celsius": "degC",
    "f": "degF",
    "degf": "degF",
    "deg f": "degF",
    "fahrenheit": "degF",
    "k": "K",
    "kelvin": "K",
    # pressure
    "psi": "psi",
    "bar": "bar",
    "mbar": "mbar",
    "kpa": "kPa",
    "mpa": "MPa",
    "pa": "Pa",
    # rates
    "hz": "Hz",
    "khz": "kHz",
    "sps": "Hz",
    "s/s": "Hz",
    "samples/s": "Hz",
}
"""Lower-cased rig spelling -> pint expression. Spellings not here go to pint as written."""

RAW_UNITS: Final = frozenset({"v", "mv", "volt", "volts", "raw", "counts", "count", "cnt", "adc", "bits", "lsb"})
"""Spellings of raw channels (volts, ADC counts): no physical unit until a scale says which."""

_BRACKETS = re.compile(r"^[\[(]\s*(.*?)\s*[\])]$")
_PINT_SAFE = re.compile(r"^[A-Za-z0-9_ /*.^()\-]+$")


class UnitError(ValueError):
    """A unit spelling that is unknown or of the wrong quantity; the message says which are expected."""


def normalise(text: str) -> str:
    """Unit text without brackets, degree signs or surrounding space ('[°C]' -> 'C')."""
    text = text.strip()
    match = _BRACKETS.match(text)
    if match:
        text = match.group(1)
    return text.replace("°", "").replace("º", "").strip()


def is_raw(text: str) -> bool:
    """Whether unit text names a raw channel (volts, counts) rather than a physical unit."""
    return normalise(text).lower() in RAW_UNITS


@functools.cache
def registry() -> pint.UnitRegistry[float]:
    """The one pint registry of the service (built on first use)."""
    import pint

    return pint.UnitRegistry(autoconvert_offset_to_baseunit=True)


@functools.cache
def _expression(text: str) -> str | None:
    """The pint expression of a spelling, or None when it is no unit pint knows."""
    key = normalise(text)
    if not key:
        return None
    alias = ALIASES.get(key.lower())
    if alias is not None:
        return alias
    if not _PINT_SAFE.match(key) or len(key) > 40:
        return None  # pint's parser evaluates expressions: only plain unit text is handed to it
    import pint

    try:
        registry().parse_units(key)
    except (pint.errors.PintError, AttributeError, TypeError, ValueError, SyntaxError, KeyError):
        return None
    return key


@functools.cache
def quantities_of(text: str) -> tuple[str, ...]:
    """The quantities a unit spelling can be ('in' a position, 'kg' a force: a load cell's weight)."""
    expression = _expression(text)
    if expression is None:
        return ()
    return tuple(q for q in QUANTITIES if _factor(expression, q) is not None)


def is_unit(text: str) -> bool:
    """Whether text is a unit spelling of some quantity, or a raw channel's."""
    return bool(text.strip()) and (is_raw(text) or bool(quantities_of(text)))


@functools.cache
def _factor(expression: str, quantity: str) -> tuple[float, float] | None:
    import pint

    ureg = registry()
    try:
        unit = ureg.Unit(expression)
        if quantity == "force" and unit.dimensionality == ureg.Unit("kg").dimensionality:
            unit = unit * ureg.Unit("standard_gravity")  # grams on a load cell: their weight
        if not ureg.Quantity(1.0, unit).check(_DIMENSIONS[quantity]):
            return None
        target = SI_UNITS[quantity]
        zero = float(ureg.Quantity(0.0, unit).to(target).magnitude)
        one = float(ureg.Quantity(1.0, unit).to(target).magnitude)
    except (pint.errors.PintError, AttributeError, TypeError, ValueError):
        return None
    return one - zero, zero


def to_si(text: str, quantity: str) -> tuple[float, float]:
    """``(factor, offset)`` with ``si = value * factor + offset`` for values in unit ``text``.

    >>> to_si("lbs", "force")
    (4.4482216152605005, 0.0)
    >>> to_si("[°C]", "temperature")
    (1.0, 273.15)
    >>> to_si("ips", "velocity")
    (0.0254, 0.0)
    """
    expression = _expression(text)
    factor = _factor(expression, quantity) if expression is not None else None
    if factor is None:
        raise UnitError(f"{text!r} is not a {quantity} unit: expected one such as {examples(quantity)}")
    return factor


def factor(text: str, quantity: str) -> float:
    """The SI factor of a unit without an offset (every quantity but temperature)."""
    scale, offset = to_si(text, quantity)
    if offset:
        raise UnitError(f"{text!r} has an offset to SI: use to_si")
    return scale


EXAMPLES: Final[dict[str, str]] = {
    "time": "s, ms",
    "position": "m, mm, cm, in",
    "velocity": "m/s, mm/s, cm/s, in/s (ips)",
    "force": "N, kN, lbf (lbs), kgf (kp), g, kg",
    "temperature": "degC (C), degF (F), K",
    "pressure": "Pa, kPa, bar, psi",
    "sample_rate": "Hz, kHz",
}


def examples(quantity: str) -> str:
    """Units of a quantity, for error messages."""
    return EXAMPLES[quantity]
