"""The quarter car of thesis section 2.1 (figure 2.1, eqs 2.1-2.2): one corner, two masses, two springs.

Coordinates and signs
---------------------
z_s, z_us, z_road are vertical displacements from static equilibrium, positive **up** [m]; external
forces on the masses are positive up [N]. Gravity is left out, as in the thesis (the static
equilibrium is the initial position).

Motion ratio convention (not in the thesis, which has the spring and damper at the wheel)
------------------------------------------------------------------------------------------
``motion_ratio`` MR = damper (and spring) travel per wheel travel [-]. Spring and damper both act
through it:

* damper velocity  v_d = MR (dz_us/dt - dz_s/dt)   (> 0 = compression: the wheel moves up towards the body)
* damper travel    x_d = MR (z_us - z_s)            (> 0 = compressed from static equilibrium)
* wheel rate       k_w = k MR^2
* suspension force on the sprung mass (up), equal and opposite on the unsprung mass:
  F_susp = MR F_damper(v_d) + k_w (z_us - z_s)

so a linear damper of coefficient c acts at the wheel as c MR^2. With MR = 1 and a linear damper the
equations are eqs 2.1-2.2 exactly:

    m_s  z_s''  = F_susp + F_s(t)                                                  (2.1)
    m_us z_us'' = -F_susp + K_t (z_road - z_us) + C_t (z_road' - z_us') + F_us(t)    (2.2)

The tyre term K_t (z_road - z_us) + C_t (z_road' - z_us') is the tyre load variation (> 0 = more load).
The tyre is linear and never leaves the road (as in the thesis); the metrics flag the time spent
below zero total load so that a user knows when that assumption fails.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from pydantic import Field, NonNegativeFloat, ValidationError, model_validator
from pydantic_core import InitErrorDetails, PydanticCustomError

from ._strict import Strict

STANDARD_GRAVITY_M_S2 = 9.80665
"""Standard gravity [m/s^2]; used only for the static tyre load of the lift-off flag."""
MAX_TYRE_TO_WHEEL_RATE = 1e5
"""Largest tyre stiffness over wheel rate K_t / (k MR^2) [-]: a race car has 3-20, the thesis's
stiff-tyre check 5,000; beyond, the wheel hop is 300 times the body mode or more."""
MAX_SPRUNG_TO_UNSPRUNG_MASS = 1_000.0
"""Largest m_s / m_us [-]: real corners have 3-15."""
MAX_UNSPRUNG_TO_SPRUNG_MASS = 10.0
"""Largest m_us / m_s [-]: a corner is heavier above its springs than below, except in a test rig."""


class QuarterCar(Strict):
    """One corner of the vehicle (thesis figure 2.1) with a motion ratio between wheel and damper.

    The bounds hold every real corner, from a bicycle's (the thesis car) to a heavy truck's, and
    keep the integrator's work bounded: beyond them the wheel-hop mode runs away from the body mode
    (``MAX_TYRE_TO_WHEEL_RATE``, ``MAX_SPRUNG_TO_UNSPRUNG_MASS``, ``MAX_UNSPRUNG_TO_SPRUNG_MASS``)
    and the numbers leave any physical range.
    """

    sprung_mass_kg: float = Field(
        ge=1.0, le=10_000.0, description="Sprung mass on this corner, m_s [kg]; 1 to 10,000 kg."
    )
    unsprung_mass_kg: float = Field(
        ge=0.1,
        le=2_000.0,
        description="Unsprung mass (wheel, tyre, upright, half the links), m_us [kg]; 0.1 to 2,000 kg.",
    )
    spring_stiffness_n_m: float = Field(
        ge=10.0,
        le=1e7,
        description="Suspension spring rate at the damper, k [N/m]; the wheel rate is k MR^2; 10 N/m to 1e7 N/m.",
    )
    tyre_stiffness_n_m: float = Field(
        ge=1e3,
        le=1e9,
        description="Tyre vertical stiffness, K_t [N/m]; 1e3 to 1e9 N/m (a very stiff tyre "
        "approximates a single-mass system).",
    )
    tyre_damping_n_s_m: NonNegativeFloat = Field(
        0.0, le=1e5, description="Tyre damping, C_t [N s/m]; the thesis neglects it (0); at most 1e5 N s/m."
    )
    motion_ratio: float = Field(
        1.0,
        ge=0.1,
        le=5.0,
        description="Damper (and spring) travel per wheel travel, MR [-]; 1 = spring and damper at the wheel; "
        "0.1 to 5.",
    )

    @model_validator(mode="after")
    def _ratios(self) -> QuarterCar:
        ratios = (
            (
                "tyre_stiffness_n_m",
                self.tyre_stiffness_n_m / self.wheel_rate_n_m,
                MAX_TYRE_TO_WHEEL_RATE,
                "tyre stiffness / wheel rate (k MR^2)",
            ),
            (
                "unsprung_mass_kg",
                self.sprung_mass_kg / self.unsprung_mass_kg,
                MAX_SPRUNG_TO_UNSPRUNG_MASS,
                "sprung / unsprung mass",
            ),
            (
                "unsprung_mass_kg",
                self.unsprung_mass_kg / self.sprung_mass_kg,
                MAX_UNSPRUNG_TO_SPRUNG_MASS,
                "unsprung / sprung mass",
            ),
        )
        for field, ratio, bound, name in ratios:
            if ratio > bound:
                raise _field_error(
                    field,
                    f"{name} is {ratio:.4g}; at most {bound:g} (the system is stiffer than "
                    f"the integrator is bounded for)",
                    getattr(self, field),
                )
        return self

    @property
    def wheel_rate_n_m(self) -> float:
        """Spring rate at the wheel, k_w = k MR^2 [N/m]."""
        return self.spring_stiffness_n_m * self.motion_ratio**2

    @property
    def ride_rate_n_m(self) -> float:
        """Wheel rate and tyre in series, k_w K_t / (k_w + K_t) [N/m]."""
        kw, kt = self.wheel_rate_n_m, self.tyre_stiffness_n_m
        return kw * kt / (kw + kt)

    @property
    def static_tyre_load_n(self) -> float:
        """Static load of the tyre on the road, (m_s + m_us) g [N]."""
        return (self.sprung_mass_kg + self.unsprung_mass_kg) * STANDARD_GRAVITY_M_S2

    def mass_matrix_kg(self) -> npt.NDArray[np.float64]:
        """M of M q'' + C q' + K q = f, q = (z_s, z_us) [kg]."""
        return np.diag([self.sprung_mass_kg, self.unsprung_mass_kg])

    def stiffness_matrix_n_m(self) -> npt.NDArray[np.float64]:
        """K of M q'' + C q' + K q = f, q = (z_s, z_us) [N/m]."""
        kw, kt = self.wheel_rate_n_m, self.tyre_stiffness_n_m
        return np.array([[kw, -kw], [-kw, kw + kt]])

    def damping_matrix_n_s_m(self, damper_coefficient_n_s_m: float) -> npt.NDArray[np.float64]:
        """C of M q'' + C q' + K q = f for a linear damper of ``damper_coefficient_n_s_m`` at the damper [N s/m]."""
        cw, ct = damper_coefficient_n_s_m * self.motion_ratio**2, self.tyre_damping_n_s_m
        return np.array([[cw, -cw], [-cw, cw + ct]])

    def static_response_m(self, sprung_force_n: float, unsprung_force_n: float, road_m: float) -> tuple[float, float]:
        """Static equilibrium (z_s, z_us) [m] under constant forces [N] and road height [m].

        A damper force is zero at zero velocity, so this is also the final value of any step input.
        For a sprung force F alone: z_s = F/k_w + F/K_t, z_us = F/K_t.
        """
        kt = self.tyre_stiffness_n_m
        z_us = road_m + (sprung_force_n + unsprung_force_n) / kt
        return z_us + sprung_force_n / self.wheel_rate_n_m, z_us


