"""Natural frequencies and damping ratios of the quarter car.

* Undamped natural frequencies of both modes from the 2-DOF eigenproblem K phi = omega^2 M phi
  (body / heave mode and wheel-hop mode) [Hz].
* The sprung-mass damping ratio as the thesis defines it (eqs 2.3-2.5): zeta = c / c_crit,
  c_crit = 2 sqrt(K m) with m = m_s and K the suspension rate. With a motion ratio both act at the
  wheel: K = k MR^2, c = c_damper MR^2. For a characteristic damper c is the low-speed slope (first
  table segment) of each direction; ``damping_ratio`` uses the mean of the two.
  Thesis check: 660, 1530, 2630 N s/m on 60 kg and 20,000 N/m give 0.301, 0.698, 1.200.
  This is the single-mass definition of the thesis: the tyre (in series) is not part of it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from .dampers import CharacteristicDamper, LinearDamper
from .quarter_car import QuarterCar


@dataclass(frozen=True)
class NaturalFrequencies:
    """Undamped natural frequencies of the 2-DOF quarter car [Hz]."""

    body_hz: float
    wheel_hop_hz: float


@dataclass(frozen=True)
class DampingRatios:
    """Sprung-mass damping ratio, eqs 2.3-2.5 [-], per direction and with the mean low-speed coefficient."""

    damping_ratio: float
    compression: float
    rebound: float
    critical_coefficient_n_s_m: float
    """c_crit at the wheel, 2 sqrt(k MR^2 m_s) [N s/m] (eq 2.5)."""


def natural_frequencies(car: QuarterCar) -> NaturalFrequencies:
    """Undamped natural frequencies of body and wheel-hop modes from K phi = omega^2 M phi [Hz]."""
    omega2 = scipy.linalg.eigh(car.stiffness_matrix_n_m(), car.mass_matrix_kg(), eigvals_only=True)
    body, hop = np.sqrt(np.sort(omega2)) / (2.0 * math.pi)
    return NaturalFrequencies(body_hz=float(body), wheel_hop_hz=float(hop))


def critical_damping_n_s_m(car: QuarterCar) -> float:
    """c_crit = 2 sqrt(K m) of the sprung mass on the wheel rate (eq 2.5) [N s/m at the wheel]."""
    return 2.0 * math.sqrt(car.wheel_rate_n_m * car.sprung_mass_kg)


def sprung_damping_ratio(car: QuarterCar, damper: LinearDamper | CharacteristicDamper) -> DampingRatios:
    """zeta = c MR^2 / c_crit (eqs 2.3-2.5) with the damper's low-speed coefficient(s)."""
    c_crit = critical_damping_n_s_m(car)
    mr2 = car.motion_ratio**2
    comp, reb = damper.low_speed_coefficients_n_s_m()
    return DampingRatios(
        damping_ratio=0.5 * (comp + reb) * mr2 / c_crit,
        compression=comp * mr2 / c_crit,
        rebound=reb * mr2 / c_crit,
        critical_coefficient_n_s_m=c_crit,
    )
