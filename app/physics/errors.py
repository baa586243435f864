"""Errors raised by the physics core.

    PhysicsError
    ├── DamperInputError     non-physical or unknown input: names the field, the value and the constraint
    └── ConvergenceError     a time step whose solve did not converge: names time, step, residual, tolerance

Both carry structured attributes so that the CLI and the service can report them without parsing text.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable


class PhysicsError(Exception):
    """Base of every error the physics core raises on purpose."""


class DamperInputError(PhysicsError, ValueError):
    """Input that the model cannot accept.

    Attributes
    ----------
    field : str
        Dotted path of the offending input (``valves.compression.orifice_diameter_m``).
    value : object
        The value that was given.
    constraint : str
        What was expected, in words (``must be > 0``).
    """

    def __init__(self, field: str, value: object, constraint: str) -> None:
        self.field = field
        self.value = value
        self.constraint = constraint
        super().__init__(f"{field}: {constraint} (got {value!r})")


class ConvergenceError(PhysicsError, ArithmeticError):
    """A time step whose nonlinear solve did not converge.

    Attributes
    ----------
    configuration : int
        Index of the configuration in the batch (0 for a single solve).
    step : int
        Time step index.
    time_s : float
        Time of that step [s].
    residual_m3_s : float
        Volume-balance residual when the iterations stopped [m^3/s].
    tolerance_m3_s : float
        Residual the step had to reach [m^3/s].
    iterations : int
        Newton iterations spent on the step.
    reason : str
        Why the step has no solution, when the solver knows ("" when the iterations ran out).
    """

    def __init__(
        self,
        *,
        configuration: int,
        step: int,
        time_s: float,
        residual_m3_s: float,
        tolerance_m3_s: float,
        iterations: int,
        reason: str = "",
    ) -> None:
        self.configuration = configuration
        self.step = step
        self.time_s = time_s
        self.residual_m3_s = residual_m3_s
        self.tolerance_m3_s = tolerance_m3_s
        self.iterations = iterations
        self.reason = reason
        super().__init__(
            f"solve did not converge at step {step} (t = {time_s:.6g} s, configuration {configuration}): "
            f"volume-balance residual {residual_m3_s:.3e} m^3/s > tolerance {tolerance_m3_s:.3e} m^3/s "
            f"after {iterations} iterations" + (f": {reason}" if reason else "")
        )

    def shifted(self, offset: int) -> ConvergenceError:
        """The same failure with its configuration counted ``offset`` further (a batch solved in
        chunks names the index in the whole batch, not in its chunk)."""
        return ConvergenceError(
            configuration=self.configuration + offset,
            step=self.step,
            time_s=self.time_s,
            residual_m3_s=self.residual_m3_s,
            tolerance_m3_s=self.tolerance_m3_s,
            iterations=self.iterations,
            reason=self.reason,
        )


def unknown_name_error(field: str, value: str, known: Iterable[str]) -> DamperInputError:
    """An error for an unknown name that suggests the closest known one (PyBaMM style)."""
    known = sorted(known)
    close = difflib.get_close_matches(value, known, n=1)
    hint = f"; did you mean {close[0]!r}?" if close else ""
    return DamperInputError(field, value, f"must be one of {', '.join(known)}{hint}")
