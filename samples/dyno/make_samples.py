"""Make the sample dyno logs of this folder: `python samples/dyno/make_samples.py` (from the checkout).

Synthetic, made by the project's own model (``app.physics``): what a crank dyno would log if the
damper on it behaved exactly as the model of Christopher Ryan Meissen's M.S. thesis, *Development
and Validation of a Physical Model for a Modern Twin Tube Damper*, says, plus the disturbances of a
real rig listed below. A correlation of these files against the model is therefore a demonstration
of the service, not a validation of the model (samples/README.md).

Each file is one test at one crank speed, as the rig writes it: a few metadata lines, then time,
absolute position and force with their units in the header, sampled at about 300 points a
cycle (the rate in ``TESTS``).

- Motion: slider crank, crank radius 13 mm (26 mm stroke), connecting rod 52 mm, the rod pushed in
  (compression) at top dead centre. The crank rests at midstroke for REST_S, speeds up linearly over
  RAMP_S, turns STEADY_CYCLES at constant speed, slows down over RAMP_S and rests again, so the
  upload has start-up and stop ramps to trim and enough steady cycles (3 at least make a segment,
  ``app/dyno/characterise.py``) to correlate.
- Damper: the preset ``cane-creek-double-barrel`` at SETTINGS, all passage effects on, except the
  unit on the rig differs from the preset in UNIT_DIFFERENCES: bleed discharge coefficients of its
  own (what a calibration is for) and seals that drag SEAL_FRICTION_EXTRA_N more in each direction
  (a friction offset the walk-through's calibration does not fit: it stays in the error).
- Rig: the position transducer reads the rod at POSITION_ZERO_MM of its range; the load cell has a
  zero offset of LOAD_CELL_ZERO_N; Gaussian noise of POSITION_NOISE_MM and FORCE_NOISE_N (rms) is
  added, then both are quantised to the DAQ's steps POSITION_STEP_MM and FORCE_STEP_N. The noise is
  seeded (SEED + the file's index), so the files come out the same bytes every time.
"""

from __future__ import annotations

import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from app.physics import AdjusterSettings, Effects, MotionArrays, parse_damper, preset_data, simulate
from app.physics.paths import set_paths

HERE = Path(__file__).resolve().parent
PRESET = "cane-creek-double-barrel"
SETTINGS = AdjusterSettings(ls_compression_clicks=10, hs_compression_turns=2, ls_rebound_clicks=14, hs_rebound_turns=1)
UNIT_DIFFERENCES = {
    "valves.compression.bleed_discharge_coefficient": 0.60,  # preset 0.66
    "valves.rebound.bleed_discharge_coefficient": 0.74,  # preset 0.68
}
SEAL_FRICTION_EXTRA_N = 4.0
CRANK_RADIUS_M, ROD_LENGTH_M = 0.013, 0.052
REST_S, RAMP_S, STEADY_CYCLES = 0.4, 1.0, 6
POSITION_ZERO_MM = 87.5
LOAD_CELL_ZERO_N = 2.5
POSITION_NOISE_MM, FORCE_NOISE_N = 0.004, 1.5
POSITION_STEP_MM, FORCE_STEP_N = 0.005, 0.25
SEED = 20240501


@dataclass(frozen=True)
class Test:
    name: str
    frequency_hz: float
    rate_hz: float  # the rig's rate: about 300 samples a cycle


TESTS = (Test("cane_creek_1p6hz.csv", 1.6, 500.0), Test("cane_creek_3p2hz.csv", 3.2, 1000.0))


def crank_motion(frequency_hz: float, rate_hz: float) -> MotionArrays:
    """Rest, linear speed-up, steady turns, linear slow-down, rest; x > 0 is the rod pushed in [m]."""
    w = 2 * np.pi * frequency_hz
    steady_s = STEADY_CYCLES / frequency_hz
    edges = np.cumsum([REST_S, RAMP_S, steady_s, RAMP_S, REST_S])
    t = np.arange(0.0, edges[-1], 1.0 / rate_hz)
    # Crank speed [rad/s] and its integral, the crank angle, piecewise in closed form.
    speed = np.interp(t, [0, edges[0], edges[1], edges[2], edges[3], edges[4]], [0, 0, w, w, 0, 0])
    up = np.clip(t - edges[0], 0, RAMP_S)
    down = np.clip(t - edges[2], 0, RAMP_S)
    angle = w * (up**2 / (2 * RAMP_S) + np.clip(t - edges[1], 0, steady_s) + down - down**2 / (2 * RAMP_S))
    angle += np.pi / 2  # at rest the crank is horizontal: the slider near midstroke
    r, rod = CRANK_RADIUS_M, ROD_LENGTH_M
    root = np.sqrt(rod**2 - (r * np.sin(angle)) ** 2)
    x_full = r * np.cos(angle) + root  # from the crank axis; largest at top dead centre
    top, bottom = r + rod, rod - r
    x = x_full - 0.5 * (top + bottom)
    v = (-r * np.sin(angle) - r**2 * np.sin(angle) * np.cos(angle) / root) * speed
    a = np.gradient(v, t)
    return MotionArrays(t, x, v, a, False, 1.0)


def unit_on_the_rig() -> dict:
    data = set_paths(preset_data(PRESET), UNIT_DIFFERENCES)
    data["friction_compression_n"] += SEAL_FRICTION_EXTRA_N
    data["friction_rebound_n"] += SEAL_FRICTION_EXTRA_N
    return data


def log_text(test: Test, index: int) -> str:
    motion = crank_motion(test.frequency_hz, test.rate_hz)
    force_n = simulate(parse_damper(unit_on_the_rig()), SETTINGS, motion, Effects()).force_n
    rng = np.random.default_rng(SEED + index)
    position_mm = POSITION_ZERO_MM + 1e3 * motion.x_m + rng.normal(0.0, POSITION_NOISE_MM, motion.steps)
    force_n = force_n + LOAD_CELL_ZERO_N + rng.normal(0.0, FORCE_NOISE_N, motion.steps)
    position_mm = np.round(position_mm / POSITION_STEP_MM) * POSITION_STEP_MM
    force_n = np.round(force_n / FORCE_STEP_N) * FORCE_STEP_N + 0.0  # + 0.0: no negative zero
    s = SETTINGS
    out = io.StringIO()
    out.write(
        f"Test,CCDB crank {test.frequency_hz} Hz (synthetic: samples/README.md)\n"
        f"Damper,Cane Creek Double Barrel\n"
        f"Settings,LSC {s.ls_compression_clicks} clicks HSC {s.hs_compression_turns:g} turns "
        f"LSR {s.ls_rebound_clicks} clicks HSR {s.hs_rebound_turns:g} turns\n"
        f"Stroke [mm],{2e3 * CRANK_RADIUS_M:g}\n"
        f"Sample rate [Hz],{test.rate_hz:g}\n\n"
        "Time [s],Position [mm],Force [N]\n"
    )
    for t, x, f in zip(motion.t_s, position_mm, force_n, strict=True):
        out.write(f"{t:.3f},{x:.3f},{f:.2f}\n")
    return out.getvalue()


def main() -> None:
    for index, test in enumerate(TESTS):
        path = HERE / test.name
        path.write_text(log_text(test, index))
        print(f"wrote {path.relative_to(HERE.parents[1])} ({path.stat().st_size} bytes)")


if __name__ == "__main__":
    main()
