"""Units of dyno file columns and their conversion to SI (the only place in app/dyno that knows a factor).

Recognised units per quantity (spellings are matched case-insensitively; brackets and a degree sign
are stripped first):

=============  =====================================================  ========================
quantity       canonical units (and accepted spellings)               SI
=============  =====================================================  ========================
time           s (sec, secs, second(s)), ms (msec, millisecond(s))    s
position       m, mm, cm, in (inch, inches)                           m
force          N (newton), kN, lbf (lb, lbs), kgf (kg, kp)            N
velocity       m/s (mps), mm/s, in/s (ips)                            m/s
temperature    degC (C, °C, deg C, celsius), degF (F, °F), K          K
=============  =====================================================  ========================

Raw channels (V, mV, volt(s), raw, counts, cnt, adc, bits) are recognised too, so that the parser
can refuse them rather than read volts as millimetres.

When a column carries no unit and the user gave none (``ParseHints``), :func:`guess_unit` picks one
from the values and the caller records it with source ``"guessed"``:

- time: ``s``, unless the median sample step is >= 0.5 (nobody logs a damper at < 2 Hz), then ``ms``;
- position: ``mm`` if max |x| > 1, else ``m``;
- force: ``N``;
- velocity: ``mm/s`` if max |v| > 10, else ``m/s``;
- temperature: ``degC``, unless every value is above 200 (then ``K``).
"""

from __future__ import annotations

import re

import numpy as np
import numpy.typing as npt

from app.core.units import INCH_M, KGF_N, LBF_N

QUANTITIES = ("time", "position", "force", "velocity", "temperature")

# canonical unit -> factor to SI, per quantity (temperature is affine, handled in to_si)
FACTORS: dict[str, dict[str, float]] = {
    "time": {"s": 1.0, "ms": 1e-3},
    "position": {"m": 1.0, "mm": 1e-3, "cm": 1e-2, "in": INCH_M},
    "force": {"N": 1.0, "kN": 1e3, "lbf": LBF_N, "kgf": KGF_N},
    "velocity": {"m/s": 1.0, "mm/s": 1e-3, "in/s": INCH_M},
    "temperature": {"degC": 1.0, "degF": 5.0 / 9.0, "K": 1.0},
}

_SPELLINGS: dict[str, dict[str, str]] = {
    "time": {
        "s": "s",
        "sec": "s",
        "secs": "s",
        "second": "s",
        "seconds": "s",
        "ms": "ms",
        "msec": "ms",
        "millisecond": "ms",
        "milliseconds": "ms",
    },
    "position": {
        "m": "m",
        "meter": "m",
        "metre": "m",
        "mm": "mm",
        "cm": "cm",
        "in": "in",
        "inch": "in",
        "inches": "in",
    },
    "force": {
        "n": "N",
        "newton": "N",
        "kn": "kN",
        "lbf": "lbf",
        "lb": "lbf",
        "lbs": "lbf",
        "kgf": "kgf",
        "kg": "kgf",
        "kp": "kgf",
    },
    "velocity": {
        "m/s": "m/s",
        "mps": "m/s",
        "m/sec": "m/s",
        "mm/s": "mm/s",
        "mm/sec": "mm/s",
        "in/s": "in/s",
        "in/sec": "in/s",
        "ips": "in/s",
    },
    "temperature": {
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
    },
}
RAW_UNITS = frozenset({"v", "mv", "volt", "volts", "raw", "counts", "cnt", "adc", "bits"})

_BRACKETS = re.compile(r"^[\[(]\s*(.*?)\s*[\])]$")


def normalise(text: str) -> str:
    """Lower-case unit text without brackets, degree signs or surrounding space ('[°C]' -> 'c')."""
    text = text.strip()
    match = _BRACKETS.match(text)
    if match:
        text = match.group(1)
    return text.replace("°", "").replace("º", "").strip().lower()


def is_raw(text: str) -> bool:
    """Whether unit text names a raw channel (volts, counts) rather than a physical unit."""
    return normalise(text) in RAW_UNITS


def quantities_of(text: str) -> list[str]:
    """The quantities a unit spelling can belong to ('f' is only a temperature; 'in' only a length)."""
    key = normalise(text)
    return [q for q, spellings in _SPELLINGS.items() if key in spellings]


def is_unit(text: str) -> bool:
    """Whether text is any recognised unit spelling (physical or raw)."""
    return bool(text.strip()) and (is_raw(text) or bool(quantities_of(text)))


def canonical(quantity: str, text: str) -> str | None:
    """The canonical unit of ``quantity`` that ``text`` spells, or None if it is not one of them."""
    return _SPELLINGS[quantity].get(normalise(text))


def expected(quantity: str) -> str:
    """The canonical units of a quantity, for error messages ('m, mm, cm, in')."""
    return ", ".join(FACTORS[quantity])


def to_si(values: npt.NDArray[np.float64], quantity: str, unit: str) -> npt.NDArray[np.float64]:
    """Values in ``unit`` converted to SI (s, m, N, m/s, K)."""
    if quantity == "temperature":
        if unit == "degC":
            return values + 273.15
        if unit == "degF":
            return (values - 32.0) * (5.0 / 9.0) + 273.15
        return values.astype(float, copy=True)
    factor = FACTORS[quantity][unit]
    return values * factor if factor != 1.0 else values.astype(float, copy=True)


def guess_unit(quantity: str, values: npt.NDArray[np.float64]) -> str:
    """The documented default unit for a column without one (see the module docstring)."""
    if values.size == 0:
        return next(iter(FACTORS[quantity]))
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
    return "N"
