"""Damper physics core: parameters, motions, the compiled time-stepping solver and derived results.

No web, SQL or queue imports here; the service, the dyno correlation and the setup sheets call it.

The names below load their module on first use (PEP 562): a dyno reader process needs the
parameters, the motions and the table helpers, not the compiled solver, and importing the solver
brings numba and LLVM, about 110 MB of resident memory per process (bench/dyno.py).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .errors import ConvergenceError, DamperInputError, PhysicsError
    from .motion import DisplacementHistory, MotionArrays, PeakVelocitySeries, SineMotion
    from .parameters import AdjusterSettings, DamperParameters, Effects, SolverOptions, parse_damper, parse_settings
    from .presets import load_preset, preset_data, preset_names
    from .solver import simulate, solve_rows

_MODULE_OF = {
    **dict.fromkeys(("ConvergenceError", "DamperInputError", "PhysicsError"), ".errors"),
    **dict.fromkeys(("DisplacementHistory", "MotionArrays", "PeakVelocitySeries", "SineMotion"), ".motion"),
    **dict.fromkeys(
        ("AdjusterSettings", "DamperParameters", "Effects", "SolverOptions", "parse_damper", "parse_settings"),
        ".parameters",
    ),
    **dict.fromkeys(("load_preset", "preset_data", "preset_names"), ".presets"),
    **dict.fromkeys(("simulate", "solve_rows"), ".solver"),
}


def __getattr__(name: str) -> Any:
    module = _MODULE_OF.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(module, __name__), name)
    globals()[name] = value  # the next lookup is an ordinary module attribute
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_MODULE_OF})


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
