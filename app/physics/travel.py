"""The one bound every motion has: it stays within half the damper's stroke (no solver needed, so
the setup-sheet reader checks it without loading the compiled kernel)."""

from __future__ import annotations

import numpy as np

from .errors import DamperInputError
from .motion import MotionArrays
from .parameters import DamperParameters


def check_travel(damper: DamperParameters, motion: MotionArrays) -> None:
    """The displacement must stay within half the stroke (raises :class:`DamperInputError`)."""
    check_reach(damper, float(np.max(np.abs(motion.x_m))))


def check_reach(damper: DamperParameters, reach_m: float) -> None:
    """`check_travel` for a motion known by its largest displacement from mid-stroke, reach_m [m]."""
    if reach_m > damper.stroke_m / 2 + 1e-12:
        raise DamperInputError(
            "motion.amplitude_m", reach_m, f"displacement must stay within half the stroke ({damper.stroke_m / 2:g} m)"
        )
