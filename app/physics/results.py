"""Typed results of a solve: per-step arrays (units in their names) and the derived summary."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, TypedDict

import numpy as np

from . import kernel
from .arrays import AnyArray, FloatArray
from .motion import MotionArrays
from .packing import (
    A_FLOW,
    BASE_VALVE,
    CIRCUIT_BASE,
    CIRCUIT_SIZE,
    COMPLIANT,
    LEAK_C,
    LEAK_P,
    PASS_K_TURB,
    PASS_R_LAM,
    STATIC_FORCE_REF,
    TWIN,
    VAPOUR,
)
from .parameters import AdjusterSettings, DamperParameters, Effects
from .solver import BatchSolution

# Output name -> kernel column, in the order of the JSON/CSV contract.
STEP_COLUMNS: dict[str, int] = {
    "force_n": kernel.O_FORCE,
    "force_net_n": kernel.O_FORCE_NET,
    "p_compression_pa": kernel.O_P_C,
    "p_rebound_pa": kernel.O_P_R,
    "p_gas_pa": kernel.O_P_GAS,
    "p_valve_pa": kernel.O_P_V,
    "p_passage_pa": kernel.O_P_T,
    "q_valve_m3_s": kernel.O_Q_V,
    "q_bleed_m3_s": kernel.O_Q_B,
    "q_leak_m3_s": kernel.O_Q_LEAK,
    "lift_m": kernel.O_LIFT,
    "valve_open": kernel.O_OPEN,
    "cavitation": kernel.O_CAVITATION,
    "iterations": kernel.O_ITERATIONS,
    # Beyond the CLI contract: PHYSICS.md's Q_total and final residual, and two diagnostics.
    "q_total_m3_s": kernel.O_Q_TOTAL,
    "residual_m3_s": kernel.O_RESIDUAL,
    "passage_pressure_drop_pa": kernel.O_DP_PASSAGE,
    "cavitation_margin_pa": kernel.O_MARGIN,
    # Chamber states (docs/physics.md 12.8-12.9): oil volumes from the geometry, the rebound chamber's
    # vapour volume (cavitation 'vapour') and its oil's effective bulk modulus (0 = incompressible).
    "volume_compression_m3": kernel.O_VOLUME_C,
    "volume_rebound_m3": kernel.O_VOLUME_R,
    "vapour_volume_m3": kernel.O_VAPOUR,
    "bulk_modulus_pa": kernel.O_BULK,
}
BASE_VALVE_COLUMNS: dict[str, int] = {
    "q_base_m3_s": kernel.O_Q_BASE,
    "q_base_valve_m3_s": kernel.O_Q_V_BASE,
    "q_base_bleed_m3_s": kernel.O_Q_B_BASE,
    "base_lift_m": kernel.O_BASE_LIFT,
    "p_base_valve_pa": kernel.O_P_V_BASE,
    "base_pressure_drop_pa": kernel.O_DP_BASE,
    "base_iterations": kernel.O_BASE_ITERATIONS,
}
"""The per-step arrays of a twin_tube_base_valve's base (docs/physics.md 17), after the kernel's
columns, absent for every other layout: the flow through the base (+ = compression chamber to
reservoir) and its valve's and bleed's shares [m^3/s], the base valve's lift [m], the node between
its orifice and valve [Pa gauge], the drop across the base along its flow [Pa] and the base
solve's iterations [-]. ``p_valve_pa`` and ``p_passage_pa`` stay the piston circuit's."""
OTHER_CIRCUIT_COLUMN = "q_other_circuit_m3_s"
"""The per-step array of a compressible twin tube (docs/physics.md 12.8): the flow through the circuit
that is not the active one [m^3/s, + = compression], nonzero for a few steps after a reversal, when
both chambers drain at once; after the kernel's columns, absent for every other layout."""


def layout_columns(row: FloatArray) -> dict[str, int]:
    """The per-step outputs a configuration of packed row ``row`` has beyond :data:`STEP_COLUMNS`,
    by name and kernel column: a base valve's (:data:`BASE_VALVE_COLUMNS`), a compressible twin
    tube's other circuit (:data:`OTHER_CIRCUIT_COLUMN`); none for every other layout."""
    columns: dict[str, int] = dict(BASE_VALVE_COLUMNS) if row[BASE_VALVE] > 0.5 else {}
    if row[COMPLIANT] > 0.5 and row[TWIN] > 0.5:
        columns[OTHER_CIRCUIT_COLUMN] = kernel.O_Q_OTHER
    return columns


