"""Where the pressure goes: the pressure-drop budget and flow split of every step (docs/physics.md 15).

Read from the per-step outputs a solve already wrote (:data:`.results.STEP_COLUMNS`) and the
damper's packed coefficient row, never by solving a step again. The nodes are those of
``kernel.fill_outputs`` (docs/physics.md section 3), upstream to downstream:

| case | path |
|---|---|
| monotube, both strokes | P_up -> orifice -> P_v -> valve gap / bleed -> P_t -> check -> P_down |
| twin tube, compression | P_up = P_c -> orifice -> P_v -> valve gap / bleed -> P_t -> passage -> check -> P_r |
| twin tube, rebound | P_up = P_r -> passage -> P_t -> orifice -> P_v -> valve gap / bleed -> check -> P_c |
| twin tube with base valve | the piston as a monotube's; the base P_c -> orifice -> P_vb -> valve gap / bleed -> P_k in compression, P_k -> check -> P_c in rebound (:class:`BaseBudget`) |

In series topology (thesis eq 4.15, the Cane Creek) the bleed runs from P_v beside the valve gap;
in parallel topology (eq 4.14) from the valving's inlet beside the orifice and the valve gap. The
leakage past the piston (eq 4.27) spans the whole piston, P_up - P_down. Every drop is counted in
the stroke's direction (the pressure upstream of the element minus the one downstream of it,
positive while the flow runs with the stroke), as ``passage_pressure_drop_pa`` is; every flow is
signed as the outputs' are (+ = compression). The check valve is the refill check valve of the
thesis (section 2.2) through which the flow leaves into the downstream chamber of a twin tube: ideal
(a drop of 0) unless the circuit has a ``refill_check_valve`` with a cracking pressure
(:func:`check_valve_drop_pa`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from . import kernel
from .arrays import AnyArray, FloatArray
from .motion import MotionArrays
from .packing import (
    BASE_CIRCUIT,
    BASE_SEAT,
    BASE_VALVE,
    C_B,
    C_O,
    CIRCUIT_BASE,
    CIRCUIT_SIZE,
    COMPLIANT,
    GAS_INERTIA,
    PASS_INERTANCE,
    PASS_K_TURB,
    PASS_R_LAM,
    SEAT_BASE,
    TOPOLOGY,
    TWIN,
)
from .results import OTHER_CIRCUIT_COLUMN

if TYPE_CHECKING:
    from .parameters import DamperParameters
    from .results import SimulationResult

DROPS = ("orifice", "valve_gap", "bleed", "passage_viscous", "passage_inertia", "check_valve", "leakage")
"""The elements whose pressure drop the budget states, in the order of its columns."""

STACKED = ("orifice", "valve_gap", "passage_viscous", "passage_inertia", "check_valve")
"""The elements in series from chamber to chamber along the valve's path: their drops add up to the
piston's drop, so a figure stacks them (the bleed sits beside the valve gap, or beside the orifice
and the valve gap, and takes the same drop as they do together)."""

FLOWS = ("orifice", "valve", "bleed", "seat_leak", "leakage", "passage")
"""The flows of the budget [m^3/s], in the order of its columns."""

SPLIT = ("valve", "bleed", "seat_leak", "leakage")
"""The parallel ways the displaced flow A_flow |v| takes past the piston: their flows add up to it."""


def drop_column(element: str) -> str:
    """Per-step output name of an element's drop [Pa], e.g. ``orifice_pressure_drop_pa``."""
    return f"{element}_pressure_drop_pa"


def fraction_column(element: str) -> str:
    """Per-step output name of an element's share of the piston's drop [-]."""
    return f"{element}_drop_fraction"


def flow_column(element: str) -> str:
    """Per-step output name of the flow through an element [m^3/s], e.g. ``q_orifice_m3_s``."""
    return f"q_{element}_m3_s"


PISTON_DROP = "piston_pressure_drop_pa"
"""Per-step output name of the chamber-to-chamber drop P_up - P_down [Pa]."""

NEW_FLOWS = ("orifice", "seat_leak", "passage")
"""Flows the solve's outputs do not carry already (``q_valve_m3_s`` ... do)."""

