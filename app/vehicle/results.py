"""Typed results of a quarter-car run: time series, metrics and integrator statistics (units in names)."""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
import numpy.typing as npt


@dataclass(frozen=True, eq=False)
class QuarterCarSeries:
    """Time series on a uniform grid; displacements from static equilibrium, positive up.

    Damper quantities are at the damper (through the motion ratio MR, see ``quarter_car``):
    damper_velocity_m_s = MR (z_us' - z_s'), > 0 = compression (the wheel moves up towards the body);
    damper_force_n > 0 in compression. tyre_load_variation_n = K_t (z_road - z_us) + C_t (z_road' - z_us'),
    > 0 = more load on the tyre than static.
    """

    t_s: npt.NDArray[np.float64]
    z_sprung_m: npt.NDArray[np.float64]
    z_unsprung_m: npt.NDArray[np.float64]
    v_sprung_m_s: npt.NDArray[np.float64]
    v_unsprung_m_s: npt.NDArray[np.float64]
    a_sprung_m_s2: npt.NDArray[np.float64]
    a_unsprung_m_s2: npt.NDArray[np.float64]
    z_road_m: npt.NDArray[np.float64]
    v_road_m_s: npt.NDArray[np.float64]
    damper_travel_m: npt.NDArray[np.float64]
    """MR (z_us - z_s) [m], > 0 = compressed from static equilibrium."""
    damper_velocity_m_s: npt.NDArray[np.float64]
    damper_force_n: npt.NDArray[np.float64]
    suspension_force_n: npt.NDArray[np.float64]
    """Spring and damper force on the sprung mass at the wheel, MR F_damper + k MR^2 (z_us - z_s), up [N]."""
    tyre_load_variation_n: npt.NDArray[np.float64]
    sprung_force_n: npt.NDArray[np.float64]
    """External force on the sprung mass, up [N]."""
    unsprung_force_n: npt.NDArray[np.float64]
    """External force on the unsprung mass, up [N]."""

    def columns(self) -> dict[str, npt.NDArray[np.float64]]:
        """Every series by name, in declaration order (for CSV or JSON)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


@dataclass(frozen=True)
class ResponseMetrics:
    """Figures of merit of one run (thesis section 2.1 discusses each)."""

    body_frequency_hz: float
    """Undamped natural frequency of the body mode, 2-DOF eigenproblem [Hz]."""
    wheel_hop_frequency_hz: float
    """Undamped natural frequency of the wheel-hop mode [Hz]."""
    damping_ratio: float
    """Sprung-mass damping ratio, eqs 2.3-2.5, mean low-speed coefficient of both directions [-]."""
    damping_ratio_compression: float
    damping_ratio_rebound: float
    final_z_sprung_m: float | None
    """Static final value of the sprung displacement of a step input [m]; None for other inputs."""
    overshoot_percent: float | None
    """Peak excursion of z_s beyond the final value, per cent of the step in z_s; None if not a step."""
    settling_time_s: float | None
    """Time from the step until z_s stays within the band (5 %) of the step around the final value [s];
    None if not a step or not settled within the run."""
    rms_sprung_acceleration_m_s2: float
    rms_tyre_load_variation_n: float
    peak_tyre_load_variation_n: float
    """max |tyre load variation| [N]."""
    peak_damper_velocity_m_s: float
    """max |damper velocity| [m/s]."""
    fraction_above_knee: float | None
    """Share of the time the damper speed is above the knee of its direction [-]; counts only directions
    with a knee velocity; None if the damper has none."""
    fraction_above_knee_compression: float | None
    fraction_above_knee_rebound: float | None
    tyre_lift_fraction: float
    """Share of the time the total tyre load (m_s + m_us) g + variation is below zero [-]: the linear
    tyre of eqs 2.1-2.2 keeps pulling on the road there, so the run is out of the model's range."""
    metrics_start_s: float
    """RMS, peak and fraction figures are taken over t >= this [s]."""


@dataclass(frozen=True)
class IntegrationStats:
    """What the integrator did (summed over the segments between input discontinuities)."""

    method: str
    rtol: float
    atol: float
    """Absolute tolerance on every state [m and m/s]."""
    max_step_s: float
    segments: int
    steps: int
    rhs_evaluations: int
    jacobian_evaluations: int


@dataclass(frozen=True, eq=False)
class QuarterCarResult:
    """One quarter-car run: the series, their metrics and the integrator's statistics."""

    series: QuarterCarSeries
    metrics: ResponseMetrics
    integration: IntegrationStats
