"""Constant-velocity dyno logs from the model, as a materials test machine writes them.

The machine pushes the rod at a fixed rate and pulls it back: for each rate, starting from the
extended end of the travel, it accelerates at ``ACCELERATION_M_S2`` to the rate, holds it,
decelerates at the inserted end, rests for ``rest_s``, and does the same outwards, then rests again
(``rest_s=0`` turns straight round, as a machine without dwell does). Between the two ends lies
``stroke_m`` of travel centred on midstroke. The position history is that trapezoid of velocity,
exactly (piecewise quadratic position); the force is ``app.physics.simulate`` of the preset
``cane-creek-double-barrel`` (the thesis damper) over it, gas force and friction included.

The recording is as coarse as such a rig makes it: white noise on both channels, position
quantised to 0.01 mm, force written in kN with four decimals (0.1 N), at 100 Hz or 1 kHz, with
position growing in compression or read from a far datum (datum - x), force positive in
compression or in extension, under a preamble of the test's name, rates and sampling rate.

    ramp_sample(rates_mm_s, sample_rate_hz, ...) -> RampSample

Nothing here looks at what the characterisation reads; the expected figures are the model's.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Literal

import numpy as np
import numpy.typing as npt

from app.physics import AdjusterSettings, Effects, MotionArrays, load_preset, simulate

PRESET = "cane-creek-double-barrel"
ACCELERATION_M_S2 = 2.0
POSITION_QUANTUM_M = 1e-5
POSITION_NOISE_M = 3e-6
FORCE_NOISE_N = 1.0
DATUM_MM = 140.0
EFFECTS = Effects(inertia=False)  # the fluid-inertia solve costs 5x; a plateau never accelerates

FloatArray = npt.NDArray[np.float64]
Way = Literal["compression", "extension"]


@dataclass(frozen=True)
class RampSample:
    """``text`` is the CSV as written; ``motion`` and ``force_n`` the model's exact motion and force
    in the thesis signs, SI."""

    text: str
    motion: MotionArrays
    force_n: FloatArray


def _leg(speed_m_s: float, travel_m: float, dt_s: float) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Displacement from the leg's start, velocity and acceleration of one trapezoid [m, m/s, m/s^2]."""
    ramp_s = speed_m_s / ACCELERATION_M_S2
    hold_s = travel_m / speed_m_s - ramp_s
    if hold_s <= 0:
        raise ValueError(f"{speed_m_s} m/s cannot be reached over {travel_m} m")
    total_s = 2 * ramp_s + hold_s
    t = np.arange(0.0, total_s, dt_s)
    a = np.where(t < ramp_s, ACCELERATION_M_S2, np.where(t > ramp_s + hold_s, -ACCELERATION_M_S2, 0.0))
    v = np.clip(np.minimum(ACCELERATION_M_S2 * t, ACCELERATION_M_S2 * (total_s - t)), 0.0, speed_m_s)
    d_up = 0.5 * ACCELERATION_M_S2 * t**2
    d_hold = 0.5 * ACCELERATION_M_S2 * ramp_s**2 + speed_m_s * (t - ramp_s)
    d_down = travel_m - 0.5 * ACCELERATION_M_S2 * (total_s - t) ** 2
    x = np.where(t < ramp_s, d_up, np.where(t > ramp_s + hold_s, d_down, d_hold))
    return x, v, a


def ramp_motion(rates_mm_s: tuple[float, ...], sample_rate_hz: float, stroke_m: float, rest_s: float) -> MotionArrays:
    """Rest at the extended end, then for each rate in, rest, out, rest (module docstring)."""
    dt = 1.0 / sample_rate_hz
    start = -0.5 * stroke_m
    xs: list[FloatArray] = []
    vs: list[FloatArray] = []
    accs: list[FloatArray] = []

    def rest() -> None:
        k = round(rest_s * sample_rate_hz)
        xs.append(np.full(k, xs[-1][-1] if xs else start))
        vs.append(np.zeros(k))
        accs.append(np.zeros(k))

    if rest_s > 0:
        rest()
    else:  # one sample at the start, so every leg has an origin
        xs.append(np.array([start]))
        vs.append(np.zeros(1))
        accs.append(np.zeros(1))
    for rate in rates_mm_s:
        speed = rate / 1000.0
        for sign in (1.0, -1.0):
            d, v, a = _leg(speed, stroke_m, dt)
            origin = xs[-1][-1]
            xs.append(origin + sign * d)
            vs.append(sign * v)
            accs.append(sign * a)
            if rest_s > 0:
                rest()
    x = np.concatenate(xs)
    t = np.arange(x.size) * dt
    return MotionArrays(t, x, np.concatenate(vs), np.concatenate(accs), False, 1.0)


