"""The quarter car's step estimate against the steps taken (issue 10, item 3). Run by hand:
`python bench/vehicle_estimate.py`; prints figures, asserts nothing.

For each solver method and input: the steps the integrator took, the steps per period of the fastest
content (what ``app.vehicle.simulation.STEPS_PER_PERIOD`` must stay above), the wall time per step
(what ``STEP_COST_S`` must stay near on the reference machine), and the estimate over the steps
taken. Then what a refusal costs the API: validating a 1e300 N step force, and estimating a run
past MAX_VEHICLE_RUN_ESTIMATE_S.
"""

from __future__ import annotations

import contextlib
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from pydantic import ValidationError  # noqa: E402

from app.core.config import Settings  # noqa: E402
from app.schemas.vehicle import VehicleSimulationCreate  # noqa: E402
from app.services.problems import LimitExceeded  # noqa: E402
from app.services.vehicle import check_run_time  # noqa: E402
from app.vehicle import (  # noqa: E402
    Iso8608Road,
    LinearDamper,
    QuarterCar,
    RoadBump,
    SimulationOptions,
    SineRoad,
    StepForce,
    check_run_size,
    simulate_quarter_car,
    thesis_quarter_car,
)

CAR = thesis_quarter_car()
STIFF = QuarterCar(sprung_mass_kg=60.0, unsprung_mass_kg=12.0, spring_stiffness_n_m=20_000.0, tyre_stiffness_n_m=1e8)
CASES = {
    "step force, thesis car": (CAR, StepForce(force_n=-300.0), 2.0),
    "step force, stiff tyre": (STIFF, StepForce(force_n=-300.0), 1.0),
    "sine road 50 Hz": (CAR, SineRoad(amplitude_m=0.01, frequency_hz=50.0), 2.0),
    "ISO 8608 C at 50 m/s": (CAR, Iso8608Road(road_class="C", speed_m_s=50.0), 2.0),
    "bump 0.5 m at 10 m/s": (CAR, RoadBump(height_m=0.03, length_m=0.5, speed_m_s=10.0), 2.0),
}
BODY = {
    "car": CAR.model_dump(),
    "damper": {"kind": "linear", "coefficient_n_s_m": 1530.0},
    "excitation": {"kind": "step_force", "force_n": 1e300},
    "duration_s": 1.0,
}


def main() -> None:
    damper = LinearDamper(coefficient_n_s_m=1530.0)
    print(f"{'input':24s} {'method':7s} {'steps':>7s} {'per period':>10s} {'us/step':>8s} {'estimate/taken':>15s}")
    for name, (car, excitation, duration) in CASES.items():
        for method in ("LSODA", "RK45", "DOP853", "Radau", "BDF"):
            options = SimulationOptions(method=method)
            estimate = check_run_size(car, excitation, duration, options, damper)
            start = time.perf_counter()
            steps = simulate_quarter_car(car, damper, excitation, duration, options).integration.steps
            wall = time.perf_counter() - start
            print(
                f"{name:24s} {method:7s} {steps:7d} {steps / (duration * estimate.fastest_hz):10.1f} "
                f"{wall / steps * 1e6:8.1f} {estimate.steps / steps:15.2f}"
            )

    runs = 2_000
    start = time.perf_counter()
    for _ in range(runs):
        with contextlib.suppress(ValidationError):
            VehicleSimulationCreate.model_validate(BODY)
    print(f"\nrefusing a 1e300 N step force (validation): {(time.perf_counter() - start) / runs * 1e6:.0f} us")
    long_radau = VehicleSimulationCreate.model_validate(
        {
            **BODY,
            "excitation": {"kind": "sine_road", "amplitude_m": 0.01, "frequency_hz": 50.0},
            "duration_s": 120.0,
            "options": {"method": "Radau"},
        }
    )
    settings = Settings()
    start = time.perf_counter()
    for _ in range(runs):
        with contextlib.suppress(LimitExceeded):
            check_run_time(settings, long_radau)
    print(f"refusing 120 s of a 50 Hz sine on Radau (estimate): {(time.perf_counter() - start) / runs * 1e6:.0f} us")


if __name__ == "__main__":
    main()