TEMPERATURE_COLUMN = "temperature_k"
"""The per-step array of a run with effects.temperature: the temperature each step was solved at [K]
(a series' window mean, docs/physics.md 12.5); after the kernel's columns, absent with the law off."""
BOOL_COLUMNS = ("valve_open", "cavitation")
INT_COLUMNS = ("iterations",)
MOTION_COLUMNS = ("t_s", "x_m", "v_m_s", "a_m_s2")


def knee_velocity_m_s(row: FloatArray, direction: str) -> float:
    """Piston speed at which the valve of ``direction`` cracks open, quasi-static [m/s]: with
    ``effects.preload_spread`` the first part of its seat to lift, at F_p - D (docs/physics.md 12.11).

    At the crack point the bleed carries Q_b = C_b sqrt(F_p / A_v) and the volume balance gives
    |v| = (Q_b + Q_s + LEAK_P dP) / (A_flow - LEAK_C), dP including the viscous passage drop and
    Q_s the seat leak at the crack drop (``effects.seat_leakage``, docs/physics.md 12.4; else 0).
    """
    b = CIRCUIT_BASE + (0 if direction == "compression" else CIRCUIT_SIZE)
    q_crack = kernel.crack_flow(row, b)
    q, _, drop, _, _, _, _, _ = kernel.circuit_state(row, b, kernel.CLOSED, q_crack)
    dp, _ = kernel.passage_drop(row, q, 0.0, 1.0, False)
    return float((q + row[LEAK_P] * (drop + dp)) / (row[b + A_FLOW] - row[LEAK_C]))


class Summary(TypedDict):
    """Summary of one configuration over one motion, in the order of the JSON/CSV contract.

    None where a figure does not exist: a peak force or valve-open fraction of a direction the
    motion never moves in, the mean power of a motion of no duration.
    """

    peak_compression_force_n: float | None
    peak_rebound_force_n: float | None
    knee_velocity_compression_m_s: float
    knee_velocity_rebound_m_s: float
    energy_per_cycle_j: float
    mean_power_w: float | None
    max_iterations: int
    mean_iterations: float
    max_residual_relative: float
    min_cavitation_margin_pa: float
    cavitation_steps: int
    compression_valve_open_fraction: float | None
    rebound_valve_open_fraction: float | None
    max_lift_compression_m: float
    max_lift_rebound_m: float
    max_passage_pressure_drop_pa: float
    max_passage_reynolds: float
    static_force_n: float
    max_vapour_volume_m3: float
    solve_time_s: float
    warnings: list[str]


class SimulationSummary(Summary):
    """A :class:`Summary` with the damping slopes of a solve whose per-step outputs were kept
    [N s/m]; None where fewer than three steps, or steps of one velocity, fall in the range."""

    low_speed_slope_compression_n_s_m: float | None
    high_speed_slope_compression_n_s_m: float | None
    low_speed_slope_rebound_n_s_m: float | None
    high_speed_slope_rebound_n_s_m: float | None
    hysteresis_loop_area_w: float | None
    pressure_lag_s: float | None


def summary_from_row(
    summary_row: FloatArray, coefficients: FloatArray, motion: MotionArrays, solve_time_s: float
) -> Summary:
    """Summary of one configuration from the kernel's accumulated summary row."""
    duration = float(motion.t_s[-1] - motion.t_s[0])
    if motion.periodic:
        duration = duration * motion.steps / max(motion.steps - 1, 1)
    work = float(summary_row[kernel.S_WORK])
    energy = work / motion.cycles
    peak_c = float(summary_row[kernel.S_PEAK_COMP])
    peak_r = float(summary_row[kernel.S_PEAK_REB])
    return {
        "peak_compression_force_n": peak_c if math.isfinite(peak_c) else None,
        "peak_rebound_force_n": peak_r if math.isfinite(peak_r) else None,
        "knee_velocity_compression_m_s": knee_velocity_m_s(coefficients, "compression"),
        "knee_velocity_rebound_m_s": knee_velocity_m_s(coefficients, "rebound"),
        "energy_per_cycle_j": energy,
        "mean_power_w": work / duration if duration > 0 else None,
        "max_iterations": int(summary_row[kernel.S_MAX_ITER]),
        "mean_iterations": float(summary_row[kernel.S_SUM_ITER]) / motion.steps,
        "max_residual_relative": float(summary_row[kernel.S_MAX_RESIDUAL_REL]),
        "min_cavitation_margin_pa": float(summary_row[kernel.S_MIN_MARGIN]),
        "cavitation_steps": int(summary_row[kernel.S_CAV_STEPS]),
        "compression_valve_open_fraction": _fraction(summary_row, kernel.S_OPEN_COMP, kernel.S_STEPS_COMP),
        "rebound_valve_open_fraction": _fraction(summary_row, kernel.S_OPEN_REB, kernel.S_STEPS_REB),
        "max_lift_compression_m": float(summary_row[kernel.S_MAX_LIFT_COMP]),
        "max_lift_rebound_m": float(summary_row[kernel.S_MAX_LIFT_REB]),
        "max_passage_pressure_drop_pa": float(summary_row[kernel.S_MAX_DP_PASSAGE]),
        "max_passage_reynolds": float(summary_row[kernel.S_MAX_RE]),
        "static_force_n": float(coefficients[STATIC_FORCE_REF]),
        "max_vapour_volume_m3": float(summary_row[kernel.S_MAX_VAPOUR]),
        "solve_time_s": solve_time_s,
        "warnings": _warnings(summary_row, coefficients),
    }


