"""Units a setup sheet may use for its velocities and forces, and their factors to SI.

The sheets are the only edge where these conversions happen; everything behind them is SI. The
factors come from the service's one unit registry (:mod:`app.core.units`, pint), asked once per
unit when the module is imported; the sheets keep only which spellings they accept.
"""

from __future__ import annotations

from app.core.units import factor

VELOCITY_UNITS: dict[str, float] = {unit: factor(unit, "velocity") for unit in ("m/s", "mm/s", "in/s")}
"""Velocity unit -> metres per second in one unit [m/s]."""
FORCE_UNITS: dict[str, float] = {unit: factor(unit, "force") for unit in ("N", "lbf", "kgf")}
"""Force unit -> newtons in one unit [N]."""


def canonical_unit(text: str, units: dict[str, float]) -> str | None:
    """The canonical spelling of ``text`` among ``units`` (case-insensitive), or None."""
    wanted = text.strip().lower()
    return next((unit for unit in units if unit.lower() == wanted), None)
