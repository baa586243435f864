"""Errors raised by the quarter-car model.

PhysicsError                     (app.physics.errors)
├── DamperInputError             bad input: names the field, the value and the constraint (reused)
└── VehicleIntegrationError      the ODE integrator gave up: names the time, the segment and the tolerances
"""

from __future__ import annotations

from app.physics.errors import PhysicsError


class VehicleIntegrationError(PhysicsError, ArithmeticError):
    """``scipy.integrate.solve_ivp`` stopped before the end of a segment.

    Attributes
    ----------
    time_s : float
        Time the integrator reached [s].
    segment : int
        Index of the integration segment (segments split the run at input discontinuities).
    steps : int
        Accepted integrator steps in that segment.
    method : str
        solve_ivp method.
    rtol : float
        Relative tolerance [-].
    atol : float
        Absolute tolerance [m and m/s].
    reason : str
        solve_ivp's own message.
    """

    def __init__(
        self, *, time_s: float, segment: int, steps: int, method: str, rtol: float, atol: float, reason: str
    ) -> None:
        self.time_s = time_s
        self.segment = segment
        self.steps = steps
        self.method = method
        self.rtol = rtol
        self.atol = atol
        self.reason = reason
        super().__init__(
            f"{method} stopped at t = {time_s:.6g} s (segment {segment}, {steps} steps) "
            f"with rtol {rtol:.1e}, atol {atol:.1e}: {reason}"
        )