LAMINAR_REYNOLDS_LIMIT = 2300.0
"""Upper Reynolds number of laminar pipe flow (thesis 4.4)."""


def _warnings(summary_row: FloatArray, coefficients: FloatArray) -> list[str]:
    """Plain-language notes on results a user should not take at face value."""
    notes = []
    reynolds = float(summary_row[kernel.S_MAX_RE])
    laminar_only = coefficients[PASS_R_LAM] > 0.0 and coefficients[PASS_K_TURB] == 0.0
    if laminar_only and reynolds > LAMINAR_REYNOLDS_LIMIT:
        notes.append(
            f"passage Reynolds number reaches {reynolds:.0f} > {LAMINAR_REYNOLDS_LIMIT:.0f}: the thesis passage "
            "law (eq 4.44) assumes laminar flow; passage.model 'annulus' switches to a turbulent friction factor"
        )
    cavitating = int(summary_row[kernel.S_CAV_STEPS])
    if cavitating and coefficients[VAPOUR] > 0.5:
        notes.append(
            f"{cavitating} step(s) with the rebound chamber at the vapour pressure (a vapour volume of up to "
            f"{float(summary_row[kernel.S_MAX_VAPOUR]):.3g} m^3): force is lost there until the flow refills it"
        )
    elif cavitating:
        notes.append(
            f"{cavitating} step(s) below the vapour pressure: the model flags cavitation but does not model "
            "it, so forces there are optimistic"
        )
    return notes


def _fraction(summary_row: FloatArray, count: int, total: int) -> float | None:
    steps = summary_row[total]
    return float(summary_row[count] / steps) if steps else None


