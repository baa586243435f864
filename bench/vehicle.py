"""Quarter-car benchmarks (issue 5, item 2). Run by hand: `python bench/vehicle.py`; prints figures, asserts nothing.

(a) the 200 N step of thesis section 2.1 (three coefficients, 2 s) per solve_ivp method: wall time, steps,
    RHS evaluations and the largest error of z_s against the matrix-exponential solution
(b) the 300 N step of section 6.5 with the Cane Creek characteristic from a solved peak-velocity diagram
(c) 10 s of an ISO 8608 class C road at 20 m/s (1000 sinusoids), LSODA
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
import scipy.linalg

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app.physics import AdjusterSettings, PeakVelocitySeries, load_preset  # noqa: E402
from app.physics.diagrams import peak_velocity_diagram  # noqa: E402
from app.vehicle import (  # noqa: E402
    CharacteristicDamper,
    Iso8608Road,
    LinearDamper,
    SimulationOptions,
    StepForce,
    linear_state_space,
    simulate_quarter_car,
    thesis_quarter_car,
)

CAR = thesis_quarter_car()


def _timed(fn):
    start = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - start


def step_methods() -> None:
    print("(a) 200 N step, thesis car, 2 s, output every 1 ms")
    print(f"{'method':>7} {'c [N s/m]':>10} {'time [ms]':>10} {'steps':>6} {'RHS':>6} {'max |dz_s| / z_final':>22}")
    for method in ("LSODA", "Radau", "BDF", "DOP853"):
        for c in (660.0, 1530.0, 2630.0):
            options = SimulationOptions(method=method)
            start = time.perf_counter()
            result = simulate_quarter_car(
                CAR, LinearDamper(coefficient_n_s_m=c), StepForce(force_n=200.0), 2.0, options
            )
            wall = time.perf_counter() - start
            ss = linear_state_space(CAR, c)
            x_ss = -np.linalg.solve(ss.a, ss.b @ np.array([200.0, 0.0, 0.0, 0.0]))
            t = result.series.t_s[::20]
            exact = np.array([x_ss - scipy.linalg.expm(ss.a * ti) @ x_ss for ti in t])[:, 0]
            error = np.max(np.abs(result.series.z_sprung_m[::20] - exact)) / x_ss[0]
            i = result.integration
            print(f"{method:>7} {c:>10.0f} {wall * 1e3:>10.1f} {i.steps:>6} {i.rhs_evaluations:>6} {error:>22.2e}")


def section_6_5() -> None:
    print("(b) 300 N step (down), Cane Creek characteristic, 1 s")
    series = PeakVelocitySeries(
        amplitudes_m=[0.013] * 8, frequencies_hz=[0.1, 0.25, 0.5, 0.8, 1.6, 2.4, 3.2, 4.8], steps_per_cycle=200
    )
    pvp, wall_pvp = _timed(
        lambda: peak_velocity_diagram(load_preset("cane-creek-double-barrel"), AdjusterSettings(), series)
    )
    damper = CharacteristicDamper.from_peak_velocity_diagram(pvp)
    result, wall = _timed(lambda: simulate_quarter_car(CAR, damper, StepForce(force_n=-300.0), 1.0))
    m = result.metrics
    print(
        f"    PVP solve {wall_pvp * 1e3:.0f} ms, quarter car {wall * 1e3:.0f} ms ({result.integration.steps} steps); "
        f"zeta(low speed) {m.damping_ratio:.2f}, overshoot {m.overshoot_percent:.1f} %, "
        f"settling {m.settling_time_s} s, peak damper speed {m.peak_damper_velocity_m_s:.3f} m/s"
    )


def iso_road() -> None:
    print("(c) ISO 8608 class C, 20 m/s, 10 s, 1000 sinusoids")
    road = Iso8608Road(road_class="C", speed_m_s=20.0, seed=1)
    result, wall = _timed(
        lambda: simulate_quarter_car(
            CAR, LinearDamper(coefficient_n_s_m=1530.0), road, 10.0, SimulationOptions(metrics_start_s=2.0)
        )
    )
    m = result.metrics
    print(
        f"    {wall:.2f} s wall ({result.integration.steps} steps, {result.integration.rhs_evaluations} RHS); "
        f"RMS a_s {m.rms_sprung_acceleration_m_s2:.2f} m/s^2, RMS tyre load {m.rms_tyre_load_variation_n:.0f} N, "
        f"peak {m.peak_tyre_load_variation_n:.0f} N, lift-off {100 * m.tyre_lift_fraction:.1f} % of the time"
    )


if __name__ == "__main__":
    step_methods()
    section_6_5()
    iso_road()