@cache
def _model(
    rates_mm_s: tuple[float, ...], sample_rate_hz: float, stroke_m: float, rest_s: float, settings: AdjusterSettings
) -> tuple[MotionArrays, FloatArray]:
    motion = ramp_motion(rates_mm_s, sample_rate_hz, stroke_m, rest_s)
    force = simulate(load_preset(PRESET), settings, motion, EFFECTS).force_n
    return motion, np.asarray(force, dtype=float)


def steady_force_n(speed_m_s: float, settings: AdjusterSettings | None = None) -> float:
    """The model's force at a constant velocity (signed, > 0 compression) at midstroke [N]: a
    straight pass through midstroke at that speed, read where x = 0."""
    # 0.4 s of travel, or 40 mm at a speed that would leave the stroke in that time
    half_s = min(0.2, 0.02 / abs(speed_m_s)) if speed_m_s else 0.2
    t = np.linspace(-half_s, half_s, 401)
    motion = MotionArrays(t, speed_m_s * t, np.full(t.size, speed_m_s), np.zeros(t.size), False, 1.0)
    force = simulate(load_preset(PRESET), settings or AdjusterSettings(), motion, EFFECTS).force_n
    return float(force[200])


def ramp_sample(
    rates_mm_s: tuple[float, ...],
    sample_rate_hz: float,
    *,
    stroke_m: float = 0.02,
    rest_s: float = 1.0,
    position_increases: Way = "compression",
    force_positive: Way = "compression",
    settings: AdjusterSettings | None = None,
    seed: int = 4,
) -> RampSample:
    motion, force = _model(tuple(rates_mm_s), sample_rate_hz, stroke_m, rest_s, settings or AdjusterSettings())
    rng = np.random.default_rng(seed)
    x = np.round((motion.x_m + rng.normal(0.0, POSITION_NOISE_M, force.size)) / POSITION_QUANTUM_M) * POSITION_QUANTUM_M
    f = force + rng.normal(0.0, FORCE_NOISE_N, force.size)
    x_mm = 1000.0 * x if position_increases == "compression" else DATUM_MM - 1000.0 * x
    f_kn = (f if force_positive == "compression" else -f) / 1000.0
    rows = "\n".join(f"{t:.4f},{a:.2f},{b:.4f}" for t, a, b in zip(motion.t_s, x_mm, f_kn, strict=True))
    rates = " ".join(f"{r:g}" for r in rates_mm_s)
    preamble = f"Test,Constant velocity\nRates [mm/s],{rates}\nSample rate,{sample_rate_hz:g} Hz\n\n"
    return RampSample(preamble + "Time [s],Position [mm],Force [kN]\n" + rows + "\n", motion, force)


def detection_cases() -> list[tuple[str, str, bytes, dict[str, object]]]:
    """(class, name, bytes, hints) of constant-velocity logs written all four ways at 100 Hz and 1 kHz,
    for tests/dyno/detection_table.py."""
    rates = (2.0, 10.0, 50.0, 150.0)
    cases = []
    for rate_hz in (100.0, 1000.0):
        for position in ("compression", "extension"):
            for force in ("compression", "extension"):
                sample = ramp_sample(rates, rate_hz, position_increases=position, force_positive=force)  # type: ignore[arg-type]
                name = f"{rate_hz:g} Hz, {', '.join(f'{r:g}' for r in rates)} mm/s, position grows in {position}, force + in {force}"
                cases.append(("constant velocity", name, sample.text.encode(), {}))
    return cases


COMMITTED = {
    "ramps_100hz.csv": {"rates_mm_s": (1.0, 5.0, 10.0, 50.0, 100.0), "sample_rate_hz": 100.0},
    "ramps_100hz_position_falls_force_negative.csv": {
        "rates_mm_s": (1.0, 5.0, 10.0, 50.0, 100.0),
        "sample_rate_hz": 100.0,
        "position_increases": "extension",
        "force_positive": "extension",
    },
}
"""The constant-velocity samples committed under tests/data/dyno/ramps/ (the corpus of issue 12):
`python -m tests.dyno.ramp_samples` writes them."""

HERE = Path(__file__).resolve().parents[1] / "data" / "dyno" / "ramps"


def committed_text(name: str) -> str:
    spec = dict(COMMITTED[name])
    rates, rate_hz = spec.pop("rates_mm_s"), spec.pop("sample_rate_hz")
    return ramp_sample(rates, rate_hz, **spec).text  # type: ignore[arg-type]


def main() -> None:
    HERE.mkdir(parents=True, exist_ok=True)
    for name in COMMITTED:
        (HERE / name).write_text(committed_text(name))
        print(f"wrote {name}")


if __name__ == "__main__":
    main()
