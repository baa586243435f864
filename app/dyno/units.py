"""Units of dyno file columns and their conversion to SI, on the service's one unit registry.

Factors come from :mod:`app.core.units` (pint, with an alias table for what rigs write: ``lbs``,
``kp``, ``ips``, ``C`` ...); this module only says which spellings a column may carry and gives
them a canonical name for the report. A column is converted with one multiply and one add over
its whole array, never cell by cell.

Canonical units per quantity (other spellings of the same unit are reported by these names;
the other spellings rigs write, and quotients of units pint knows, are accepted and reported as
written, e.g. ``g``, ``cm/s``):

=============  =====================================================  ========================
quantity       canonical units (and accepted spellings)               SI
=============  =====================================================  ========================
time           s (sec, secs, second(s)), ms (msec, millisecond(s))    s
position       m, mm, cm, in (inch, inches)                           m
force          N (newton), kN, lbf (lb, lbs), kgf (kg, kp); g         N
velocity       m/s (mps), mm/s, in/s (ips); cm/s                      m/s
temperature    degC (C, °C, deg C, celsius), degF (F, °F), K          K
pressure       Pa, kPa, bar, psi                                      Pa
sample_rate    Hz, kHz                                                Hz
=============  =====================================================  ========================

A mass unit on a force column (``g``, ``kg``, ``lb``) is the load cell's weight under standard
gravity. Raw channels (V, mV, volt(s), raw, counts, cnt, adc, bits) are recognised too, so that
the parser refuses them unless ``ParseHints.scale`` says how to convert them.

When a column carries no unit and the user gave none (``ParseHints``), :func:`guess_unit` picks one
from the values and the caller records it with source ``"guessed"``:

- time: ``s``, unless the median sample step is >= 0.5 (nobody logs a damper at < 2 Hz), then ``ms``;
- position: ``mm`` if max |x| > 1, else ``m``;
- force: ``N``;
- velocity: ``mm/s`` if max |v| > 10, else ``m/s``;
- temperature: ``degC``, unless every value is above 200 (then ``K``);
- pressure: ``Pa``; sample rate: ``Hz``.
"""

from __future__ import annotations

import re

import numpy as np
import numpy.typing as npt

from app.core import units as core

SI_UNITS = core.SI_UNITS
"""The SI unit of each quantity (s, m, m/s, N, K, Pa, Hz)."""
QUANTITIES = ("time", "position", "force", "velocity", "temperature", "pressure", "sample_rate")

CANONICAL: dict[str, tuple[str, ...]] = {
    "time": ("s", "ms"),
    "position": ("m", "mm", "cm", "in"),
    "force": ("N", "kN", "lbf", "kgf"),
    "velocity": ("m/s", "mm/s", "in/s"),
    "temperature": ("degC", "degF", "K"),
    "pressure": ("Pa", "kPa", "bar", "psi"),
    "sample_rate": ("Hz", "kHz"),
}
"""The names units are reported by (the first of each is the guess when nothing else is known)."""

# Spellings taken as a unit on their own (a units row, a trailing '_unit'): short words that pint
# would also read as units (t = tonne, h = hour, a = year) are names in a dyno table.
_PLAIN = frozenset(
    {"s", "ms", "m", "mm", "cm", "in", "n", "kn", "g", "kg", "lb", "lbf", "kgf", "pa", "kpa", "bar", "mbar", "psi"}
    | {"m/s", "mm/s", "cm/s", "in/s", "hz", "khz", "second", "seconds", "millisecond", "milliseconds"}
    | set(core.ALIASES)
)


def normalise(text: str) -> str:
    """Lower-case unit text without brackets, degree signs or surrounding space ('[°C]' -> 'c')."""
    return core.normalise(text).lower()


def is_raw(text: str) -> bool:
    """Whether unit text names a raw channel (volts, counts) rather than a physical unit."""
    return core.is_raw(text)


def _plain(text: str) -> bool:
    key = normalise(text)
    return key in _PLAIN or bool(re.search(r"[/*^]", key))


def quantities_of(text: str) -> list[str]:
    """The quantities a unit spelling can belong to ('f' is only a temperature; 'in' only a length)."""
    if not _plain(text):
        return []
    return list(core.quantities_of(text))


def is_unit(text: str) -> bool:
    """Whether text is any recognised unit spelling (physical or raw)."""
    return bool(text.strip()) and (is_raw(text) or bool(quantities_of(text)))


def canonical(quantity: str, text: str) -> str | None:
    """The name of the unit ``text`` spells for ``quantity`` (a canonical one when it is the same
    unit, else the spelling as written), or None if it is no unit of that quantity. Only the
    spellings rigs write are taken (pint knows furlongs too: on a damper dyno that is a typo)."""
    if not _plain(text):
        return None
    try:
        wanted = core.to_si(text, quantity)
    except core.UnitError:
        return None
    for name in CANONICAL[quantity]:
        if core.to_si(name, quantity) == wanted:
            return name
    return core.normalise(text)


def expected(quantity: str) -> str:
    """Units of a quantity, for error messages ('m, mm, cm, in')."""
    return core.examples(quantity)


def si_factor(quantity: str, unit: str) -> tuple[float, float]:
    """``(factor, offset)`` of ``si = value * factor + offset`` for a unit of a quantity."""
    return core.to_si(unit, quantity)


def to_si(values: npt.NDArray[np.float64], quantity: str, unit: str) -> npt.NDArray[np.float64]:
    """Values in ``unit`` converted to SI (s, m, N, m/s, K, Pa, Hz): one factor for the whole array."""
    factor, offset = core.to_si(unit, quantity)
    out = values * factor if factor != 1.0 else values.astype(np.float64, copy=True)
    if offset:
        out += offset
    return out


def guess_unit(quantity: str, values: npt.NDArray[np.float64]) -> str:
    """The documented default unit for a column without one (see the module docstring)."""
    if values.size == 0:
        return CANONICAL[quantity][0]
    peak = float(np.max(np.abs(values)))
    if quantity == "time":
        step = float(np.median(np.diff(values))) if values.size > 1 else 0.0
        return "ms" if step >= 0.5 else "s"
    if quantity == "position":
        return "mm" if peak > 1.0 else "m"
    if quantity == "velocity":
        return "mm/s" if peak > 10.0 else "m/s"
    if quantity == "temperature":
        return "K" if float(np.min(values)) > 200.0 else "degC"
    return CANONICAL[quantity][0]