DISCHARGE_ELEMENTS = ("bleed", "orifice")
"""The orifices whose effective discharge coefficient a run states (docs/physics.md 12.3, 15)."""


def discharge_column(element: str) -> str:
    """Per-step output name of an orifice's effective discharge coefficient [-]."""
    return f"{element}_discharge_coefficient"


BASE_DROPS = ("base_orifice", "base_valve_gap", "base_bleed", "base_check_valve")
"""The base's elements of a twin_tube_base_valve (docs/physics.md 17), between the compression
chamber and the reservoir: P_c -> orifice -> P_vb -> valve gap / bleed -> P_k in compression, the
refill check valve P_k -> P_c in rebound."""

BASE_NEW_FLOWS = ("base_orifice", "base_seat_leak")
"""The base's flows its outputs do not carry already (``q_base_m3_s`` ... do)."""

BASE_BUDGET_COLUMNS: tuple[str, ...] = (
    *(drop_column(e) for e in BASE_DROPS),
    *(flow_column(e) for e in BASE_NEW_FLOWS),
)
"""A twin_tube_base_valve's budget columns, after :data:`STEP_BUDGET_COLUMNS` (absent otherwise)."""

STEP_BUDGET_COLUMNS: tuple[str, ...] = (
    PISTON_DROP,
    *(drop_column(e) for e in DROPS),
    *(fraction_column(e) for e in (*STACKED, "bleed")),
    *(flow_column(e) for e in NEW_FLOWS),
    *(discharge_column(e) for e in DISCHARGE_ELEMENTS),
)
"""The budget's per-step columns, appended after a result's own (JSON arrays, CSV)."""


@dataclass(frozen=True)
class StepBudget:
    """The pressure-drop budget and flow split of every step of one solve.

    ``direction`` is +1 where the compression circuit is active and -1 for the rebound circuit;
    ``drops_pa`` maps each of :data:`DROPS` to its drop in the stroke's direction [Pa];
    ``flows_m3_s`` each of :data:`FLOWS` to its flow, + = compression [m^3/s]; ``piston_drop_pa``
    is P_up - P_down [Pa]; ``series`` is True where the active circuit has series topology.
    """

    direction: FloatArray
    series: AnyArray
    piston_drop_pa: FloatArray
    drops_pa: dict[str, FloatArray]
    flows_m3_s: dict[str, FloatArray]
    base: BaseBudget | None = None

    def fraction(self, element: str) -> FloatArray:
        """Share of the piston's drop the element takes [-]; NaN where the piston sees no drop."""
        piston = self.piston_drop_pa
        with np.errstate(divide="ignore", invalid="ignore"):
            share: FloatArray = np.where(piston != 0.0, self.drops_pa[element] / piston, np.nan)
        return share

    def path_closures_pa(self) -> dict[str, FloatArray]:
        """Piston drop minus the sum of the drops along each path from chamber to chamber [Pa]:
        ``valve`` (orifice, valve gap, passage, check valve), ``bleed`` (series: orifice, bleed,
        passage, check valve; parallel: bleed, passage, check valve) and ``leakage``. Zero to
        round-off when the nodes are right."""
        d = self.drops_pa
        after = d["passage_viscous"] + d["passage_inertia"] + d["check_valve"]
        bleed_path = np.where(self.series, d["orifice"] + d["bleed"], d["bleed"]) + after
        closures = {
            "valve": self.piston_drop_pa - (d["orifice"] + d["valve_gap"] + after),
            "bleed": self.piston_drop_pa - bleed_path,
            "leakage": self.piston_drop_pa - d["leakage"],
        }
        if self.base is not None:
            closures.update(self.base.path_closures_pa())
        return closures

    def arrays(self) -> dict[str, FloatArray]:
        """The per-step columns of :data:`STEP_BUDGET_COLUMNS`, by name."""
        out: dict[str, FloatArray] = {PISTON_DROP: self.piston_drop_pa}
        out.update({drop_column(e): self.drops_pa[e] for e in DROPS})
        out.update({fraction_column(e): self.fraction(e) for e in (*STACKED, "bleed")})
        out.update({flow_column(e): self.flows_m3_s[e] for e in NEW_FLOWS})
        if self.base is not None:
            out.update({drop_column(e): self.base.drops_pa[e] for e in BASE_DROPS})
            out.update({flow_column(e): self.base.flows_m3_s[e] for e in BASE_NEW_FLOWS})
        return out


