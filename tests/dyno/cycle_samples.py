"""In-memory dyno logs for the cycle-detection and sanity-check tests (issue 12, items 6 and 7).

Every force comes from the model: ``app.physics.simulate`` with the preset
``cane-creek-double-barrel`` (the damper of the thesis) over the commanded motion, so the gas force,
friction and damping are those a real rig would read. The motion is what rigs do: a crank or sine
run that ramps its amplitude up from rest, holds, and ramps down to rest, with quiet rests at both
ends; steps of frequency or amplitude inside one file; non-periodic excitation (white noise and a
band-limited random road); a chirp. Then the recording is made as coarse as rigs make it: a sampling
rate of 100 Hz to 1 kHz, position quantised to the encoder's step, force rounded to 0.1 N.

Nothing here looks at what the characterisation reads; the expected counts are the commanded ones.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

import numpy as np
import numpy.typing as npt

from app.dyno.model import DynoLog
from app.physics import AdjusterSettings, DamperParameters, Effects, MotionArrays, load_preset, simulate

PRESET = "cane-creek-double-barrel"
FloatArray = npt.NDArray[np.float64]


@cache
def damper() -> DamperParameters:
    return load_preset(PRESET)


@dataclass(frozen=True)
class Run:
    """One test of a periodic run: ``ramp_cycles`` of linearly growing amplitude, ``steady_cycles``
    at ``amplitude_m``, ``ramp_cycles`` shrinking back; ``crank`` a slider-crank of rod ratio 4
    instead of a sine."""

    frequency_hz: float
    amplitude_m: float
    steady_cycles: int
    ramp_cycles: int = 2
    crank: bool = False


def _shape(phase: FloatArray, crank: bool) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Unit-amplitude displacement and its first two derivatives with respect to phase [rad]."""
    if not crank:
        return np.sin(phase), np.cos(phase), -np.sin(phase)
    ratio = 4.0  # connecting rod length over crank radius
    s, c = np.sin(phase), np.cos(phase)
    # Slider-crank in units of the crank radius: sin + sqrt(l^2 - cos^2) - l.
    q = np.sqrt(ratio * ratio - c * c)
    return s + q - ratio, c + s * c / q, -s + (c * c - s * s) / q - (s * c) ** 2 / q**3


