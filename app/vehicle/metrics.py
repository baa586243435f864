"""Metrics of a quarter-car run: frequencies, damping ratio, step-response figures, RMS and peaks.

Step figures follow the second-order system terms of thesis section 2.1 (figure 2.3):

* final value: the static equilibrium under the step's final forces and road height
  (``QuarterCar.static_response_m``); exact, since the damper force is zero at rest.
* overshoot [%] = max over t >= t_step of (z_s - z_final) s / |z_final - z_s(t_step)| * 100, s the sign
  of the step, floored at 0.
* settling time [s]: from the step until |z_s - z_final| stays within ``band`` (5 %) of
  |z_final - z_s(t_step)|; the crossing is interpolated linearly between samples. None if z_s is still
  outside the band at the last sample.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from .dampers import CharacteristicDamper, LinearDamper
from .excitations import StepTarget
from .modes import natural_frequencies, sprung_damping_ratio
from .quarter_car import QuarterCar
from .results import QuarterCarSeries, ResponseMetrics


def step_response_figures(
    t_s: npt.NDArray[np.float64], z_m: npt.NDArray[np.float64], final_m: float, at_s: float = 0.0, band: float = 0.05
) -> tuple[float | None, float | None]:
    """(overshoot [%], settling time from ``at_s`` [s]) of the response z(t) [m] to a step at ``at_s`` [s].

    Both are None when the step does not move z (final equals the value at the step).
    """
    after = t_s >= at_s
    t, z = t_s[after], z_m[after]
    if t.size < 2:
        return None, None
    initial = float(z[0])
    size = final_m - initial
    if abs(size) <= 1e-15 * max(abs(final_m), abs(initial), 1e-300):
        return None, None
    direction = np.sign(size)
    overshoot = max(0.0, float(np.max((z - final_m) * direction)) / abs(size) * 100.0)
    error = np.abs(z - final_m)
    limit = band * abs(size)
    outside = np.flatnonzero(error > limit)
    if outside.size == 0:
        return overshoot, 0.0
    i = int(outside[-1])
    if i == t.size - 1:
        return overshoot, None
    fraction = (error[i] - limit) / (error[i] - error[i + 1])
    return overshoot, float(t[i] + fraction * (t[i + 1] - t[i]) - at_s)


def response_metrics(
    car: QuarterCar,
    damper: LinearDamper | CharacteristicDamper,
    series: QuarterCarSeries,
    step: StepTarget | None = None,
    *,
    start_s: float = 0.0,
    settling_band: float = 0.05,
) -> ResponseMetrics:
    """All metrics of one run; ``step`` (from the input's signals) enables overshoot and settling time."""
    frequencies = natural_frequencies(car)
    ratios = sprung_damping_ratio(car, damper)
    final = overshoot = settling = None
    if step is not None:
        final, _ = car.static_response_m(step.sprung_force_n, step.unsprung_force_n, step.road_m)
        overshoot, settling = step_response_figures(series.t_s, series.z_sprung_m, final, step.at_s, settling_band)
    window = series.t_s >= start_s
    if not np.any(window):
        window = np.ones_like(series.t_s, dtype=bool)

    def rms(a: npt.NDArray[np.float64]) -> float:
        return float(np.sqrt(np.mean(np.square(a[window]))))

    tyre = series.tyre_load_variation_n[window]
    vd = series.damper_velocity_m_s[window]
    knee_c, knee_r = damper.knee_velocities_m_s()
    above_c = None if knee_c is None else float(np.mean(vd > knee_c))
    above_r = None if knee_r is None else float(np.mean(vd < -knee_r))
    known = [f for f in (above_c, above_r) if f is not None]
    return ResponseMetrics(
        body_frequency_hz=frequencies.body_hz,
        wheel_hop_frequency_hz=frequencies.wheel_hop_hz,
        damping_ratio=ratios.damping_ratio,
        damping_ratio_compression=ratios.compression,
        damping_ratio_rebound=ratios.rebound,
        final_z_sprung_m=final,
        overshoot_percent=overshoot,
        settling_time_s=settling,
        rms_sprung_acceleration_m_s2=rms(series.a_sprung_m_s2),
        rms_tyre_load_variation_n=rms(series.tyre_load_variation_n),
        peak_tyre_load_variation_n=float(np.max(np.abs(tyre))),
        peak_damper_velocity_m_s=float(np.max(np.abs(vd))),
        fraction_above_knee=float(sum(known)) if known else None,
        fraction_above_knee_compression=above_c,
        fraction_above_knee_rebound=above_r,
        tyre_lift_fraction=float(np.mean(car.static_tyre_load_n + tyre < 0.0)),
        metrics_start_s=float(start_s),
    )
