"""Dyno logs from the model with either sign of position and force, written in memory.

A rig logs what the model of the thesis damper (preset ``cane-creek-double-barrel``) does on a
sine test as a dyno runs it: the rod rests at midstroke, the amplitude ramps up over one cycle,
holds for the steady cycles, ramps down over one cycle, and the rod rests again. The rig adds
white noise to both channels and quantises them (an encoder's step, a load cell's count), and
writes position either growing in compression or in extension (an absolute actuator reading
taken from a far datum), and force either positive in compression or in extension.

    sample(frequency_hz, position_increases, force_positive, ...) -> Sample

``Sample.text`` is the CSV as the rig writes it; ``x_m`` and ``force_n`` are the written samples
in the thesis sign (x > 0 rod inserted, F > 0 compression) in SI, to compare the parse with.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt

from app.physics import AdjusterSettings, MotionArrays, parse_damper, preset_data, simulate
from app.physics.packing import static_force_n
from app.physics.paths import set_paths

PRESET = "cane-creek-double-barrel"
AMPLITUDE_M = 0.013
SAMPLE_RATE_HZ = 1000.0
SETTLE_S = 0.5
POSITION_QUANTUM_M = 1e-5  # 0.01 mm encoder step
FORCE_QUANTUM_N = 0.5
POSITION_NOISE_M = 5e-6
FORCE_NOISE_N = 1.5
DATUM_MM = 140.0  # where an inverted position is read from: position = datum - x

Way = Literal["compression", "extension"]


@dataclass(frozen=True)
class Sample:
    text: str
    t_s: npt.NDArray[np.float64]
    x_m: npt.NDArray[np.float64]
    force_n: npt.NDArray[np.float64]
    static_force_n: float  # the model's at midstroke [N]


def motion(frequency_hz: float, cycles: int) -> MotionArrays:
    """Rest, one-cycle ramp up, steady cycles, one-cycle ramp down, rest."""
    on_s = (cycles + 2) / frequency_hz
    t = np.arange(0.0, SETTLE_S + on_s + SETTLE_S, 1.0 / SAMPLE_RATE_HZ)
    tau = t - SETTLE_S
    envelope = np.clip(np.minimum(tau, on_s - tau) * frequency_hz, 0.0, 1.0)
    x = np.where((tau > 0) & (tau < on_s), AMPLITUDE_M * envelope * np.sin(2 * np.pi * frequency_hz * tau), 0.0)
    v = np.gradient(x, t)
    return MotionArrays(t, x, v, np.gradient(v, t), False, float(cycles))


def sample(
    frequency_hz: float,
    position_increases: Way = "compression",
    force_positive: Way = "compression",
    *,
    cycles: int = 4,
    gas_pressure_pa_gauge: float | None = None,
    reverse_time: bool = False,
    seed: int = 12,
) -> Sample:
    """A log of the model; ``gas_pressure_pa_gauge`` overrides the preset's charge, and
    ``reverse_time`` writes the samples in reverse order under the same time stamps (a log whose
    work comes out negative while its gas force is unchanged)."""
    data = preset_data(PRESET)
    if gas_pressure_pa_gauge is not None:
        data = set_paths(data, {"gas.charge_pressure_pa_gauge": gas_pressure_pa_gauge})
    damper = parse_damper(data)
    m = motion(frequency_hz, cycles)
    force = simulate(damper, AdjusterSettings(), m).force_n
    x = m.x_m
    if reverse_time:
        x, force = x[::-1], force[::-1]
    rng = np.random.default_rng(seed)
    x = np.round((x + rng.normal(0.0, POSITION_NOISE_M, x.size)) / POSITION_QUANTUM_M) * POSITION_QUANTUM_M
    force = np.round((force + rng.normal(0.0, FORCE_NOISE_N, force.size)) / FORCE_QUANTUM_N) * FORCE_QUANTUM_N
    x_mm = 1000.0 * x if position_increases == "compression" else DATUM_MM - 1000.0 * x
    f_file = force if force_positive == "compression" else -force
    rows = "\n".join(f"{t:.3f},{a:.2f},{b:.1f}" for t, a, b in zip(m.t_s, x_mm, f_file, strict=True))
    # the written (rounded) values back in the thesis sign, in SI
    x_written = np.array([float(f"{a:.2f}") for a in x_mm])
    x_written = x_written / 1000.0 if position_increases == "compression" else (DATUM_MM - x_written) / 1000.0
    f_written = np.array([float(f"{b:.1f}") for b in f_file])
    f_written = f_written if force_positive == "compression" else -f_written
    return Sample(
        text="Time [s],Position [mm],Force [N]\n" + rows + "\n",
        t_s=m.t_s,
        x_m=x_written,
        force_n=f_written,
        static_force_n=static_force_n(damper),
    )
