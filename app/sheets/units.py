"""Units a setup sheet may use for its velocities and forces, and their factors to SI.

The sheets are the only edge where these conversions happen; everything behind them is SI.
"""

from __future__ import annotations

from app.core.units import INCH_M, KGF_N, LBF_N

VELOCITY_UNITS: dict[str, float] = {"m/s": 1.0, "mm/s": 1e-3, "in/s": INCH_M}
"""Velocity unit -> metres per second in one unit [m/s]."""
FORCE_UNITS: dict[str, float] = {"N": 1.0, "lbf": LBF_N, "kgf": KGF_N}
"""Force unit -> newtons in one unit [N]."""


def canonical_unit(text: str, units: dict[str, float]) -> str | None:
    """The canonical spelling of ``text`` among ``units`` (case-insensitive), or None."""
    wanted = text.strip().lower()
    return next((unit for unit in units if unit.lower() == wanted), None)
