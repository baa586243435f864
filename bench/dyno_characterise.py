"""Characterisation benchmark (issue 4, item 2). Run by hand: `python bench/dyno_characterise.py
[samples]`; prints figures.

Synthesises a multi-speed dyno log of 1,000,000 samples at 10 kHz: slider-crank motion
(x = r cos wt + sqrt(l^2 - r^2 sin^2 wt) - l, r = 13 mm, l = 4 r) at 0.8, 1.6 and 3.2 Hz, each
test with a two-cycle amplitude ramp up and a one-cycle ramp down and pauses between; the force
of a bleed-and-knee damper with a first-order force lag, static gas force, gas stiffness and
unequal Coulomb friction; white noise on displacement (5 um) and force (2 N); a warming
temperature channel. Then times ``characterise`` (target: parse + characterise < 2 s, so
characterise should take well under that) and reports peak memory: the tracemalloc peak of one
characterise call and the process's max RSS (ru_maxrss, synthesis included).
"""

from __future__ import annotations

import math
import resource
import statistics
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np
from scipy.signal import lfilter

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app.dyno.characterise import CharacteriseOptions, characterise  # noqa: E402
from app.dyno.model import DynoLog  # noqa: E402

SAMPLE_RATE_HZ = 10_000.0
CRANK_RADIUS_M = 0.013
ROD_RATIO = 4.0  # l / r
TESTS_HZ_CYCLES = ((0.8, 24), (1.6, 40), (3.2, 64))  # frequency [Hz], steady cycles [-]
STATIC_FORCE_N, FRICTION_C_N, FRICTION_R_N = 23.4, 38.0, 30.0
GAS_STIFFNESS_N_M = 400.0
LAG_S = 0.004


def damper_force_n(v: np.ndarray) -> np.ndarray:
    """Bleed (quadratic-ish low-speed) and a knee at 0.09 m/s compression, 0.11 m/s rebound [N]."""
    speed = np.abs(v)
    knee = np.where(v > 0, 0.09, 0.11)
    low = np.where(v > 0, 4000.0, 5200.0)  # N s/m below the knee
    high = np.where(v > 0, 1200.0, 1500.0)  # N s/m above it
    force = np.where(speed < knee, low * speed * (0.6 + 0.4 * speed / knee), low * knee + high * (speed - knee))
    return np.sign(v) * force


def synthesise(samples: int = 1_000_000, seed: int = 0) -> DynoLog:
    """The benchmark log (module docstring), truncated or padded with rest to ``samples``."""
    rng = np.random.default_rng(seed)
    dt = 1.0 / SAMPLE_RATE_HZ
    frequency, envelope = [], []
    pause = np.zeros(int(2.0 * SAMPLE_RATE_HZ))
    for f, steady in TESTS_HZ_CYCLES:
        n_cycle = round(SAMPLE_RATE_HZ / f)
        ramp_up, ramp_down = np.linspace(0, 1, 2 * n_cycle), np.linspace(1, 0, n_cycle)
        env = np.concatenate([pause, ramp_up, np.ones(steady * n_cycle), ramp_down])
        frequency.append(np.full(env.size, f))
        envelope.append(env)
    f_t, env_t = np.concatenate(frequency), np.concatenate(envelope)
    if f_t.size < samples:
        extra = samples - f_t.size
        f_t, env_t = np.concatenate([f_t, np.full(extra, f_t[-1])]), np.concatenate([env_t, np.zeros(extra)])
    f_t, env_t = f_t[:samples], env_t[:samples]
    t = np.arange(samples) * dt
    phase = 2 * math.pi * np.cumsum(f_t) * dt + math.pi / 2  # start each ramp near midstroke
    r, rod = CRANK_RADIUS_M * env_t, ROD_RATIO * CRANK_RADIUS_M
    x = r * np.cos(phase) + np.sqrt(rod**2 - (r * np.sin(phase)) ** 2) - rod
    v = np.gradient(x, dt)
    lag = dt / (LAG_S + dt)
    damping = lfilter([lag], [1.0, lag - 1.0], damper_force_n(v))
    friction = np.where(v > 1e-5, FRICTION_C_N, np.where(v < -1e-5, -FRICTION_R_N, 0.0))
    force = damping + friction + STATIC_FORCE_N + GAS_STIFFNESS_N_M * x
    temperature = 295.0 + 8.0 * (1.0 - np.exp(-t / 200.0))
    return DynoLog(
        kind="time_series",
        t_s=t,
        x_m=x + rng.normal(0.0, 5e-6, samples),
        force_n=force + rng.normal(0.0, 2.0, samples),
        temperature_k=temperature + rng.normal(0.0, 0.05, samples),
    )


def main() -> None:
    samples = int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000
    log = synthesise(samples)
    rss_before_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    options = CharacteriseOptions()
    characterise(log, options)  # warm-up (imports, caches)
    times = []
    for _ in range(5):
        start = time.perf_counter()
        result = characterise(log, options)
        times.append(time.perf_counter() - start)
    tracemalloc.start()
    characterise(log, options)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024

    print(f"log: {samples:,} samples at {SAMPLE_RATE_HZ:g} Hz, {len(result.segments)} segments found")
    for sg in result.segments:
        sf = sg.static_friction
        print(
            f"  segment {sg.index}: {sg.frequency_hz:.4f} Hz, stroke {1e3 * sg.stroke_m:.3f} mm, "
            f"{sg.cycle_count} cycles, v_peak +{sg.peak_compression_velocity_m_s:.4f} / "
            f"{sg.peak_rebound_velocity_m_s:.4f} m/s, E {sg.energy_per_cycle_j:.3f} J, "
            f"static {sf.static_force_n:.2f} N, friction {sf.friction_compression_n:.2f} / "
            f"{sf.friction_rebound_n:.2f} N, window {sg.velocity.savgol_window_samples} samples"
        )
    print(f"  trimmed: {[(tr.reason, tr.start_index, tr.end_index, tr.cycles) for tr in result.trimmed]}")
    print(f"characterise: median {1e3 * statistics.median(times):.1f} ms, best {1e3 * min(times):.1f} ms (5 runs)")
    print(f"tracemalloc peak of one characterise call: {peak / 2**20:.1f} MiB")
    print(f"max RSS: {rss_mb:.1f} MiB (after synthesis, before characterise: {rss_before_mb:.1f} MiB)")


if __name__ == "__main__":
    main()
