"""Every effect at once (issue 13 target: a 1000-step cycle with every effect on <= 2 ms):
`python bench/every_effect.py`; prints figures, asserts nothing.

One 1000-step 3.2 Hz, 13 mm cycle (simulate(), with packing and the result's arrays), after
compilation and warm-up, median of alternated runs, for each damper with every effect its layout
takes switched on: compressibility, vapour, seat leakage, the preload spread over the seat, smooth
friction with a Stribeck peak and the temperature law at 40 C. The Reynolds laws of the bleeds,
orifices and valve curtains are the alternative to seat leakage (not yet combined), so they have
their own rows. A twin tube takes compressibility with the passage's
fluid inertia, with the thesis's ideal refill check valves and with cracking ones (docs/physics.md
12.8); the base-valve layout takes none of the compliant effects yet (docs/physics.md 17). Valve
dynamics (docs/physics.md 12.10) takes the incompressible march only, so it has its own rows.
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app.physics import (  # noqa: E402
    AdjusterSettings,
    DamperParameters,
    Effects,
    SineMotion,
    load_preset,
    parse_damper,
    preset_data,
    simulate,
)

CYCLE = SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=1, steps_per_cycle=1000)
REPEATS = 100
WARM_K = 313.15
COMMON = {"friction": "smooth", "temperature": True, "temperature_k": WARM_K, "preload_spread": True}
# The Reynolds laws of the bleeds and orifices (docs/physics.md 12.3) and of the curtain (12.3.1), the
# alternative to seat leakage (not yet combined with either).
REYNOLDS = {"discharge": "reynolds", "curtain_discharge": "reynolds"}
CRACKING = "cane-creek-double-barrel with cracking check valves"
CHECK_VALVE = {"cracking_pressure_pa": 0.3e5, "flow_area_m2": 5e-5, "discharge_coefficient": 0.7}
CASES = {
    "monotube, compressibility + vapour + seat leakage + preload spread + smooth friction + 40 C": (
        "cane-creek-double-barrel-monotube",
        Effects(compressibility=True, cavitation="vapour", seat_leakage=True, **COMMON),
    ),
    "monotube, compressibility + vapour + Reynolds discharge and curtain + preload spread + smooth friction + 40 C": (
        "cane-creek-double-barrel-monotube",
        Effects(compressibility=True, cavitation="vapour", **REYNOLDS, **COMMON),
    ),
    "twin tube, compressibility + passage inertia + Reynolds discharge and curtain + preload spread + smooth "
    "friction + 40 C": (
        "cane-creek-double-barrel",
        Effects(compressibility=True, **REYNOLDS, **COMMON),
    ),
    "twin tube, thesis passage effects + valve dynamics + Reynolds discharge and curtain + preload spread + smooth "
    "friction + 40 C": (
        "cane-creek-double-barrel",
        Effects(valve_dynamics=True, **REYNOLDS, **COMMON),
    ),
    "twin tube with a base valve, Reynolds discharge and curtain + preload spread + smooth friction + 40 C": (
        "twin-tube-base-valve-example",
        Effects(**REYNOLDS, **COMMON),
    ),
    "twin tube, compressibility + passage inertia + seat leakage + preload spread + smooth friction + 40 C": (
        "cane-creek-double-barrel",
        Effects(compressibility=True, seat_leakage=True, **COMMON),
    ),
    "twin tube with cracking check valves, compressibility + passage inertia + seat leakage + preload spread + "
    "smooth friction + 40 C": (
        CRACKING,
        Effects(compressibility=True, seat_leakage=True, **COMMON),
    ),
    "twin tube, thesis passage effects + seat leakage + preload spread + smooth friction + 40 C": (
        "cane-creek-double-barrel",
        Effects(seat_leakage=True, **COMMON),
    ),
    "shim-stack race monotube, compressibility + vapour + seat leakage + preload spread + smooth friction + 40 C": (
        "shim-stack-race-monotube",
        Effects(compressibility=True, cavitation="vapour", seat_leakage=True, **COMMON),
    ),
    "twin tube, thesis passage effects + valve dynamics + seat leakage + preload spread + smooth friction + 40 C": (
        "cane-creek-double-barrel",
        Effects(valve_dynamics=True, seat_leakage=True, **COMMON),
    ),
    "monotube, valve dynamics + seat leakage + preload spread + smooth friction + 40 C": (
        "cane-creek-double-barrel-monotube",
        Effects(valve_dynamics=True, seat_leakage=True, **COMMON),
    ),
    "twin tube with a base valve, seat leakage + preload spread + smooth friction + 40 C": (
        "twin-tube-base-valve-example",
        Effects(seat_leakage=True, **COMMON),
    ),
}


def damper_named(name: str) -> DamperParameters:
    """A preset, or the Cane Creek with a cracking refill check valve on both circuits."""
    if name != CRACKING:
        return load_preset(name)
    data = preset_data("cane-creek-double-barrel")
    for direction in ("compression", "rebound"):
        data["valves"][direction]["refill_check_valve"] = dict(CHECK_VALVE)
    return parse_damper(data)


def main() -> None:
    dampers = {label: (damper_named(name), effects) for label, (name, effects) in CASES.items()}
    for damper, effects in dampers.values():  # compile and warm up
        simulate(damper, AdjusterSettings(), CYCLE, effects, parallel=False)
    times: dict[str, list[float]] = {label: [] for label in dampers}
    for _ in range(REPEATS):
        for label, (damper, effects) in dampers.items():
            start = time.perf_counter()
            simulate(damper, AdjusterSettings(), CYCLE, effects, parallel=False)
            times[label].append(time.perf_counter() - start)
    for label, runs in times.items():
        print(f"{label}: {1e3 * statistics.median(runs):.3f} ms a 1000-step cycle (target <= 2 ms)")


if __name__ == "__main__":
    main()