@dataclass(frozen=True)
class BaseBudget:
    """The base's part of the budget of a twin_tube_base_valve (docs/physics.md 17).

    ``base_drop_pa`` is the drop across the base along its flow, P_c - P_k in compression and
    P_k - P_c in rebound [Pa]; ``drops_pa`` maps each of :data:`BASE_DROPS` to its drop along the
    base's flow [Pa] (the valve's elements 0 in rebound, the check valve's 0 in compression);
    ``flows_m3_s`` maps ``base_orifice``, ``base_valve``, ``base_bleed``, ``base_seat_leak`` and
    ``base`` to their flows, + = compression chamber to reservoir [m^3/s]."""

    series: bool
    base_drop_pa: FloatArray
    drops_pa: dict[str, FloatArray]
    flows_m3_s: dict[str, FloatArray]

    def path_closures_pa(self) -> dict[str, FloatArray]:
        """The base's drop minus the sum along each of its paths [Pa]: ``base_valve`` (orifice,
        valve gap, check valve) and ``base_bleed`` (series: orifice, bleed; parallel: bleed; and the
        check valve). Zero to round-off when the nodes are right."""
        d = self.drops_pa
        bleed = d["base_orifice"] + d["base_bleed"] if self.series else d["base_bleed"]
        return {
            "base_valve": self.base_drop_pa - (d["base_orifice"] + d["base_valve_gap"] + d["base_check_valve"]),
            "base_bleed": self.base_drop_pa - (bleed + d["base_check_valve"]),
        }


def base_budget(arrays: Mapping[str, AnyArray], coefficients: FloatArray, direction: FloatArray) -> BaseBudget | None:
    """The base's budget of every step (None for a layout without a base valve, or outputs that do
    not carry the base's columns), from the base's outputs (:data:`.results.BASE_VALVE_COLUMNS`)
    and the chamber pressure, ``direction`` +1 in compression, -1 in rebound.

    In compression the nodes are P_c -> orifice -> P_vb -> valve gap (and, in series, the bleed
    beside it) -> P_k; in parallel the bleed runs from P_c to P_k. The reservoir's P_k is P_c less
    the base's drop; the seat leak of the base (``effects.seat_leakage``) is G (P_vb - P_k). In
    rebound the refill check valve takes the whole drop."""
    if coefficients[BASE_VALVE] <= 0.5 or "base_pressure_drop_pa" not in arrays:
        return None
    p_c = np.asarray(arrays["p_compression_pa"], dtype=float)
    p_vb = np.asarray(arrays["p_base_valve_pa"], dtype=float)
    drop = np.asarray(arrays["base_pressure_drop_pa"], dtype=float)
    q_v = np.asarray(arrays["q_base_valve_m3_s"], dtype=float)
    q_b = np.asarray(arrays["q_base_bleed_m3_s"], dtype=float)
    compression = direction > 0.0
    series = bool(coefficients[BASE_CIRCUIT + TOPOLOGY] < 0.5)
    zero = np.zeros_like(drop)
    p_k = np.where(compression, p_c - drop, p_c + drop)
    gap = np.where(compression, p_vb - p_k, zero)
    orifice = np.where(compression, p_c - p_vb, zero)
    q_seat = coefficients[BASE_SEAT] * gap
    drops = {
        "base_orifice": orifice,
        "base_valve_gap": gap,
        "base_bleed": gap if series else np.where(compression, drop, zero),
        "base_check_valve": np.where(compression, zero, drop),
    }
    flows = {
        "base_orifice": q_v + q_b + q_seat if series else q_v + q_seat,
        "base_valve": q_v,
        "base_bleed": q_b,
        "base_seat_leak": q_seat,
        "base": np.asarray(arrays["q_base_m3_s"], dtype=float),
    }
    return BaseBudget(series, drop, drops, flows)