@dataclass(frozen=True)
class SimulationResult:
    """One configuration over one motion. Arrays are per step; flows and velocities are signed
    (+ = compression direction); pressures are gauge [Pa]; valve quantities are those of the
    circuit active in that step."""

    damper: DamperParameters
    settings: AdjusterSettings
    effects: Effects
    motion: MotionArrays
    arrays: dict[str, AnyArray]
    summary: SimulationSummary
    static_force_n: float
    coefficients: FloatArray = field(repr=False)

    @classmethod
    def from_solution(
        cls,
        damper: DamperParameters,
        settings: AdjusterSettings,
        effects: Effects,
        row: FloatArray,
        motion: MotionArrays,
        solution: BatchSolution,
        temperature_k: FloatArray | None = None,
    ) -> SimulationResult:
        """The result of configuration ``row`` (its packed coefficients) from the first row of a
        solve that kept its per-step outputs (else ValueError). ``temperature_k``, the temperature
        each step was solved at [K] with ``effects.temperature``, becomes the array of that name
        (none without the law, so that the thesis model's outputs stay as they were)."""
        steps = solution.stored_steps()[0]
        arrays: dict[str, AnyArray] = {name: getattr(motion, name) for name in MOTION_COLUMNS}
        for name, column in STEP_COLUMNS.items():
            values: AnyArray = steps[:, column]
            if name in BOOL_COLUMNS:
                values = values > 0.5
            elif name in INT_COLUMNS:
                values = values.astype(np.int64)
            arrays[name] = values
        for name, column in layout_columns(row).items():
            layout_values: AnyArray = steps[:, column]
            arrays[name] = layout_values.astype(np.int64) if name == "base_iterations" else layout_values
        if temperature_k is not None:
            arrays[TEMPERATURE_COLUMN] = temperature_k
        summary = summary_from_row(solution.summary[0], row, motion, solution.solve_time_s)
        with_slopes = _with_slopes(arrays, summary)
        return cls(damper, settings, effects, motion, arrays, with_slopes, float(row[STATIC_FORCE_REF]), row)

    def __getattr__(self, name: str) -> AnyArray:
        arrays: dict[str, AnyArray] = self.__dict__["arrays"]
        try:
            return arrays[name]
        except KeyError:
            raise AttributeError(name) from None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: every array as a list, plus the summary."""
        data: dict[str, Any] = {name: values.tolist() for name, values in self.arrays.items()}
        data["summary"] = dict(self.summary)
        return data


def _with_slopes(arrays: dict[str, AnyArray], summary: Summary) -> SimulationSummary:
    """The summary and the low- and high-speed damping slopes per direction [N s/m]:
    least-squares lines of force_net against velocity below and above the knee velocity."""
    v, f = arrays["v_m_s"], arrays["force_net_n"]
    low_c, high_c = _slopes(v, f, 1.0, summary["knee_velocity_compression_m_s"])
    low_r, high_r = _slopes(v, f, -1.0, summary["knee_velocity_rebound_m_s"])
    return SimulationSummary(
        **summary,
        low_speed_slope_compression_n_s_m=low_c,
        high_speed_slope_compression_n_s_m=high_c,
        low_speed_slope_rebound_n_s_m=low_r,
        high_speed_slope_rebound_n_s_m=high_r,
        hysteresis_loop_area_w=hysteresis_loop_area_w(arrays),
        pressure_lag_s=pressure_lag_s(arrays),
    )


def hysteresis_loop_area_w(arrays: dict[str, AnyArray]) -> float | None:
    """Area enclosed by the force-velocity loop, per cycle [W = N m/s]: |closed sum of F dv| over
    the steps (the shoelace formula on force_net_n against v_m_s, last step joined to the first),
    divided by the reversals / 2. It holds the gas spring's loop too (force follows x, which lags v
    by a quarter period), so compare runs, not zero. None with fewer than two reversals."""
    v, f = np.asarray(arrays["v_m_s"]), np.asarray(arrays["force_net_n"])
    cycles = _reversals(v).size / 2.0
    if cycles < 1.0:
        return None
    dv = np.roll(v, -1) - v
    mean_f = 0.5 * (f + np.roll(f, -1))
    return float(abs(np.sum(mean_f * dv)) / cycles)


def pressure_lag_s(arrays: dict[str, AnyArray]) -> float | None:
    """Mean delay from each zero crossing of the velocity to the next zero crossing of the pressure
    difference across the piston, P_c - P_r [s]; crossings by linear interpolation between the
    samples either side, so a lag shorter than a step still shows. About 0 for the incompressible
    model, where the pressure difference changes sign with the velocity. None without a reversal."""
    t, v = np.asarray(arrays["t_s"]), np.asarray(arrays["v_m_s"])
    dp = np.asarray(arrays["p_compression_pa"]) - np.asarray(arrays["p_rebound_pa"])
    v_cross, dp_cross = _crossings(t, v), _crossings(t, dp)
    step = float(np.median(np.diff(t))) if t.size > 1 else 0.0
    lags = [float(later[0] - when) for when in v_cross if (later := dp_cross[dp_cross >= when - step]).size]
    return float(np.mean(lags)) if lags else None


def _crossings(t: FloatArray, y: FloatArray) -> FloatArray:
    """Times at which ``y`` changes sign [s], interpolated linearly between the nonzero samples
    either side of each change (samples at exactly 0 skipped)."""
    nonzero = np.flatnonzero(y != 0.0)
    i, j = nonzero[:-1], nonzero[1:]
    change = np.sign(y[i]) != np.sign(y[j])
    i, j = i[change], j[change]
    crossing: FloatArray = t[i] + (t[j] - t[i]) * y[i] / (y[i] - y[j])
    return crossing


def _reversals(v: FloatArray) -> AnyArray:
    """Index of the first step after each sign change of the velocity (zeros skipped)."""
    moving = np.flatnonzero(v != 0.0)
    signs = np.sign(v[moving])
    first_after: AnyArray = moving[1:][signs[1:] != signs[:-1]]
    return first_after


def _slopes(v: FloatArray, f: FloatArray, sign: float, knee: float) -> tuple[float | None, float | None]:
    """(low-speed, high-speed) slope of one direction (``sign`` +1 compression, -1 rebound)."""
    speed = sign * v
    low = (speed > 0.05 * knee) & (speed < 0.95 * knee)
    high = speed > 1.05 * knee
    return _fit_slope(v[low], f[low]), _fit_slope(v[high], f[high])


def _fit_slope(v: FloatArray, f: FloatArray) -> float | None:
    # Velocities bunched at one speed (a constant-velocity run's plateau in the band) give no
    # slope, only the noise of the filtered velocity: none below 1 % of their mean speed.
    if v.size < 3 or np.ptp(v) <= 0.01 * float(np.mean(np.abs(v))):
        return None
    return float(np.polyfit(v, f, 1)[0])