def _field_error(field: str, message: str, value: float) -> ValidationError:
    """A validation error at ``field`` itself (a model validator's own would sit at the model)."""
    return ValidationError.from_exception_data(
        "QuarterCar",
        [InitErrorDetails(type=PydanticCustomError("stiffness_ratio", message), loc=(field,), input=value)],
    )


@dataclass(frozen=True, eq=False)
class LinearStateSpace:
    """x' = A x + B u of the quarter car with a linear damper.

    State x = (z_s [m], z_us [m], z_s' [m/s], z_us' [m/s]); input u = (F_s [N], F_us [N], z_road [m],
    z_road' [m/s]).
    """

    a: npt.NDArray[np.float64]
    b: npt.NDArray[np.float64]


def linear_state_space(car: QuarterCar, damper_coefficient_n_s_m: float) -> LinearStateSpace:
    """State-space form of eqs 2.1-2.2 with a linear damper of ``damper_coefficient_n_s_m`` [N s/m] at the damper."""
    m_inv = np.diag(1.0 / np.diag(car.mass_matrix_kg()))
    k, c = car.stiffness_matrix_n_m(), car.damping_matrix_n_s_m(damper_coefficient_n_s_m)
    a = np.zeros((4, 4))
    a[0:2, 2:4] = np.eye(2)
    a[2:4, 0:2] = -m_inv @ k
    a[2:4, 2:4] = -m_inv @ c
    b = np.zeros((4, 4))
    b[2, 0] = 1.0 / car.sprung_mass_kg
    b[3, 1] = 1.0 / car.unsprung_mass_kg
    b[3, 2] = car.tyre_stiffness_n_m / car.unsprung_mass_kg
    b[3, 3] = car.tyre_damping_n_s_m / car.unsprung_mass_kg
    return LinearStateSpace(a=a, b=b)


def thesis_quarter_car() -> QuarterCar:
    """The system of thesis sections 2.1 and 6.5: m_s 60 kg, m_us 12 kg, k 20,000 N/m, K_t 120,000 N/m, C_t 0."""
    return QuarterCar(
        sprung_mass_kg=60.0, unsprung_mass_kg=12.0, spring_stiffness_n_m=20_000.0, tyre_stiffness_n_m=120_000.0
    )