def periodic_motion(
    runs: tuple[Run, ...], sample_rate_hz: float, rest_s: float = 1.0
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """t, x, v, a [s, m, m/s, m/s^2] of ``runs`` one after another, with ``rest_s`` of rest before,
    between and after them (the rod at midstroke)."""
    dt = 1.0 / sample_rate_hz
    pieces: list[tuple[FloatArray, FloatArray, FloatArray]] = []

    def rest() -> None:
        n = round(rest_s * sample_rate_hz)
        pieces.append((np.zeros(n), np.zeros(n), np.zeros(n)))

    rest()
    for run in runs:
        cycles = run.steady_cycles + 2 * run.ramp_cycles
        n = round(cycles * sample_rate_hz / run.frequency_hz)
        tau = np.arange(n) * dt
        w = 2.0 * math.pi * run.frequency_hz
        phase = w * tau
        ramp_s = run.ramp_cycles / run.frequency_hz
        total_s = cycles / run.frequency_hz
        # A smooth (raised-cosine) envelope: a real actuator does not step its amplitude.
        up = np.clip(tau / ramp_s, 0.0, 1.0) if ramp_s > 0 else np.ones(n)
        down = np.clip((total_s - tau) / ramp_s, 0.0, 1.0) if ramp_s > 0 else np.ones(n)
        env = 0.5 - 0.5 * np.cos(math.pi * np.minimum(up, down))
        d_up = np.where((tau < ramp_s) & (ramp_s > 0), 1.0 / ramp_s if ramp_s > 0 else 0.0, 0.0)
        d_down = np.where((tau > total_s - ramp_s) & (ramp_s > 0), -1.0 / ramp_s if ramp_s > 0 else 0.0, 0.0)
        d_env = 0.5 * math.pi * np.sin(math.pi * np.minimum(up, down)) * np.where(up < down, d_up, d_down)
        s, ds, dds = _shape(phase, run.crank)
        amp = run.amplitude_m
        x = amp * env * s
        v = amp * (d_env * s + env * w * ds)
        a = amp * (2.0 * d_env * w * ds + env * w * w * dds)  # the envelope's curvature is negligible
        pieces.append((x, v, a))
        rest()
    x = np.concatenate([p[0] for p in pieces])
    v = np.concatenate([p[1] for p in pieces])
    a = np.concatenate([p[2] for p in pieces])
    t = np.arange(x.size) * dt
    return t, x, v, a


def random_motion(
    kind: str, sample_rate_hz: float, duration_s: float = 20.0, rms_m: float = 0.004, seed: int = 1
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """White-noise (flat to 15 Hz, as a servo rig's random test) or random-road (displacement
    spectrum falling as 1/f^2 from 0.5 to 8 Hz, ISO 8608-like) displacement of ``rms_m``."""
    rng = np.random.default_rng(seed)
    n = round(duration_s * sample_rate_hz)
    f = np.fft.rfftfreq(n, 1.0 / sample_rate_hz)
    spectrum = rng.normal(size=f.size) + 1j * rng.normal(size=f.size)
    if kind == "white_noise":
        spectrum *= (f > 0.3) & (f < 15.0)
    elif kind == "random_road":
        spectrum *= ((f > 0.5) & (f < 8.0)) / np.maximum(f, 0.5)
    else:
        raise ValueError(kind)
    x = np.fft.irfft(spectrum, n)
    x *= rms_m / float(np.std(x))
    w = 2j * math.pi * f
    v = np.fft.irfft(np.fft.rfft(x) * w, n)
    a = np.fft.irfft(np.fft.rfft(x) * w * w, n)
    t = np.arange(n) / sample_rate_hz
    return t, x, v, a


def chirp_motion(
    sample_rate_hz: float, f0_hz: float = 0.5, f1_hz: float = 6.0, duration_s: float = 20.0, amplitude_m: float = 0.01
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """A linear sweep from ``f0_hz`` to ``f1_hz`` at constant amplitude."""
    t = np.arange(round(duration_s * sample_rate_hz)) / sample_rate_hz
    k = (f1_hz - f0_hz) / duration_s
    phase = 2.0 * math.pi * (f0_hz * t + 0.5 * k * t * t)
    w = 2.0 * math.pi * (f0_hz + k * t)
    x = amplitude_m * np.sin(phase)
    v = amplitude_m * w * np.cos(phase)
    a = amplitude_m * (-w * w * np.sin(phase) + 2.0 * math.pi * k * np.cos(phase))
    return t, x, v, a


def model_force(t: FloatArray, x: FloatArray, v: FloatArray, a: FloatArray) -> FloatArray:
    """The preset damper's force over the motion [N] (thesis signs, static gas force included)."""
    motion = MotionArrays(t_s=t, x_m=x, v_m_s=v, a_m_s2=a, periodic=False, cycles=1.0)
    result = simulate(damper(), AdjusterSettings(), motion, Effects(inertia=False))
    return np.asarray(result.force_n, dtype=float)


def record(
    t: FloatArray,
    x: FloatArray,
    force: FloatArray,
    position_step_m: float,
    force_step_n: float = 0.1,
    v: FloatArray | None = None,
    metadata: dict[str, str] | None = None,
) -> DynoLog:
    """What the rig writes: position quantised to ``position_step_m`` (an encoder's count), force
    rounded to ``force_step_n``, optionally a velocity channel."""
    xq = np.round(x / position_step_m) * position_step_m
    fq = np.round(force / force_step_n) * force_step_n
    return DynoLog(kind="time_series", t_s=t.copy(), x_m=xq, force_n=fq, v_m_s=v, metadata=dict(metadata or {}))


@cache
def _periodic(runs: tuple[Run, ...], sample_rate_hz: float, rest_s: float) -> tuple[FloatArray, ...]:
    t, x, v, a = periodic_motion(runs, sample_rate_hz, rest_s)
    return t, x, v, a, model_force(t, x, v, a)


def periodic_log(runs: tuple[Run, ...], sample_rate_hz: float, position_step_m: float, rest_s: float = 1.0) -> DynoLog:
    t, x, _, _, force = _periodic(runs, sample_rate_hz, rest_s)
    return record(t, x, force, position_step_m)


def periodic_arrays(runs: tuple[Run, ...], sample_rate_hz: float, rest_s: float = 1.0) -> tuple[FloatArray, ...]:
    """(t, x, v, a, force) of the model, unrounded, for logs built to break a sanity check."""
    return _periodic(runs, sample_rate_hz, rest_s)


def random_log(kind: str, sample_rate_hz: float, position_step_m: float) -> DynoLog:
    t, x, v, a = random_motion(kind, sample_rate_hz)
    return record(t, x, model_force(t, x, v, a), position_step_m)


def chirp_log(sample_rate_hz: float, position_step_m: float) -> DynoLog:
    t, x, v, a = chirp_motion(sample_rate_hz)
    return record(t, x, model_force(t, x, v, a), position_step_m)