def check_valve_drop_pa(coefficients: FloatArray, direction: FloatArray, speed_m_s: FloatArray) -> FloatArray:
    """Drop across the refill check valve between the gas junction the valving empties into and
    the chamber that refills [Pa]: P_crack + (Q / C)^2 of a twin tube's ``refill_check_valve``
    (docs/physics.md 14.5, ``kernel.refill_check_drop``), 0 for the thesis's ideal valves and for
    a monotube.

    Parameters
    ----------
    coefficients : ndarray
        The configuration's packed row (:func:`.packing.pack`).
    direction : ndarray
        +1 compression, -1 rebound, per step [-].
    speed_m_s : ndarray
        Rod speed |v| per step [m/s].
    """
    drops: FloatArray = kernel.refill_check_drops(
        np.ascontiguousarray(coefficients, dtype=float),
        np.ascontiguousarray(direction, dtype=float),
        np.ascontiguousarray(speed_m_s, dtype=float),
    )
    return drops


def passage_viscous_drop_pa(coefficients: FloatArray, flow_m3_s: FloatArray) -> FloatArray:
    """The viscous part of the passage drop at flow Q, signed with Q [Pa]: laminar R |Q| (thesis
    eq 4.44, or the thin-annulus law), or Blasius K |Q|^1.75 where that is larger (annulus), the
    law of ``kernel.passage_drop`` (docs/physics.md section 2, "Passage viscous loss")."""
    r_lam, k_turb = float(coefficients[PASS_R_LAM]), float(coefficients[PASS_K_TURB])
    aq = np.abs(flow_m3_s)
    viscous = r_lam * aq
    if k_turb > 0.0:
        viscous = np.maximum(viscous, k_turb * aq**1.75)
    signed: FloatArray = np.where(flow_m3_s >= 0.0, viscous, -viscous)
    return signed


