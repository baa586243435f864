"""Damper physics core: parameters, motions, the compiled time-stepping solver and derived results.

No web, SQL or queue imports here; the service, the dyno correlation and the setup sheets call it.
"""

from .errors import ConvergenceError, DamperInputError, PhysicsError
from .motion import DisplacementHistory, MotionArrays, PeakVelocitySeries, SineMotion
from .parameters import AdjusterSettings, DamperParameters, Effects, SolverOptions, parse_damper, parse_settings
from .presets import load_preset, preset_data, preset_names
from .solver import simulate, solve_rows

__all__ = [
    "AdjusterSettings",
    "ConvergenceError",
    "DamperInputError",
    "DamperParameters",
    "DisplacementHistory",
    "Effects",
    "MotionArrays",
    "PeakVelocitySeries",
    "PhysicsError",
    "SineMotion",
    "SolverOptions",
    "load_preset",
    "parse_damper",
    "parse_settings",
    "preset_data",
    "preset_names",
    "simulate",
    "solve_rows",
]