def step_budget(arrays: Mapping[str, AnyArray], coefficients: FloatArray) -> StepBudget:
    """The budget of every step of a solve from its per-step outputs and packed row.

    Parameters
    ----------
    arrays : mapping of str to ndarray
        Per-step outputs by the names of :data:`.results.STEP_COLUMNS` (and ``v_m_s``): chamber
        and node pressures [Pa gauge], flows [m^3/s, + = compression], the passage drop [Pa].
    coefficients : ndarray
        The configuration's packed row (:func:`.packing.pack`, ``SimulationResult.coefficients``).

    Returns
    -------
    StepBudget
        Drops [Pa], flows [m^3/s] and the active direction of every step.

    Notes
    -----
    The direction is that of the velocity; at v = 0 the kernel keeps the circuit the previous
    step's passage flow runs in (compression from rest), and so does this. The seat leak Q_s =
    G (P_v - P_out) (docs/physics.md 12.4) is the one flow the outputs do not carry; the orifice
    carries Q_v + Q_b + Q_s in series, Q_v + Q_s in parallel, and the passage Q_v + Q_b + Q_s.
    """
    v = np.asarray(arrays["v_m_s"], dtype=float)
    p_c = np.asarray(arrays["p_compression_pa"], dtype=float)
    p_r = np.asarray(arrays["p_rebound_pa"], dtype=float)
    p_v = np.asarray(arrays["p_valve_pa"], dtype=float)
    p_t = np.asarray(arrays["p_passage_pa"], dtype=float)
    q_v = np.asarray(arrays["q_valve_m3_s"], dtype=float)
    q_b = np.asarray(arrays["q_bleed_m3_s"], dtype=float)
    q_leak = np.asarray(arrays["q_leak_m3_s"], dtype=float)
    passage = np.asarray(arrays["passage_pressure_drop_pa"], dtype=float)
    twin = coefficients[TWIN] > 0.5
    circuits = (CIRCUIT_BASE, CIRCUIT_BASE + CIRCUIT_SIZE)
    topology = np.array([coefficients[b + TOPOLOGY] for b in circuits])
    seat = np.array([coefficients[SEAT_BASE + i] for i in range(2)])

    direction = np.sign(v)
    if coefficients[COMPLIANT] > 0.5:
        # With a chamber pressure as a state the flow may run through the other direction's circuit
        # after a reversal (docs/physics.md 12.8): the active circuit is the flow's, as the kernel's.
        flowing = np.sign(q_v + q_b)
        direction = np.where(flowing != 0.0, flowing, direction)
    if not np.all(direction):
        _fill_rest_directions(direction, q_v, q_b, p_c, p_v, p_t, twin, seat)
    compression = direction > 0.0
    circuit = np.where(compression, 0, 1)
    series = topology[circuit] < 0.5
    p_up = np.where(compression, p_c, p_r)
    p_down = np.where(compression, p_r, p_c)
    upstream_passage = twin & ~compression  # twin tube rebound: passage before the valving
    p_in = np.where(upstream_passage, p_t, p_up)
    p_out = np.where(upstream_passage, p_down, p_t)  # the check valve, ideal, follows
    gap = p_v - p_out
    q_seat = direction * seat[circuit] * gap if np.any(seat > 0.0) else np.zeros_like(v)
    circuit_flow = q_v + q_b + q_seat
    compliant_twin = twin and coefficients[COMPLIANT] > 0.5
    reservoir = reservoir_pa(arrays, coefficients) if compliant_twin else np.zeros_like(v)
    if compliant_twin:
        # Both chambers are states (docs/physics.md 12.8): the one refilling sits below the reservoir
        # by what its check valve takes, at the flow its own balance asks for.
        check = reservoir - p_down
    else:
        check = check_valve_drop_pa(coefficients, direction, np.abs(v))
    viscous, inertia = _passage_parts(coefficients, passage, direction * circuit_flow)
    drops = {
        "orifice": p_in - p_v,
        "valve_gap": gap - np.where(upstream_passage, check, 0.0),
        "bleed": np.where(series, gap, p_in - p_out) - np.where(upstream_passage, check, 0.0),
        "passage_viscous": viscous,
        "passage_inertia": inertia,
        "check_valve": check,
        "leakage": p_up - p_down,
    }
    flows = {
        "orifice": np.where(series, circuit_flow, q_v + q_seat),
        "valve": q_v,
        "bleed": q_b,
        "seat_leak": q_seat,
        "leakage": q_leak,
        "passage": circuit_flow if twin else np.zeros_like(v),
    }
    two_paths = None
    if compliant_twin:
        # Just after a reversal both circuits of a compressible twin tube can carry flow at once,
        # each chamber draining through its own, or a passage column coasting out through the old
        # one; or neither, both chambers shut between their cracking check valves and the
        # reservoir. The budget follows one flowing path, so such a step has none.
        shut = (q_v + q_b == 0.0) & (np.abs(p_up - reservoir) > 1e-9 * np.abs(p_up))
        two_paths = _both_circuits_flowing(arrays, reservoir) | shut
    if two_paths is not None and np.any(two_paths):
        for table in (drops, flows):
            for name in table:
                if name != "leakage":
                    table[name] = np.where(two_paths, np.nan, table[name])
    return StepBudget(direction, series, p_up - p_down, drops, flows, base_budget(arrays, coefficients, direction))


def reservoir_pa(arrays: Mapping[str, AnyArray], coefficients: FloatArray) -> FloatArray:
    """The reservoir a compressible twin tube's chambers drain into and refill from, per step [Pa
    gauge]: the gas with its floating piston's inertia (eqs 4.31 and 4.34; docs/physics.md 12.8)."""
    reservoir: FloatArray = np.asarray(arrays["p_gas_pa"], dtype=float) + coefficients[GAS_INERTIA] * np.asarray(
        arrays["a_m_s2"], dtype=float
    )
    return reservoir


def _both_circuits_flowing(arrays: Mapping[str, AnyArray], reservoir: FloatArray) -> FloatArray:
    """Steps at which both circuits of a compressible twin tube carry flow (docs/physics.md 12.8):
    the other circuit's flow output is not zero, or, for outputs without it, both chambers sit above
    the reservoir (by more than 1e-9 of the pressure, the outputs' round-off)."""
    other = arrays.get(OTHER_CIRCUIT_COLUMN)
    if other is not None:
        flowing: FloatArray = np.asarray(other, dtype=float) != 0.0
        return flowing
    p_c = np.asarray(arrays["p_compression_pa"], dtype=float)
    p_r = np.asarray(arrays["p_rebound_pa"], dtype=float)
    margin = 1e-9 * np.maximum(np.abs(p_c), np.abs(p_r))
    both: FloatArray = (p_c > reservoir + margin) & (p_r > reservoir + margin)
    return both


def _passage_parts(
    coefficients: FloatArray, passage_drop_pa: FloatArray, stroke_flow_m3_s: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """(viscous, inertia) parts of the kernel's passage drop [Pa], in the stroke's direction.

    The viscous law is evaluated at the step's flow; inertia (rho L / A) dQ/dt (eqs 4.37-4.38)
    is the rest, since its backward difference needs the previous step of the kernel's own march.
    With one of the two switched off (zero coefficient) the other is the whole drop, exactly."""
    zero = np.zeros_like(passage_drop_pa)
    if coefficients[PASS_INERTANCE] == 0.0:
        return passage_drop_pa, zero
    if coefficients[PASS_R_LAM] == 0.0 and coefficients[PASS_K_TURB] == 0.0:
        return zero, passage_drop_pa
    viscous = passage_viscous_drop_pa(coefficients, stroke_flow_m3_s)
    return viscous, passage_drop_pa - viscous


def _fill_rest_directions(
    direction: FloatArray,
    q_v: FloatArray,
    q_b: FloatArray,
    p_c: FloatArray,
    p_v: FloatArray,
    p_t: FloatArray,
    twin: bool,
    seat: FloatArray,
) -> None:
    """Directions of the steps at rest, in place: the circuit the previous step's passage flow
    runs in, compression at the first step (``kernel.march``)."""
    for k in np.flatnonzero(direction == 0.0):
        if k == 0:
            direction[k] = 1.0
            continue
        d = direction[k - 1]
        i = 0 if d > 0.0 else 1
        p_out = p_c[k - 1] if (twin and d < 0.0) else p_t[k - 1]
        flow = q_v[k - 1] + q_b[k - 1] + d * seat[i] * (p_v[k - 1] - p_out)
        direction[k] = 1.0 if flow >= 0.0 else -1.0


# ---------------------------------------------------------------- at the peak velocities


def peak_steps(motion: MotionArrays) -> dict[str, int | None]:
    """The step of peak |v| of each direction (None if the motion never moves that way).

    A periodic motion is read in its last cycle, as the peak-velocity diagram is, so that the
    passage flow carried over by inertia has settled (the march starts from steady flow)."""
    v = np.asarray(motion.v_m_s, dtype=float)
    start = 0
    if motion.periodic and motion.cycles > 1:
        start = v.shape[0] - round(v.shape[0] / motion.cycles)
    window = v[start:]
    out: dict[str, int | None] = {"compression": None, "rebound": None}
    if window.size and window.max() > 0.0:
        out["compression"] = start + int(np.argmax(window))
    if window.size and window.min() < 0.0:
        out["rebound"] = start + int(np.argmin(window))
    return out


def sets_the_force(budget: StepBudget, k: int) -> str:
    """The element that takes the largest drop along the valve's path at step ``k``: ``orifice``,
    ``valve_gap`` (an open valve; ``bleed`` while it is closed, since then the bleed carries the
    flow at that drop), ``passage`` (viscous and inertia together) or ``check_valve``."""
    d = budget.drops_pa
    candidates = {
        "orifice": d["orifice"][k],
        "valve_gap": d["valve_gap"][k],
        "passage": d["passage_viscous"][k] + d["passage_inertia"][k],
        "check_valve": d["check_valve"][k],
    }
    name = max(candidates, key=lambda e: abs(float(candidates[e])))
    if name == "valve_gap" and budget.flows_m3_s["valve"][k] == 0.0:
        return "bleed"
    return name


def budget_point(budget: StepBudget, arrays: Mapping[str, AnyArray], k: int, step: int | None = None) -> dict[str, Any]:
    """The budget of row ``k`` as one JSON-ready object: its step of the run (``step``, default
    ``k``), speed, force, every drop [Pa] and share of the piston drop [-], every flow [m^3/s]
    and share of the displaced flow [-], and which element sets the force (:func:`sets_the_force`)."""
    v = float(arrays["v_m_s"][k])
    point: dict[str, Any] = {
        "step": int(k if step is None else step),
        "t_s": float(arrays["t_s"][k]),
        "velocity_m_s": v,
        "force_net_n": float(arrays["force_net_n"][k]),
        "valve_open": bool(arrays["lift_m"][k] > 0.0),
        "lift_m": float(arrays["lift_m"][k]),
        "sets_force": sets_the_force(budget, k),
        PISTON_DROP: float(budget.piston_drop_pa[k]),
    }
    piston = float(budget.piston_drop_pa[k])
    for element in DROPS:
        drop = float(budget.drops_pa[element][k])
        point[drop_column(element)] = drop
        point[fraction_column(element)] = drop / piston if piston != 0.0 else None
    if budget.base is not None:
        for element in BASE_DROPS:
            point[drop_column(element)] = float(budget.base.drops_pa[element][k])
        point[flow_column("base")] = float(budget.base.flows_m3_s["base"][k])
    passage = float(budget.drops_pa["passage_viscous"][k] + budget.drops_pa["passage_inertia"][k])
    point[fraction_column("passage")] = passage / piston if piston != 0.0 else None
    displaced = float(arrays["q_total_m3_s"][k])
    for element in FLOWS:
        point[flow_column(element)] = float(budget.flows_m3_s[element][k])
    point["q_total_m3_s"] = displaced
    for element in SPLIT:
        flow = float(budget.flows_m3_s[element][k])
        point[f"{element}_flow_fraction"] = flow / displaced if displaced != 0.0 else None
    return point


def peak_budget(
    budget: StepBudget, arrays: Mapping[str, AnyArray], motion: MotionArrays
) -> dict[str, list[dict[str, Any]]]:
    """The ``pressure_budget`` of one run: per direction a list of one :func:`budget_point`, at the
    step of peak |v| (:func:`peak_steps`), or an empty list if the run never moves that way."""
    return {
        direction: ([] if k is None else [budget_point(budget, arrays, k)])
        for direction, k in peak_steps(motion).items()
    }


def run_budget(result: SimulationResult) -> tuple[dict[str, FloatArray], dict[str, list[dict[str, Any]]]]:
    """(per-step columns of :data:`STEP_BUDGET_COLUMNS`, ``pressure_budget`` at the peak velocities)
    of one solved run, from its outputs and packed row alone."""
    budget = step_budget(result.arrays, result.coefficients)
    merged = budget.arrays() | effective_discharge_coefficients(budget, result.coefficients, result.damper)
    # The declared columns in their order, then a layout's own (the base valve's)
    columns = {name: merged[name] for name in STEP_BUDGET_COLUMNS}
    columns.update({name: values for name, values in merged.items() if name not in columns})
    return columns, peak_budget(budget, result.arrays, result.motion)


def effective_discharge_coefficients(
    budget: StepBudget, coefficients: FloatArray, damper: DamperParameters
) -> dict[str, FloatArray]:
    """The active circuit's bleed and valve-orifice discharge coefficients of every step [-]:
    C_d,eff = |Q| / (A sqrt(2 |dP| / rho)), the coefficient the constant law of eq 4.12 would need
    to pass the step's flow at the step's drop.

    With the thesis's constant law it is the circuit's own C_d (to round-off); with the Reynolds
    law (docs/physics.md 12.3) it is (1 / C_d^2 + 1 / (delta^2 Re))^-1/2 and falls at low flow. It
    is computed from the packed constant C = C_d A sqrt(2 / rho) as C_d |Q| / (C sqrt(|dP|)), so
    the area and the run's density are the solve's own; NaN where no flow crosses the orifice."""
    d = budget.direction
    out: dict[str, FloatArray] = {}
    for element, index in zip(DISCHARGE_ELEMENTS, (C_B, C_O), strict=True):
        field = f"{element}_discharge_coefficient"
        packed = np.where(d > 0, coefficients[CIRCUIT_BASE + index], coefficients[CIRCUIT_BASE + CIRCUIT_SIZE + index])
        nominal = np.where(d > 0, getattr(damper.valves.compression, field), getattr(damper.valves.rebound, field))
        q = np.abs(budget.flows_m3_s[element])
        root_dp = np.sqrt(np.abs(budget.drops_pa[element]))
        passing = (q > 0.0) & (root_dp > 0.0) & (packed > 0.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            out[discharge_column(element)] = np.where(passing, nominal * q / (packed * root_dp), np.nan)
    return out
