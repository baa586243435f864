"""Compiled time-stepping solver (numba). Reads coefficient rows built by :mod:`.packing`.

Each step solves the thesis system of section 4.5 (eqs 4.7, 4.13-4.15, 4.17, 4.22, 4.27 and the
passage law 4.39/4.45/4.47) for the circuit of the stroke direction. The seven unknowns are reduced
to one by closed-form elimination, in one of three valve regimes chosen exactly:

    CLOSED  (y = 0)           unknown: bleed flow Q_b; bleed drop s = Q_b |Q_b| / C_b^2
    OPEN    (0 < y < y_max)   unknown: lift y; valve drop from the force balance (eq 4.22)
                              s(y) = (k y + F_p) / (A_v + BETA y^2), then Q_v, Q_b explicit
    ON_STOP (y = y_max)       unknown: circuit flow (series) or valve flow (parallel)

Given the regime's unknown, every other thesis unknown (Q_v, Q_b, Q_lp, y, P_v, P_t and the solved
chamber pressure) follows explicitly, and the volume balance (eq 4.7 in the form of PHYSICS.md)

    r = Q_ext + Q_lp - A_flow |v| = 0,    Q_lp = LEAK_P (P_up - P_down) + LEAK_C |v|  (eq 4.27)

is a continuous scalar equation with an analytic derivative. The regime is the one whose interval
brackets the root: r is evaluated at the valve's crack point (s A_v = F_p, y = 0) and at the stop
(y = y_max); both branches meet there with equal flows, so the switch is exact and cannot chatter.
Newton's method runs inside that bracket, warm-started from the previous step, with a bisection
step whenever Newton would leave it (globalisation): a valid damper therefore converges at every
step. A step that runs out of iterations while halving towards a lower end of 0 (a root decades
below, see GEOMETRIC_AFTER_HALVINGS) gets a second pass that bisects geometrically. Fluid inertia
makes each step depend on the previous passage flow, so configurations run in parallel while time
is marched in order; without it a configuration's steps are also cut into blocks
of a fixed length (``solver.TIME_BLOCK_STEPS``), each marched from a cold start, in parallel. The
blocks depend on the motion alone, never on the thread count or the batch, so a configuration gives
the same bits alone, in any sweep and on any number of threads.

With ``effects.discharge = "reynolds"`` (docs/physics.md 12.3) the bleed and the valve orifice
follow dP = R Q + Q |Q| / C^2 instead of eq 4.12 (:func:`circuit_state_reynolds`); every regime
stays explicit in its unknown, and a row with zero laminar resistances takes the thesis's code
path unchanged. With ``effects.curtain_discharge = "reynolds"`` (docs/physics.md 12.3.1) the valve
curtain takes the same two-term law with a laminar resistance K_V / y^3 that grows as the lift
closes (:func:`curtain_flow`): the open regime stays explicit in the lift, and on the stop in series,
where the curtain and the bleed share one drop, the drop is found by a safeguarded Newton inside the
circuit function (:func:`stop_drop_series`), so the step keeps one unknown.

With ``effects.seat_leakage`` (docs/physics.md 12.4) a laminar leak Q_s = G s crosses each valve's
seat beside the valve (:func:`circuit_state_seat`): it is explicit in the valve drop s, so it adds
to the circuit flow in every regime with its derivative; a row with G = 0 takes the thesis's path.

A two-stage shim stack (docs/physics.md 14.4) adds K2 (y - Y_CROSS) to the OPEN regime's spring
force past its crossover (:func:`spring_force`); a twin tube's refill check valve with a cracking
pressure (14.5) lowers the refilling chamber's pressure in :func:`fill_outputs` only, since the
valving depends on pressure differences alone. Zero columns take the thesis's path unchanged.

With ``effects.preload_spread`` (docs/physics.md 12.11) the seat preload is spread uniformly over
[F_p - D, F_p + D], so parts of the valve crack before others and the OPEN regime's unknown is the
mean lift: F_PRELOAD is packed as the first crack F_p - D (so the CLOSED/OPEN switch is where the
first part lifts) and :func:`spring_force` adds S(y) = 2 sqrt(D k_s y) - k_s y up to the lift D / k_s
at which every part has lifted, D beyond; a row with D = 0 takes the thesis's path.

With ``effects.valve_dynamics`` (docs/physics.md 12.10) the valve's lift is a state: its mass and
damping, by backward Euler, fold into the active circuit's spring rate and preload on a scratch
copy of the row (:func:`valve_dynamics_row`), so each step is the same one-unknown solve; a moving
valve's effective preload may be negative, and :func:`solve_step` then brackets the open regime
from the lift of zero spring force (:func:`zero_force_lift`). Its steps couple, as with inertia.

A conventional twin tube with a base valve (``twin_tube_base_valve``, docs/physics.md 17) solves
its piston circuit as a monotube's (A_r |v| through the piston, leak included) and, in
compression, its base circuit as a second scalar solve of the same kind with the known flow
A_rod v and no leak (:func:`base_valve_row`); :func:`apply_base_valve` then moves every chamber
and node by the base's drop. The march takes that branch only when the row's BASE_VALVE flag is set.

Deviation from the thesis: section 4.5 iterates Newton on all six or seven unknowns in a
closed-valve and an open-valve loop; the reduction solves the same equations with one unknown,
which is what makes the batch fast, and `thesis_system` keeps the full form for verification.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from .arrays import FloatArray, IntArray
from .packing import (
    A_C,
    A_FLOW,
    A_R,
    A_ROD,
    A_V,
    BASE_CHECK,
    BASE_CIRCUIT,
    BASE_CURTAIN,
    BASE_DISCHARGE,
    BASE_SEAT,
    BASE_SHIM,
    BASE_SPREAD,
    BASE_VALVE,
    BETA,
    C_B,
    C_CHECK,
    C_O,
    C_V,
    CHECK_BASE,
    CHECK_SIZE,
    CIRCUIT_BASE,
    CIRCUIT_SIZE,
    COMP_GAS_N,
    COMP_GAS_X0,
    COMP_INV_B,
    COMP_WALL,
    COMPLIANT,
    CURTAIN_BASE,
    DISCHARGE_BASE,
    DISCHARGE_SIZE,
    DYNAMICS_BASE,
    DYNAMICS_SIZE,
    F_PRELOAD,
    FRIC_C,
    FRIC_R,
    FRIC_STRIBECK,
    FRIC_V,
    FRIC_V_STRIBECK,
    GAS_INERTIA,
    GAS_N,
    GAS_P_REF_ABS,
    GAS_V_REF,
    GAS_X_REF,
    K2,
    K_SPRING,
    LEAK_C,
    LEAK_P,
    MASS,
    P_CRACK,
    P_VAP_GAUGE,
    PASS_INERTANCE,
    PASS_K_TURB,
    PASS_R_LAM,
    PASS_RE_PER_Q,
    R_BLEED,
    R_ORIFICE,
    SEAT_BASE,
    SHIM_BASE,
    SHIM_SIZE,
    SPREAD_BASE,
    SPREAD_D,
    SPREAD_K,
    SPREAD_SIZE,
    STATIC_FORCE_REF,
    TOPOLOGY,
    TWIN,
    V_DAMPING,
    V_MASS,
    VALVE_DYNAMICS,
    VAPOUR,
    VOL_C0,
    VOL_C_PER_X,
    VOL_R0,
    VOL_R_PER_X,
    Y_CROSS,
    Y_MAX,
)
from .parameters import ATMOSPHERIC_PRESSURE_PA

CLOSED, OPEN, ON_STOP = 0, 1, 2

GEOMETRIC_AFTER_HALVINGS = 40
"""Bisections towards a lower bracket end of exactly 0 after which a step that ran out of
iterations gets a second pass of as many, bisecting geometrically [-]. A valve without preload at a
near-zero velocity has its lift root decades below the previous step's (5e-47 m at 1e-16 m/s,
found by tests/physics/test_valid_box.py): Newton overshoots below 0 there (the bleed flow grows
like sqrt(y)) and halving from 2.6e-17 m took all 100 iterations. Dividing by 1024, then taking
geometric means, reaches such a root in tens. Only as a second pass, so that every step that
converged in the first takes the same path to the same bits."""

# Per-step output columns.
(
    O_FORCE,
    O_FORCE_NET,
    O_P_C,
    O_P_R,
    O_P_GAS,
    O_P_V,
    O_P_T,
    O_Q_V,
    O_Q_B,
    O_Q_LEAK,
    O_Q_TOTAL,
    O_LIFT,
    O_OPEN,
    O_CAVITATION,
    O_ITERATIONS,
    O_RESIDUAL,
    O_REGIME,
    O_Q_PASSAGE,
    O_REYNOLDS,
    O_MARGIN,
    O_DP_PASSAGE,
    O_VOLUME_C,
    O_VOLUME_R,
    O_VAPOUR,
    O_BULK,
) = range(25)
# A twin_tube_base_valve's base valve (docs/physics.md 17), after the thesis's and the
# compressibility's columns (zeros for every other layout): the flow through the base, + = compression chamber to reservoir [m^3/s], its
# valve's and bleed's shares [m^3/s], the base valve's lift [m], the node between its orifice and
# its valve [Pa gauge], the drop across the base along its flow [Pa] (the base valve's in
# compression, the refill check valve's in rebound) and the base solve's iterations [-].
(
    O_Q_BASE,
    O_Q_V_BASE,
    O_Q_B_BASE,
    O_BASE_LIFT,
    O_P_V_BASE,
    O_DP_BASE,
    O_BASE_ITERATIONS,
) = range(25, 32)
# A compressible twin tube's other circuit (docs/physics.md 12.8): the flow through the circuit that
# is not the outputs' active one, signed as the outputs' flows (+ = compression) [m^3/s]; both
# carry flow for a few steps after a reversal. Zero for every other layout.
O_Q_OTHER = 32
N_OUT = 33

# Per-configuration summary columns (accumulated while marching).
(
    S_PEAK_COMP,
    S_PEAK_REB,
    S_WORK,
    S_MAX_ITER,
    S_SUM_ITER,
    S_MIN_MARGIN,
    S_CAV_STEPS,
    S_OPEN_COMP,
    S_OPEN_REB,
    S_MAX_DP_PASSAGE,
    S_MAX_RE,
    S_MAX_LIFT_COMP,
    S_MAX_LIFT_REB,
    S_STEPS_COMP,
    S_STEPS_REB,
    S_MAX_RESIDUAL_REL,
    S_MAX_VAPOUR,
) = range(17)
N_SUM = 17

# Failure record columns: step (-1 = none), residual, tolerance, iterations, and the cause when one
# is known (a FAIL_* code; FAIL_UNKNOWN = the iterations ran out).
F_STEP, F_RESIDUAL, F_TOLERANCE, F_ITERATIONS, F_CAUSE = range(5)
N_FAIL = 5
FAIL_UNKNOWN, FAIL_COUPLING_JUMP = 0, 1
"""FAIL_COUPLING_JUMP: a compressible twin tube's two chambers have no coupled state at this step: the
leak mismatch h jumps across zero (docs/physics.md 12.8), as where a circuit's flow jumps with its
pressure because its valve's drop falls as it opens (the flow force of eq 4.21 outgrowing the spring;
9 of the 12 such failures over 1,600 drawn compressible twin tubes)."""

COLLAPSE_SLACK = 1e3
"""How far above its limit the leak mismatch of a compressible twin tube's coupling may end when
the bracket has closed to adjacent floats [-] (docs/physics.md 12.8). With h continuous it then
holds the two chamber solves' own rounding, whose unknowns stop at float resolution: at most 610
times the limit (6e-9 of the displaced flow) over 1,600 compressible twin tubes of the valid box,
against at least 8.7e5 for 8 of the 12 that fail (FAIL_COUPLING_JUMP, h jumping); the other 4 end
at 1.0e3-1.4e4 times, which may be rounding the slack is too tight for rather than a jump."""

# State a block carries from one window of steps to the next: previous passage flow [m^3/s], regime
# (-1 = none yet), regime unknown, direction (+1 compression, -1 rebound, 0 none yet); with the
# compliant march also the rebound chamber's pressure, gauge [Pa], and its vapour volume [m^3].
# A twin tube's compliant march carries both chambers: ST_P_SOLVED, ST_REGIME, ST_UNKNOWN the
# rebound chamber's, ST_P_OTHER, ST_REGIME_OTHER, ST_UNKNOWN_OTHER the compression chamber's.
ST_Q_PREV, ST_REGIME, ST_UNKNOWN, ST_DIRECTION, ST_P_SOLVED, ST_VAPOUR = range(6)
ST_P_OTHER, ST_REGIME_OTHER, ST_UNKNOWN_OTHER = 6, 7, 8
# With valve dynamics (docs/physics.md 12.10) the active valve's lifts of the last two steps [m].
ST_Y1, ST_Y2 = 9, 10
# A twin tube's compliant march carries each chamber's path's passage flow [m^3/s]: the compression
# chamber's in ST_Q_PREV, the rebound chamber's in ST_Q_PREV_OTHER (docs/physics.md 12.8).
ST_Q_PREV_OTHER = 11
N_STATE = 12

GAS_LAW_FLOOR_PA = 100.0
"""Lowest absolute pressure down to which entrained gas expands [Pa] (the floor is the fluid's
vapour pressure when that is higher, :func:`gas_law_floor_pa`). The gas law's volume grows without
bound towards absolute zero; below the floor only the oil's own compressibility acts, so an
iterate, or with cavitation 'flag' a solution, beyond absolute zero keeps a finite, monotone
residual, and 'flag' stays the flag-only model below the vapour pressure."""

CircuitState = tuple[float, float, float, float, float, float, float, float]
"""What :func:`circuit_state` returns: (Q_ext, dQ_ext/dth, drop, d drop/dth, s, Q_v, Q_b, y)."""
StepSolution = tuple[int, float, int, float, float, bool]
"""What :func:`solve_step` returns: (regime, unknown, iterations, residual, tolerance, converged)."""


@njit(cache=True)
def laminar_resistances(p: FloatArray, b: int) -> tuple[float, float]:
    """(R_bleed, R_orifice) [Pa s/m^3] of the circuit at ``b``; zeros for constant C_d."""
    d = DISCHARGE_BASE + ((b - CIRCUIT_BASE) // CIRCUIT_SIZE) * DISCHARGE_SIZE
    return p[d + R_BLEED], p[d + R_ORIFICE]


@njit(cache=True)
def orifice_drop(q: float, c: float, r: float) -> tuple[float, float]:
    """Two-term orifice law dP = R Q + Q |Q| / C^2 [Pa] and dP/dQ (docs/physics.md 12.3)."""
    return r * q + q * abs(q) / (c * c), r + 2.0 * abs(q) / (c * c)


@njit(cache=True)
def orifice_flow(dp: float, c: float, r: float) -> tuple[float, float]:
    """The two-term law inverted: Q [m^3/s] for dP [Pa], and dQ/ddP.

    The root is taken in the form 2 dP / (R + sqrt(R^2 + 4 |dP| / C^2)), which has no
    cancellation when the laminar term dominates."""
    if r == 0.0:
        # The constant law itself (a curtain law with the bleed's and orifice's constant, 12.3.1):
        # the same value as the thesis's C sqrt(dP), and no 0 / 0 at dP = 0.
        rs = math.sqrt(abs(dp))
        q0 = c * rs if dp >= 0.0 else -c * rs
        return q0, c / (2.0 * rs) if rs > 0.0 else math.inf
    q = 2.0 * dp / (r + math.sqrt(r * r + 4.0 * abs(dp) / (c * c)))
    return q, 1.0 / (r + 2.0 * abs(q) / (c * c))


@njit(cache=True)
def curtain_coefficient(p: FloatArray, b: int) -> float:
    """K_V = 12 mu L / (pi D_v) [Pa s] of the curtain of the circuit at ``b`` (docs/physics.md
    12.3.1), its laminar resistance at lift y being K_V / y^3 [Pa s/m^3]; 0 = the thesis's curtain."""
    k_v: float = p[CURTAIN_BASE + (b - CIRCUIT_BASE) // CIRCUIT_SIZE]
    return k_v


@njit(cache=True)
def curtain_flow(s: float, y: float, c_v: float, k_v: float) -> tuple[float, float, float]:
    """Flow Q_v [m^3/s] through the valve curtain at drop s [Pa] and lift y [m], with dQ_v/ds and
    dQ_v/dy, for the curtain law s = R_v(y) Q_v + Q_v |Q_v| / (C_v y)^2, R_v = K_V / y^3
    (docs/physics.md 12.3.1): the laminar gap over the seat land in series with eq 4.17. K_V > 0.

    It is :func:`orifice_flow` at R = K_V / y^3, C = C_v y, taken multiplied through by y^3, so that
    it stays finite as y -> 0 (R -> infinity): Q_v = 2 s y^3 / (K_V + T), T = S y^3 =
    sqrt(K_V^2 + 4 |s| y^4 / C_v^2), S = sqrt(R^2 + 4 |s| / C^2). With dQ/ds = 1 / S, dQ/dR = -Q / S
    and dQ/dC = 2 Q^2 / (S C^3) of the two-term law, dQ_v/dy = (3 K_V Q_v / y + 2 Q_v^2 / C_v^2) / T."""
    y2 = y * y
    t = math.sqrt(k_v * k_v + 4.0 * abs(s) * y2 * y2 / (c_v * c_v))
    q_per_y = 2.0 * s * y2 / (k_v + t)
    q = q_per_y * y
    return q, y2 * y / t, (3.0 * k_v * q_per_y + 2.0 * q * q / (c_v * c_v)) / t


CURTAIN_STOP_ITERATIONS = 100
"""Most Newton (or bisection) steps :func:`stop_drop_series` takes [-]; from its lower bound on a
concave f it converges from below in a handful (it stops within 4 ulp of s)."""

STOP_DROP_REL_STEP = 4.0 * 2.0**-52
"""Relative Newton step (or bracket) of :func:`stop_drop_series` below which its drop is taken as
solved: 4 ulp [-]."""


@njit(cache=True)
def stop_drop_series(
    th: float, a: float, c_v: float, y_max: float, k_v: float, c_b: float, r_b: float
) -> tuple[float, float, float]:
    """Drop s [Pa] shared by the curtain at its stop and the bleed of a series circuit carrying
    ``th`` [m^3/s] between them, with ds/dth and the curtain's share Q_v [m^3/s] (docs/physics.md
    12.3.1): the root of f(s) = Q_v(s) + Q_b(s) - th, both two-term laws, a = C_v y_max.

    f is increasing and concave (each flow is the inverse of a convex drop), so Newton from a point
    below the root stays below it and converges to it monotonically; the start is the constant-law
    closed form s = (th / (a + C_b))^2, below the root since the laminar terms only add drop, and a
    step that would leave the bracket [that, the bleed's drop carrying th alone] bisects instead."""
    if th <= 0.0:
        return 0.0, 0.0, 0.0
    u0 = th / (a + c_b)
    lo = u0 * u0
    hi, _ = orifice_drop(th, c_b, r_b)
    hi = max(hi, lo)
    s = lo
    for _ in range(CURTAIN_STOP_ITERATIONS):
        q_v, g_v, _ = curtain_flow(s, y_max, c_v, k_v)
        q_b, g_b = orifice_flow(s, c_b, r_b)
        f = q_v + q_b - th
        if f == 0.0:
            break
        if f < 0.0:
            lo = s
        else:
            hi = s
        step = -f / (g_v + g_b)
        if s > 0.0 and abs(step) <= STOP_DROP_REL_STEP * s:
            break
        s = s + step
        if not (lo < s < hi):  # also a zero or NaN step (an infinite slope at s = 0)
            s = 0.5 * (lo + hi)
        if hi - lo <= STOP_DROP_REL_STEP * hi:
            break
    q_v, g_v, _ = curtain_flow(s, y_max, c_v, k_v)
    _, g_b = orifice_flow(s, c_b, r_b)
    return s, 1.0 / (g_v + g_b), q_v


@njit(cache=True)
def seat_conductance(p: FloatArray, b: int) -> float:
    """Seat-leak conductance G [m^3/s per Pa] of the circuit at ``b``; 0 without the leak."""
    conductance: float = p[SEAT_BASE + (b - CIRCUIT_BASE) // CIRCUIT_SIZE]
    return conductance


SPREAD_SLOPE_LIFT_FLOOR_M = 1e-300
"""Lift [m] below which the preload spread's slope sqrt(D k_s / y) is taken at this lift: the slope
is infinite at y = 0 (the first part of the seat just cracking), and a finite one, however large,
keeps Newton's step and every derivative of the open regime finite (about 1e153 N/m for D k_s ~
1e6 N^2/m; the bracketed Newton bisects where it would step out)."""


@njit(cache=True)
def spring_force(p: FloatArray, b: int, y: float, k: float, f_p: float) -> tuple[float, float]:
    """Valve spring force k y + F_p [N] at lift y [m] and its slope [N/m]; a two-stage shim stack
    adds K2 (y - Y_CROSS) once its crossover gap has closed (docs/physics.md 14); a preload spread
    over the seat (docs/physics.md 12.11) adds S(y) = 2 sqrt(D k_s y) - k_s y below the lift D / k_s
    at which the last part of the seat has lifted, and D above it, with the half-width D [N] and the
    valve's static rate k_s [N/m] (so that valve dynamics, which folds its mass and damping into k
    and F_p, leaves S alone). A row with K2 = 0 and D = 0 takes the thesis's expression unchanged."""
    force = k * y + f_p
    slope = k
    i = (b - CIRCUIT_BASE) // CIRCUIT_SIZE
    c = SHIM_BASE + i * SHIM_SIZE
    k2 = p[c + K2]
    if k2 > 0.0 and y > p[c + Y_CROSS]:
        force = force + k2 * (y - p[c + Y_CROSS])
        slope = k + k2
    d = p[SPREAD_BASE + i * SPREAD_SIZE + SPREAD_D]
    if d > 0.0:
        k_s = p[SPREAD_BASE + i * SPREAD_SIZE + SPREAD_K]
        if k_s * y >= d:
            force += d
        else:
            root = math.sqrt(d * k_s)
            lift = max(y, 0.0)
            force += 2.0 * root * math.sqrt(lift) - k_s * lift
            slope += root / math.sqrt(max(lift, SPREAD_SLOPE_LIFT_FLOOR_M)) - k_s
    return force, slope


@njit(cache=True)
def refill_check_drop(p: FloatArray, b: int, absv: float) -> float:
    """Pressure the refilling chamber of a twin tube sits below the gas junction the valving
    empties into [Pa]: P_crack + (Q / C)^2 through a check valve with a cracking pressure
    (docs/physics.md 14.5); 0 for the ideal check valve (C = 0, the thesis).

    Q = (A_grow - LEAK_C) |v| [m^3/s] is the chamber's growth (A_r in compression, A_c in rebound)
    less the Couette leak past the piston into it; the pressure-driven leak (eq 4.25, under 1 % of
    the flow) is left out so that the drop is explicit in the step and the solve keeps one unknown."""
    c = CHECK_BASE + ((b - CIRCUIT_BASE) // CIRCUIT_SIZE) * CHECK_SIZE
    conductance = p[c + C_CHECK]
    if conductance <= 0.0:
        return 0.0
    growth = p[A_R] if b == CIRCUIT_BASE else p[A_C]
    q = max((growth - p[LEAK_C]) * absv, 0.0) / conductance
    drop: float = p[c + P_CRACK] + q * q
    return drop


@njit(cache=True)
def refill_check_drops(p: FloatArray, direction: FloatArray, speed_m_s: FloatArray) -> FloatArray:
    """:func:`refill_check_drop` of every step [Pa], the circuit by ``direction`` (+1 compression,
    -1 rebound) at rod speed |v| [m/s]; zeros for a monotube."""
    out = np.zeros(direction.shape[0])
    if p[TWIN] <= 0.5:
        return out
    for k in range(direction.shape[0]):
        b = CIRCUIT_BASE if direction[k] > 0.0 else CIRCUIT_BASE + CIRCUIT_SIZE
        out[k] = refill_check_drop(p, b, speed_m_s[k])
    return out


@njit(cache=True)
def crack_flow(p: FloatArray, b: int) -> float:
    """Bleed flow at the valve's crack point, s A_v = F_p, y = 0 [m^3/s].

    A moving valve's effective preload (docs/physics.md 12.10) may be negative: there is then no
    closed regime and :func:`solve_step` does not ask, but the drop is floored at 0 all the same."""
    s_crack = max(p[b + F_PRELOAD] / p[b + A_V], 0.0)
    g = seat_conductance(p, b)
    if g > 0.0 and p[b + TOPOLOGY] > 0.5:
        # Parallel: the seat leak G s_crack passes the orifice too, so the bleed sees more than s.
        q_s = g * s_crack
        q_leaking: float = p[b + C_B] * math.sqrt(s_crack + q_s * q_s / (p[b + C_O] * p[b + C_O]))
        return q_leaking
    r_b, _ = laminar_resistances(p, b)
    if r_b > 0.0:
        q, _ = orifice_flow(s_crack, p[b + C_B], r_b)
        return q
    q_crack: float = p[b + C_B] * math.sqrt(s_crack)
    return q_crack


@njit(cache=True)
def circuit_state(p: FloatArray, b: int, regime: int, th: float) -> CircuitState:
    """Circuit quantities for the regime's unknown ``th``.

    Returns (Q_ext, dQ_ext/dth, drop, d drop/dth, s, Q_v, Q_b, y) where Q_ext leaves the circuit
    [m^3/s], drop = P_in - P_out across the valving [Pa] and s = P_v - P_out, the valve (and, in
    series, bleed) pressure difference [Pa].
    """
    r_b, r_o = laminar_resistances(p, b)
    k_v = curtain_coefficient(p, b)
    if r_b > 0.0 or r_o > 0.0 or k_v > 0.0:
        return circuit_state_reynolds(p, b, regime, th, r_b, r_o, k_v)
    g = seat_conductance(p, b)
    if g > 0.0:
        return circuit_state_seat(p, b, regime, th, g)
    c_o, c_b, c_v = p[b + C_O], p[b + C_B], p[b + C_V]
    a_v, k, f_p, y_max, beta = p[b + A_V], p[b + K_SPRING], p[b + F_PRELOAD], p[b + Y_MAX], p[b + BETA]
    series = p[b + TOPOLOGY] < 0.5
    if regime == CLOSED:
        q_b, q_v, y = th, 0.0, 0.0
        s = th * abs(th) / (c_b * c_b)  # eq 4.13 inverted, signed
        ds = 2.0 * abs(th) / (c_b * c_b)
        q, dq = th, 1.0
        if series:
            d_o = q * abs(q) / (c_o * c_o)  # eq 4.15: the orifice carries the bleed flow too
            dd_o = 2.0 * abs(q) / (c_o * c_o)
        else:
            d_o, dd_o = 0.0, 0.0  # no valve flow, so no orifice drop: P_v = P_in
        return q, dq, s + d_o, ds + dd_o, s, q_v, q_b, y
    if regime == OPEN:
        y = th
        den = a_v + beta * y * y
        num, k_y = spring_force(p, b, y, k, f_p)
        s = num / den  # eq 4.22 with F_m = BETA y^2 s (eqs 4.17, 4.21)
        ds = (k_y * den - num * 2.0 * beta * y) / (den * den)
        rs = math.sqrt(s)
        q_v = c_v * y * rs  # eq 4.17
        dq_v = c_v * rs + c_v * y * ds / (2.0 * rs)
        if series:
            q_b = c_b * rs
            q = q_v + q_b
            dq = dq_v + c_b * ds / (2.0 * rs)
            d_o = q * q / (c_o * c_o)
            dd_o = 2.0 * q * dq / (c_o * c_o)
            return q, dq, s + d_o, ds + dd_o, s, q_v, q_b, y
        d_o = q_v * q_v / (c_o * c_o)  # eq 4.14
        dd_o = 2.0 * q_v * dq_v / (c_o * c_o)
        drop = s + d_o
        rd = math.sqrt(drop)
        q_b = c_b * rd  # eq 4.13 across the whole circuit
        dq_b = c_b * (ds + dd_o) / (2.0 * rd)
        return q_v + q_b, dq_v + dq_b, drop, ds + dd_o, s, q_v, q_b, y
    # ON_STOP: the stop takes the force the spring cannot.
    y = y_max
    if series:
        g = c_v * y_max + c_b
        rs = th / g
        s, ds = rs * rs, 2.0 * rs / g
        q_v, q_b = c_v * y_max * rs, c_b * rs
        d_o, dd_o = th * th / (c_o * c_o), 2.0 * th / (c_o * c_o)
        return th, 1.0, s + d_o, ds + dd_o, s, q_v, q_b, y
    g = c_v * y_max
    s, ds = (th / g) ** 2, 2.0 * th / (g * g)
    d_o, dd_o = th * th / (c_o * c_o), 2.0 * th / (c_o * c_o)
    drop = s + d_o
    rd = math.sqrt(drop)
    q_b = c_b * rd
    dq_b = c_b * (ds + dd_o) / (2.0 * rd)
    return th + q_b, 1.0 + dq_b, drop, ds + dd_o, s, th, q_b, y


@njit(cache=True)
def circuit_state_reynolds(
    p: FloatArray, b: int, regime: int, th: float, r_b: float, r_o: float, k_v: float
) -> CircuitState:
    """:func:`circuit_state` with the two-term law dP = R Q + Q |Q| / C^2 on the bleed and the
    valve orifice (``effects.discharge = "reynolds"``, docs/physics.md 12.3; R_b = R_o = 0 with the
    constant law) and, with K_V > 0 (``effects.curtain_discharge = "reynolds"``, 12.3.1), on the valve
    curtain with R_v = K_V / y^3, C = C_v y; K_V = 0 keeps its constant C_Dv (eq 4.17). Every regime
    stays explicit in its unknown but the series stop with the curtain law, whose shared drop
    :func:`stop_drop_series` solves."""
    c_o, c_b, c_v = p[b + C_O], p[b + C_B], p[b + C_V]
    a_v, k, f_p, y_max, beta = p[b + A_V], p[b + K_SPRING], p[b + F_PRELOAD], p[b + Y_MAX], p[b + BETA]
    series = p[b + TOPOLOGY] < 0.5
    if regime == CLOSED:
        s, ds = orifice_drop(th, c_b, r_b)  # signed: the bleed may run backwards with inertia
        if series:
            d_o, dd_o = orifice_drop(th, c_o, r_o)
        else:
            d_o, dd_o = 0.0, 0.0
        return th, 1.0, s + d_o, ds + dd_o, s, 0.0, th, 0.0
    if regime == OPEN:
        y = th
        den = a_v + beta * y * y
        num, k_y = spring_force(p, b, y, k, f_p)
        s = num / den  # eq 4.22 with F_m = BETA y^2 s (eqs 4.17, 4.21)
        ds = (k_y * den - num * 2.0 * beta * y) / (den * den)
        if k_v > 0.0:
            # The flow force keeps eq 4.21's BETA y^2 s (docs/physics.md 12.3.1), so s stays explicit.
            q_v, g_v, h_v = curtain_flow(s, y, c_v, k_v)
            dq_v = g_v * ds + h_v
        else:
            rs = math.sqrt(s)
            q_v = c_v * y * rs  # eq 4.17
            dq_v = c_v * rs + c_v * y * ds / (2.0 * rs)
        if series:
            q_b, g_b = orifice_flow(s, c_b, r_b)
            q = q_v + q_b
            dq = dq_v + g_b * ds
            d_o, k_o = orifice_drop(q, c_o, r_o)
            return q, dq, s + d_o, ds + k_o * dq, s, q_v, q_b, y
        d_o, k_o = orifice_drop(q_v, c_o, r_o)
        dd_o = k_o * dq_v
        drop = s + d_o
        q_b, g_b = orifice_flow(drop, c_b, r_b)
        return q_v + q_b, dq_v + g_b * (ds + dd_o), drop, ds + dd_o, s, q_v, q_b, y
    y = y_max
    a = c_v * y_max
    d_o, k_o = orifice_drop(th, c_o, r_o)
    if k_v > 0.0:
        if series:
            s, ds, q_v = stop_drop_series(th, a, c_v, y_max, k_v, c_b, r_b)
            return th, 1.0, s + d_o, ds + k_o, s, q_v, th - q_v, y
        s, ds = orifice_drop(th, a, k_v / (y_max * y_max * y_max))  # the curtain's law at the stop
        drop = s + d_o
        q_b, g_b = orifice_flow(drop, c_b, r_b)
        return th + q_b, 1.0 + g_b * (ds + k_o), drop, ds + k_o, s, th, q_b, y
    if series:
        # Valve a u and bleed share s = u^2: th = a u + Q_b with u^2 = R_b Q_b + Q_b^2 / C_b^2, a
        # quadratic in u, (C_b^2 - a^2) u^2 + a (R_b C_b^2 + 2 th) u - th (R_b C_b^2 + th) = 0, whose
        # discriminant is C_b^2 (a^2 R_b^2 C_b^2 + 4 R_b C_b^2 th + 4 th^2) >= 0.
        rc2 = r_b * c_b * c_b
        root = c_b * math.sqrt(a * a * rc2 * r_b + 4.0 * rc2 * th + 4.0 * th * th)
        lin = a * (rc2 + 2.0 * th)
        u = 2.0 * th * (rc2 + th) / (lin + root) if lin + root > 0.0 else 0.0
        du = (rc2 + 2.0 * (th - a * u)) / root if root > 0.0 else 1.0 / (a + c_b)
        s, ds = u * u, 2.0 * u * du
        return th, 1.0, s + d_o, ds + k_o, s, a * u, th - a * u, y
    s, ds = (th / a) ** 2, 2.0 * th / (a * a)
    drop = s + d_o
    q_b, g_b = orifice_flow(drop, c_b, r_b)
    return th + q_b, 1.0 + g_b * (ds + k_o), drop, ds + k_o, s, th, q_b, y


@njit(cache=True)
def circuit_state_seat(p: FloatArray, b: int, regime: int, th: float, g: float) -> CircuitState:
    """:func:`circuit_state` with a laminar leak Q_s = G s across the valve seat, beside the valve
    (``effects.seat_leakage``, docs/physics.md 12.4). The returned Q_v is the curtain's alone; the
    circuit flow Q_ext carries Q_s too. Every regime stays explicit in its unknown.

    Series: orifice, then valve, bleed and seat leak side by side at s. Parallel: the leak is in the
    orifice-then-valve branch, so in it the orifice carries Q_v + Q_s; the bleed sees the whole drop.
    """
    c_o, c_b, c_v = p[b + C_O], p[b + C_B], p[b + C_V]
    a_v, k, f_p, y_max, beta = p[b + A_V], p[b + K_SPRING], p[b + F_PRELOAD], p[b + Y_MAX], p[b + BETA]
    series = p[b + TOPOLOGY] < 0.5
    co2, cb2 = c_o * c_o, c_b * c_b
    if regime == CLOSED:
        if series:
            s = th * abs(th) / cb2  # eq 4.13 inverted, signed
            ds = 2.0 * abs(th) / cb2
            q, dq = th + g * s, 1.0 + g * ds
            return q, dq, s + q * abs(q) / co2, ds + 2.0 * abs(q) * dq / co2, s, 0.0, th, 0.0
        # The leak branch is the orifice in series with the seat: drop = Q_s / G + Q_s |Q_s| / C_o^2,
        # the two-term law that orifice_flow inverts.
        drop = th * abs(th) / cb2
        ddrop = 2.0 * abs(th) / cb2
        q_s, dq_s = orifice_flow(drop, c_o, 1.0 / g)
        return th + q_s, 1.0 + dq_s * ddrop, drop, ddrop, q_s / g, 0.0, th, 0.0
    if regime == OPEN:
        y = th
        den = a_v + beta * y * y
        num, k_y = spring_force(p, b, y, k, f_p)
        s = num / den  # eq 4.22 with F_m = BETA y^2 s (eqs 4.17, 4.21)
        ds = (k_y * den - num * 2.0 * beta * y) / (den * den)
        rs = math.sqrt(s)
        q_v = c_v * y * rs  # eq 4.17
        dq_v = c_v * rs + c_v * y * ds / (2.0 * rs)
        q_s, dq_s = g * s, g * ds
        if series:
            q_b = c_b * rs
            q = q_v + q_b + q_s
            dq = dq_v + c_b * ds / (2.0 * rs) + dq_s
            return q, dq, s + q * q / co2, ds + 2.0 * q * dq / co2, s, q_v, q_b, y
        q_branch, dq_branch = q_v + q_s, dq_v + dq_s
        d_o, dd_o = q_branch * q_branch / co2, 2.0 * q_branch * dq_branch / co2
        drop = s + d_o
        rd = math.sqrt(drop)
        q_b = c_b * rd
        dq_b = c_b * (ds + dd_o) / (2.0 * rd)
        return q_branch + q_b, dq_branch + dq_b, drop, ds + dd_o, s, q_v, q_b, y
    y = y_max
    a = c_v * y_max
    if series:
        # th = (a + C_b) u + G u^2 with u = sqrt(s), solved without cancellation.
        lin = a + c_b
        u = 2.0 * th / (lin + math.sqrt(lin * lin + 4.0 * g * abs(th)))
        du = 1.0 / (lin + 2.0 * g * abs(u))
        s, ds = u * abs(u), 2.0 * abs(u) * du
        return th, 1.0, s + th * th / co2, ds + 2.0 * th / co2, s, a * u, c_b * u, y
    s, ds = (th / a) ** 2, 2.0 * th / (a * a)
    q_branch, dq_branch = th + g * s, 1.0 + g * ds
    d_o, dd_o = q_branch * q_branch / co2, 2.0 * q_branch * dq_branch / co2
    drop = s + d_o
    rd = math.sqrt(drop)
    q_b = c_b * rd
    dq_b = c_b * (ds + dd_o) / (2.0 * rd)
    return q_branch + q_b, dq_branch + dq_b, drop, ds + dd_o, s, th, q_b, y


@njit(cache=True)
def passage_drop(p: FloatArray, q: float, q_prev: float, dt: float, inertia_on: bool) -> tuple[float, float]:
    """Pressure drop over the external passage for circuit flow q [m^3/s] and its derivative.

    Viscous: laminar R q (eq 4.44 or the annulus law), or Blasius when that is larger (annulus);
    inertia: (rho L / A) (q - q_prev) / dt (eqs 4.37-4.38). Zero coefficients switch terms off.
    """
    r_lam, k_t = p[PASS_R_LAM], p[PASS_K_TURB]
    aq = abs(q)
    visc, dvisc = r_lam * aq, r_lam
    if k_t > 0.0 and aq > 0.0:
        turb = k_t * aq**1.75
        if turb > visc:
            visc, dvisc = turb, 1.75 * k_t * aq**0.75
    dp = visc if q >= 0.0 else -visc
    ddp = dvisc
    inertance = p[PASS_INERTANCE]
    if inertia_on and inertance > 0.0:
        dp += inertance * (q - q_prev) / dt
        ddp += inertance / dt
    return dp, ddp


@njit(cache=True)
def volume_residual(
    p: FloatArray,
    b: int,
    regime: int,
    th: float,
    absv: float,
    q_prev: float,
    dt: float,
    inertia_on: bool,
    check: float,
) -> tuple[float, float]:
    """Volume balance r [m^3/s] and dr/dth for the regime's unknown; ``check`` is the refill check
    valve's drop [Pa] (:func:`refill_check_drop`), which the piston's leak also sees."""
    q, dq, drop, ddrop, _s, _q_v, _q_b, _y = circuit_state(p, b, regime, th)
    dp, ddp = passage_drop(p, q, q_prev, dt, inertia_on)
    leak_p = p[LEAK_P]
    r = q + leak_p * (drop + dp) + p[LEAK_C] * absv - p[b + A_FLOW] * absv
    if check > 0.0:
        r += leak_p * check
    dr = dq * (1.0 + leak_p * ddp) + leak_p * ddrop
    return r, dr


@njit(cache=True)
def solve_step(
    p: FloatArray,
    b: int,
    absv: float,
    q_prev: float,
    dt: float,
    inertia_on: bool,
    guess_regime: int,
    guess: float,
    eps: float,
    delta: float,
    max_it: int,
) -> StepSolution:
    """One step: returns (regime, unknown, iterations, residual, tolerance, converged).

    A negative preload is a moving valve's effective one (valve dynamics, docs/physics.md 12.10):
    the valve cannot reach its seat this step, so the open regime's lower end is the lift y_lo where
    the spring force, and with it the valve drop and every valve and bleed flow, is 0."""
    inertia = inertia_on and p[PASS_INERTANCE] > 0.0
    check = refill_check_drop(p, b, absv) if p[TWIN] > 0.5 else 0.0
    a_flow = p[b + A_FLOW]
    q_scale = a_flow * absv + abs(q_prev)
    tol_r = delta * q_scale
    y_max = p[b + Y_MAX]
    y_lo, r_lo = 0.0, 0.0
    if p[b + F_PRELOAD] < 0.0:
        y_lo = zero_force_lift(p, b)
        # At y_lo every flow through the circuit is 0: the leak and the passage's inertia remain.
        dp0, _ = passage_drop(p, 0.0, q_prev, dt, inertia)
        r_lo = p[LEAK_P] * (dp0 + check) + (p[LEAK_C] - a_flow) * absv
        if y_lo >= y_max:
            # The valve's momentum carries it onto its stop whatever the drop: the stop regime from
            # zero flow (or, with nothing flowing at all, the step's only state).
            hi = a_flow * absv + abs(q_prev)
            if hi <= 0.0:
                r0, _ = volume_residual(p, b, CLOSED, 0.0, absv, q_prev, dt, inertia, check)
                return CLOSED, 0.0, 1, r0, tol_r, abs(r0) <= tol_r
            regime, lo, x0 = ON_STOP, 0.0, 0.5 * hi
        elif r_lo >= 0.0:
            # Even with no flow through the circuit the balance is met or exceeded: the valve would
            # need a negative drop, which the model does not carry; the step reports its residual.
            r, _ = volume_residual(p, b, OPEN, y_lo, absv, q_prev, dt, inertia, check)
            return OPEN, y_lo, 1, r, tol_r, abs(r) <= tol_r
        else:
            r_stop, _ = volume_residual(p, b, OPEN, y_max, absv, q_prev, dt, inertia, check)
            if r_stop >= 0.0:
                regime, lo, hi = OPEN, y_lo, y_max
                x0 = y_lo + (y_max - y_lo) * (-r_lo) / (r_stop - r_lo)
            else:
                q_stop, _, _, _, _, q_v_stop, _, _ = circuit_state(p, b, OPEN, y_max)
                lo = q_stop if p[b + TOPOLOGY] < 0.5 else q_v_stop
                hi = max(a_flow * absv + abs(q_prev), lo)
                regime = ON_STOP
                x0 = (a_flow - p[LEAK_C]) * absv
        x = guess if (guess_regime == regime and lo < guess <= hi) else min(max(x0, lo), hi)
        if x <= lo:  # never at the zero-drop end itself, where sqrt(s) has no derivative
            x = 0.5 * (lo + hi)
        return newton_in_bracket(p, b, regime, x, lo, hi, absv, q_prev, dt, inertia, check, tol_r, eps, max_it)
    th_crack = crack_flow(p, b)
    r_crack, _ = volume_residual(p, b, CLOSED, th_crack, absv, q_prev, dt, inertia, check)
    if r_crack >= 0.0:
        regime, lo, hi = CLOSED, (-abs(q_prev) if inertia else 0.0), th_crack
        x0 = (a_flow - p[LEAK_C]) * absv
    else:
        r_stop, _ = volume_residual(p, b, OPEN, y_max, absv, q_prev, dt, inertia, check)
        if r_stop >= 0.0:
            regime, lo, hi = OPEN, 0.0, y_max
            x0 = y_max * (-r_crack) / (r_stop - r_crack)
        else:
            q_stop, _, _, _, _, q_v_stop, _, _ = circuit_state(p, b, OPEN, y_max)
            lo = q_stop if p[b + TOPOLOGY] < 0.5 else q_v_stop
            hi = max(a_flow * absv + abs(q_prev), lo)
            regime = ON_STOP
            x0 = (a_flow - p[LEAK_C]) * absv
    x = guess if (guess_regime == regime and lo <= guess <= hi) else min(max(x0, lo), hi)
    return newton_in_bracket(p, b, regime, x, lo, hi, absv, q_prev, dt, inertia, check, tol_r, eps, max_it)


@njit(cache=True)
def newton_in_bracket(
    p: FloatArray,
    b: int,
    regime: int,
    x: float,
    lo: float,
    hi: float,
    absv: float,
    q_prev: float,
    dt: float,
    inertia: bool,
    check: float,
    tol_r: float,
    eps: float,
    max_it: int,
) -> StepSolution:
    """:func:`solve_step`'s Newton iteration on the regime's unknown from ``x`` inside [lo, hi],
    bisecting whenever Newton would leave the bracket."""
    r = 0.0
    it, limit = 0, max_it
    halvings = 0  # bisections towards a lower bracket end of exactly 0
    geometric = False  # in the second pass
    while it < limit:
        it += 1
        r, dr = volume_residual(p, b, regime, x, absv, q_prev, dt, inertia, check)
        if abs(r) <= tol_r:  # eq 4.51 (on the residual itself)
            return regime, x, it, r, tol_r, True
        if r < 0.0:
            lo = x
        else:
            hi = x
        xn = x - r / dr if dr > 0.0 else lo - 1.0
        if not (lo < xn < hi):
            if not geometric:
                xn = 0.5 * (lo + hi)
                if lo == 0.0:
                    halvings += 1
            elif lo == 0.0:
                xn = hi * 2.0**-10
            else:
                xn = math.sqrt(lo * hi) if hi > 4.0 * lo else 0.5 * (lo + hi)
        # eq 4.50, relative to the unknown itself (a root near zero, a just-cracked valve where
        # flow grows like sqrt(y), needs full relative precision), and only once the bracket has
        # closed around the root too: a tiny Newton step at a steep point proves nothing.
        tol_x = eps * max(abs(x), 1e-300)
        if abs(xn - x) <= tol_x and hi - lo <= 4.0 * tol_x:
            r, _ = volume_residual(p, b, regime, xn, absv, q_prev, dt, inertia, check)
            return regime, xn, it, r, tol_r, True
        x = xn
        if it == max_it and halvings >= GEOMETRIC_AFTER_HALVINGS and math.isfinite(r):
            # Out of iterations while halving towards 0: the root lies decades below (see
            # GEOMETRIC_AFTER_HALVINGS); a second pass from this bracket bisects geometrically.
            geometric, limit = True, 2 * max_it
    return regime, x, it, r, tol_r, False


@njit(cache=True)
def zero_force_lift(p: FloatArray, b: int) -> float:
    """Lift y_lo [m] at which the spring force k y + F_p (+ K2 (y - Y_CROSS) past a two-stage
    stack's crossover, + the preload spread's S(y) of docs/physics.md 12.11) of a negative preload
    F_p is 0, nudged up until it is > 0, so that the open regime's valve drop s(y) = force / (A_v +
    BETA y^2) is positive inside the bracket."""
    k, f_p = p[b + K_SPRING], p[b + F_PRELOAD]
    y: float = -f_p / k
    i = (b - CIRCUIT_BASE) // CIRCUIT_SIZE
    c = SHIM_BASE + i * SHIM_SIZE
    k2, y_cross = p[c + K2], p[c + Y_CROSS]
    d = p[SPREAD_BASE + i * SPREAD_SIZE + SPREAD_D]
    if d > 0.0:
        y = _zero_force_lift_spread(p, b, k, f_p, k2, y_cross, d, p[SPREAD_BASE + i * SPREAD_SIZE + SPREAD_K])
    elif k2 > 0.0 and y > y_cross:
        y = (k2 * y_cross - f_p) / (k + k2)
    for _nudge in range(64):
        force, _ = spring_force(p, b, y, k, f_p)
        if force > 0.0:
            break
        y += max(abs(y), 1e-30) * 2.0**-50
    return y


@njit(cache=True)
def _zero_force_lift_spread(
    p: FloatArray, b: int, k: float, f_p: float, k2: float, y_cross: float, d: float, k_s: float
) -> float:
    """:func:`zero_force_lift` with a preload spread: the force, increasing in y, is A y + B sqrt(y)
    + C on each piece between the lifts D / k_s and Y_CROSS, so the piece whose end has a force >= 0
    holds the zero, the root of a quadratic in sqrt(y) taken without cancellation (A >= 0: k is k_s
    plus the valve's folded mass and damping, C <= 0 at a piece whose start has no force)."""
    y_full = d / k_s
    first = min(y_full, y_cross) if k2 > 0.0 else y_full
    second = max(y_full, y_cross) if k2 > 0.0 else math.inf
    lo = 0.0
    for end in (first, second, math.inf):
        if end < math.inf:
            force_end, _ = spring_force(p, b, end, k, f_p)
            if force_end < 0.0:
                lo = end
                continue
        mid = 0.5 * (lo + end) if end < math.inf else lo + 1.0
        a, bq, cq = k, 0.0, f_p
        if mid < y_full:
            a -= k_s
            bq = 2.0 * math.sqrt(d * k_s)
        else:
            cq += d
        if k2 > 0.0 and mid > y_cross:
            a += k2
            cq -= k2 * y_cross
        a = max(a, 0.0)
        if bq == 0.0:
            return max(-cq / a, lo)
        u = -2.0 * cq / (bq + math.sqrt(max(bq * bq - 4.0 * a * cq, 0.0)))
        return max(u * u, lo)
    return lo


@njit(cache=True)
def valve_dynamics_row(p: FloatArray, scratch: FloatArray, b: int, dt: float, y1: float, y2: float) -> None:
    """Write into ``scratch`` (a copy of row ``p``) the circuit at ``b`` with its valve's inertia and
    damping folded into the spring (docs/physics.md 12.10).

    The valve's force balance m y'' + c y' + F_spring(y) = s (A_v + BETA y^2) (eq 4.22 with the
    valve's mass m [kg] and viscous damping c [N s/m]: the single-degree-of-freedom poppet of
    relief-valve analyses, Merritt, *Hydraulic Control Systems*, 1967), backward Euler on the lifts y1, y2 [m] of
    the last two steps, y'' = (y - 2 y1 + y2) / dt^2 and y' = (y - y1) / dt, keeps the open regime's
    form with k_eff = k + m / dt^2 + c / dt [N/m] and F_p,eff = F_p + m (y2 - 2 y1) / dt^2 - c y1 / dt
    [N]; a two-stage stack's K2 is unchanged."""
    d = DYNAMICS_BASE + ((b - CIRCUIT_BASE) // CIRCUIT_SIZE) * DYNAMICS_SIZE
    m, c = p[d + V_MASS], p[d + V_DAMPING]
    scratch[b + K_SPRING] = p[b + K_SPRING] + m / (dt * dt) + c / dt
    scratch[b + F_PRELOAD] = p[b + F_PRELOAD] + m * (y2 - 2.0 * y1) / (dt * dt) - c * y1 / dt


@njit(cache=True)
def base_valve_row(p: FloatArray) -> FloatArray:
    """A scratch row in which a twin_tube_base_valve's base circuit sits in the compression
    circuit's places (block and auxiliary columns), with no piston leak, no passage and no twin
    tube check valves, so that :func:`solve_step` and :func:`circuit_state` solve the base as they
    solve a piston circuit (docs/physics.md 17): its volume balance is Q_base = A_rod v, known from
    the kinematics, with no leakage term."""
    q = p.copy()
    q[LEAK_P] = 0.0
    q[LEAK_C] = 0.0
    q[PASS_R_LAM] = 0.0
    q[PASS_K_TURB] = 0.0
    q[PASS_INERTANCE] = 0.0
    q[TWIN] = 0.0
    for j in range(CIRCUIT_SIZE):
        q[CIRCUIT_BASE + j] = p[BASE_CIRCUIT + j]
    q[DISCHARGE_BASE + R_BLEED] = p[BASE_DISCHARGE + R_BLEED]
    q[DISCHARGE_BASE + R_ORIFICE] = p[BASE_DISCHARGE + R_ORIFICE]
    q[SEAT_BASE] = p[BASE_SEAT]
    q[CURTAIN_BASE] = p[BASE_CURTAIN]
    q[SHIM_BASE + K2] = p[BASE_SHIM + K2]
    q[SHIM_BASE + Y_CROSS] = p[BASE_SHIM + Y_CROSS]
    for j in range(SPREAD_SIZE):
        q[SPREAD_BASE + j] = p[BASE_SPREAD + j]
    return q


@njit(cache=True)
def base_refill_drop(p: FloatArray, absv: float) -> float:
    """Pressure the compression chamber of a twin_tube_base_valve sits below the reservoir in
    rebound [Pa]: P_crack + (Q / C)^2 of the base's refill check valve (docs/physics.md 14.5, 17),
    with Q = A_rod |v| exactly (the chamber grows by A_c |v|, the piston passes A_r |v|, leak
    included); 0 for the ideal valve (C = 0)."""
    conductance = p[BASE_CHECK + C_CHECK]
    if conductance <= 0.0:
        return 0.0
    q = p[A_ROD] * absv / conductance
    drop: float = p[BASE_CHECK + P_CRACK] + q * q
    return drop


@njit(cache=True)
def apply_base_valve(
    p: FloatArray, pb: FloatArray, dirn: float, regime: int, th: float, v: float, a: float, o: FloatArray
) -> None:
    """Put a twin_tube_base_valve's base into one step's outputs ``o``, which :func:`fill_outputs`
    wrote for the piston alone with the compression chamber at the reservoir's pressure P_k
    (docs/physics.md 17): every chamber and node moves by the base's offset, P_c = P_k + dP_base in
    compression (the base circuit of row ``pb`` at its solved ``regime`` and unknown ``th``) and
    P_c = P_k - dP_check in rebound (:func:`base_refill_drop`); then the force of eq 4.3 and the
    cavitation margin are taken again from the moved pressures.

    The volume balance behind it (the base passes A_rod v, the piston A_r v) is this project's,
    derived in docs/physics.md 17 for the conventional twin tube that C. R. Meissen's thesis,
    *Development and Validation of a Physical Model for a Modern Twin Tube Damper*, describes in
    section 2.2 (a monotube with a foot valve, which "increases the pressure in the compression and
    rebound chambers during compression"; traditional twin tubes are "similar")."""
    p_k = o[O_P_C]
    absv = abs(v)
    if dirn > 0.0:
        q, _, drop, _, s, q_v, q_b, y = circuit_state(pb, CIRCUIT_BASE, regime, th)
        offset = drop
        o[O_Q_BASE] = q
        o[O_Q_V_BASE] = q_v
        o[O_Q_B_BASE] = q_b
        o[O_BASE_LIFT] = y
        o[O_P_V_BASE] = p_k + s  # orifice first: P_c -> orifice -> P_vb -> valve / bleed -> P_k
        o[O_DP_BASE] = drop
    else:
        drop = base_refill_drop(p, absv)
        offset = -drop
        o[O_Q_BASE] = -p[A_ROD] * absv
        o[O_Q_V_BASE] = 0.0
        o[O_Q_B_BASE] = 0.0
        o[O_BASE_LIFT] = 0.0
        o[O_P_V_BASE] = p_k - drop  # the base valve is shut: its node is the chamber's
        o[O_DP_BASE] = drop
    p_c = o[O_P_C] + offset
    p_r = o[O_P_R] + offset
    p_v = o[O_P_V] + offset
    p_t = o[O_P_T] + offset
    o[O_P_C] = p_c
    o[O_P_R] = p_r
    o[O_P_V] = p_v
    o[O_P_T] = p_t
    force = p_c * p[A_C] - p_r * p[A_R] + friction_force(p, v) + p[MASS] * a  # eq 4.3
    o[O_FORCE] = force
    o[O_FORCE_NET] = force - p[STATIC_FORCE_REF]
    lowest = min(min(p_c, p_r), min(p_v, p_t))
    o[O_CAVITATION] = 1.0 if lowest < p[P_VAP_GAUGE] else 0.0
    o[O_MARGIN] = lowest - p[P_VAP_GAUGE]


@njit(cache=True)
def gas_pressure(p: FloatArray, x: float) -> float:
    """Gas pressure, gauge [Pa], at rod position x (eq 4.31 on absolute pressure, polytropic)."""
    v_ref = p[GAS_V_REF]
    volume = v_ref - p[A_ROD] * (x - p[GAS_X_REF])
    pressure_pa: float = p[GAS_P_REF_ABS] * (v_ref / volume) ** p[GAS_N] - ATMOSPHERIC_PRESSURE_PA
    return pressure_pa


@njit(cache=True)
def friction_force(p: FloatArray, v: float) -> float:
    """Friction F_f of eq 4.3 [N] at rod velocity v [m/s] (+ = compression).

    Coulomb (the thesis; FRIC_V = 0): +F_fc for v > 0, -F_fr for v < 0, 0 at v = 0. Smooth
    (docs/physics.md 12.6): F_f = F (1 + (r - 1) exp(-(v / v_s)^2)) tanh(v / v_f) [N], F the
    sliding friction of the direction [N], v_f and v_s [m/s], r [-]: the tanh-regularised Coulomb
    law with a Stribeck term of Andersson, Soderberg and Bjorklund, "Friction models for sliding
    dry, boundary and lubricated contacts" (2007), with the Gaussian Stribeck curve of
    Armstrong-Helouvry, Dupont and Canudas de Wit, "A survey of models, analysis tools and
    compensation methods for the control of machines with friction" (1994). It tends to the
    Coulomb value at every v != 0 as v_f -> 0.
    """
    if v > 0.0:
        sliding: float = p[FRIC_C]
    elif v < 0.0:
        sliding = p[FRIC_R]
    else:
        return 0.0
    v_f = p[FRIC_V]
    if v_f <= 0.0:
        return sliding if v > 0.0 else -sliding
    law = sliding * math.tanh(v / v_f)
    excess = p[FRIC_STRIBECK]
    if excess > 0.0:
        ratio = v / p[FRIC_V_STRIBECK]
        law *= 1.0 + excess * math.exp(-ratio * ratio)
    return law


@njit(cache=True)
def fill_outputs(
    p: FloatArray,
    b: int,
    dirn: float,
    regime: int,
    th: float,
    v: float,
    x: float,
    a: float,
    q_prev: float,
    dt: float,
    inertia_on: bool,
    o: FloatArray,
) -> None:
    """Write one step's physical outputs into the row ``o`` (signed: + = compression)."""
    q, _, drop, _, s, q_v, q_b, y = circuit_state(p, b, regime, th)
    dp, _ = passage_drop(p, q, q_prev, dt, inertia_on)
    dpist = drop + dp
    absv = abs(v)
    q_leak = p[LEAK_P] * dpist + p[LEAK_C] * absv
    p_gas = gas_pressure(p, x)
    p_known = p_gas + p[GAS_INERTIA] * a  # eqs 4.34 / 4.35
    twin = p[TWIN] > 0.5
    # A twin tube's valving empties into the gas junction; the chamber that refills sits below it
    # by its check valve's drop (docs/physics.md 14.5), which the piston's leak also sees.
    check = refill_check_drop(p, b, absv) if twin else 0.0
    if check > 0.0:
        q_leak += p[LEAK_P] * check
    if twin and dirn > 0:
        p_r = p_known - check
        p_c = p_known + dpist
    elif twin:
        p_c = p_known - check
        p_r = p_known + dpist
    else:
        p_c = p_known
        p_r = p_c - dirn * dpist
    p_up = p_c if dirn > 0 else p_r
    d_o = drop - s
    if twin and dirn < 0:  # rebound: passage between rebound chamber and valves
        p_t = p_up - dp
        p_v = p_t - d_o
    else:
        p_v = p_up - d_o
        p_t = p_v - s
    friction = friction_force(p, v)
    force = p_c * p[A_C] - p_r * p[A_R] + friction + p[MASS] * a  # eq 4.3
    lowest = min(min(p_c, p_r), min(p_v, p_t))
    o[O_FORCE] = force
    o[O_FORCE_NET] = force - p[STATIC_FORCE_REF]
    o[O_P_C] = p_c
    o[O_P_R] = p_r
    o[O_P_GAS] = p_gas
    o[O_P_V] = p_v
    o[O_P_T] = p_t
    o[O_Q_V] = dirn * q_v
    o[O_Q_B] = dirn * q_b
    o[O_Q_LEAK] = dirn * q_leak
    o[O_Q_TOTAL] = dirn * p[b + A_FLOW] * absv
    o[O_LIFT] = y
    o[O_OPEN] = 1.0 if y > 0.0 else 0.0
    o[O_CAVITATION] = 1.0 if lowest < p[P_VAP_GAUGE] else 0.0
    o[O_REGIME] = regime
    o[O_Q_PASSAGE] = dirn * q
    o[O_REYNOLDS] = p[PASS_RE_PER_Q] * abs(q)
    o[O_MARGIN] = lowest - p[P_VAP_GAUGE]
    o[O_DP_PASSAGE] = dp


@njit(cache=True)
def _init_summary(summ: FloatArray) -> None:
    summ[:] = 0.0
    summ[S_PEAK_COMP] = -np.inf
    summ[S_PEAK_REB] = np.inf
    summ[S_MIN_MARGIN] = np.inf
    summ[S_MAX_DP_PASSAGE] = 0.0


@njit(cache=True)
def _begin_block(summ: FloatArray, fail: FloatArray, state: FloatArray) -> None:
    """Start a block: summary reset, no failure, and a state of no previous step (every march's):
    no passage flow, no regime or direction yet, chambers at their first step's pressure (solved
    steady), no vapour, the valve at rest on its seat."""
    _init_summary(summ)
    fail[F_STEP] = -1.0
    fail[F_CAUSE] = FAIL_UNKNOWN
    state[:] = 0.0
    state[ST_REGIME] = -1.0
    state[ST_REGIME_OTHER] = -1.0


@njit(cache=True)
def _accumulate(summ: FloatArray, o: FloatArray, v: float, work: float) -> None:
    f_net = o[O_FORCE_NET]
    if v > 0.0:
        summ[S_PEAK_COMP] = max(summ[S_PEAK_COMP], f_net)
        summ[S_STEPS_COMP] += 1.0
        summ[S_OPEN_COMP] += o[O_OPEN]
        summ[S_MAX_LIFT_COMP] = max(summ[S_MAX_LIFT_COMP], o[O_LIFT])
    elif v < 0.0:
        summ[S_PEAK_REB] = min(summ[S_PEAK_REB], f_net)
        summ[S_STEPS_REB] += 1.0
        summ[S_OPEN_REB] += o[O_OPEN]
        summ[S_MAX_LIFT_REB] = max(summ[S_MAX_LIFT_REB], o[O_LIFT])
    summ[S_WORK] += work
    summ[S_MAX_ITER] = max(summ[S_MAX_ITER], o[O_ITERATIONS])
    summ[S_SUM_ITER] += o[O_ITERATIONS]
    summ[S_MIN_MARGIN] = min(summ[S_MIN_MARGIN], o[O_MARGIN])
    summ[S_CAV_STEPS] += o[O_CAVITATION]
    summ[S_MAX_DP_PASSAGE] = max(summ[S_MAX_DP_PASSAGE], abs(o[O_DP_PASSAGE]))
    summ[S_MAX_RE] = max(summ[S_MAX_RE], o[O_REYNOLDS])


@njit(cache=True)
def gas_law_floor_pa(p: FloatArray) -> float:
    """Absolute pressure below which the entrained gas expands no further [Pa]: the vapour
    pressure, or GAS_LAW_FLOOR_PA if that is lower."""
    floor: float = max(p[P_VAP_GAUGE] + ATMOSPHERIC_PRESSURE_PA, GAS_LAW_FLOOR_PA)
    return floor


@njit(cache=True)
def compressed_volume(p: FloatArray, volume_m3: float, p_gauge: float) -> tuple[float, float]:
    """Volume [m^3] the rebound chamber's oil has lost to compression at gauge pressure ``p_gauge``
    [Pa], up to a constant, and its derivative, the chamber's compliance C [m^3/Pa].

    Per unit oil volume, c(P) = 1/B_l + X_0 (P_0/P)^(1/n) / (n P) on absolute pressure P (oil of
    bulk modulus B_l with free gas bubbles X_0 at P_0 = 1 atm, polytropic exponent n: the
    liquid-plus-gas law of Merritt, *Hydraulic Control Systems*, 1967, as reviewed by Gholizadeh,
    Burton and Schoenau, "Fluid bulk modulus: a literature survey", 2011), whose integral is
    g(P) = P/B_l - X_0 (P_0/P)^(1/n); the tube and seals add C_w P. Below GAS_LAW_FLOOR_PA the law
    continues as its tangent (docs/physics.md 12.8).
    """
    inv_b, x0, n, wall = p[COMP_INV_B], p[COMP_GAS_X0], p[COMP_GAS_N], p[COMP_WALL]
    p_abs = p_gauge + ATMOSPHERIC_PRESSURE_PA
    at = max(p_abs, gas_law_floor_pa(p))
    per, dper = at * inv_b, inv_b
    if x0 > 0.0:
        ratio = ATMOSPHERIC_PRESSURE_PA / at
        gas = x0 * (ratio if n == 1.0 else ratio ** (1.0 / n))  # isothermal bubbles skip the power
        per -= gas
        dper += gas / (n * at)
    if p_abs < at:
        # Below the floor the bubbles are not followed further: the oil alone, so that a solve
        # beyond absolute zero (cavitation 'flag') absorbs no more volume than the gas held at it.
        per += inv_b * (p_abs - at)
        dper = inv_b
    return volume_m3 * per + wall * p_gauge, volume_m3 * dper + wall


@njit(cache=True)
def bulk_modulus_pa(p: FloatArray, p_gauge: float) -> float:
    """Effective (tangent) bulk modulus of the oil with its entrained gas at gauge pressure
    ``p_gauge`` [Pa]: B_e = (1 + X) / (1/B_l + X / (n P)), X = X_0 (P_0/P)^(1/n) the gas per oil
    volume at absolute P (docs/physics.md 12.8); 0 with compressibility off."""
    inv_b, x0, n = p[COMP_INV_B], p[COMP_GAS_X0], p[COMP_GAS_N]
    if inv_b == 0.0:
        return 0.0
    at = max(p_gauge + ATMOSPHERIC_PRESSURE_PA, gas_law_floor_pa(p))
    x = x0 * (ATMOSPHERIC_PRESSURE_PA / at) ** (1.0 / n) if x0 > 0.0 else 0.0
    modulus: float = (1.0 + x) / (inv_b + x / (n * at))
    return modulus


# What the compliant residual balances: the volume (mode 0) or the drop against a target (mode 1).
BALANCE, DROP_TARGET = 0, 1

ChamberPath = tuple[float, float, float, float, float, float]
"""What a chamber's path to the reservoir adds to its circuit in :func:`compliant_residual`, by the
PATH_* indices: the passage in series (1.0, a twin tube's), its fluid inertia on this step (1.0),
the path's column's previous flow along it [m^3/s], the step [s], and the refill check valve's
opening pressure P_k [Pa gauge] and constant C [m^3/s per sqrt(Pa)] (0: ideal, or none)."""
PATH_PASSAGE, PATH_INERTIA, PATH_Q_PREV, PATH_DT, PATH_CHECK_OPENS, PATH_CHECK = range(6)
NO_PATH: ChamberPath = (0.0, 0.0, 0.0, 1.0, 0.0, 0.0)
"""A monotube's rebound chamber: its circuit alone."""


@njit(cache=True)
def compliant_residual(
    p: FloatArray,
    b: int,
    regime: int,
    th: float,
    mode: int,
    sign: float,
    p_base: float,
    volume: float,
    v_comp_prev: float,
    inv_dt: float,
    target_flow: float,
    target_drop: float,
    path: ChamberPath,
) -> tuple[float, float]:
    """Residual and derivative of one chamber's balance in its circuit's frame: drop >= 0 across
    the circuit (and a twin tube's passage, with its fluid inertia on the path's own column, when
    ``path`` says so), the chamber at P = p_base + sign drop (docs/physics.md 12.8). Below the
    path's refill check valve's opening pressure P_k the chamber also refills through it,
    Q_in = C sqrt(P_k - P) (14.5), which takes from r.

    BALANCE, backward Euler on the chamber's oil:
        r = Q_ext + LEAK_P drop + sign (Vc(P) - Vc(P_prev)) / dt - target_flow,
    target_flow the flow the chamber's balance asks of its circuit at zero drop [m^3/s] (a
    monotube's rebound chamber: sign = -dirn, target = dirn ((A_r - LEAK_C) v + V_vap,prev / dt)).
    r rises with the regime unknown, since Vc rises with pressure. DROP_TARGET: r = drop - target [Pa].
    """
    q, dq, drop, ddrop, _s, _q_v, _q_b, _y = circuit_state(p, b, regime, th)
    if path[PATH_PASSAGE] > 0.5:
        dp, ddp = passage_drop(p, q, path[PATH_Q_PREV], path[PATH_DT], path[PATH_INERTIA] > 0.5)
        drop += dp
        ddrop += ddp * dq
    if mode == DROP_TARGET:
        return drop - target_drop, ddrop
    pressure = p_base + sign * drop
    v_comp, compliance = compressed_volume(p, volume, pressure)
    leak_p = p[LEAK_P]
    r = q + leak_p * drop + sign * (v_comp - v_comp_prev) * inv_dt - target_flow
    dr = dq + (leak_p + compliance * inv_dt) * ddrop
    check = path[PATH_CHECK]
    if check > 0.0 and pressure < path[PATH_CHECK_OPENS]:
        root = math.sqrt(path[PATH_CHECK_OPENS] - pressure)
        r -= check * root
        dr += sign * check * ddrop / (2.0 * root)
    return r, dr


@njit(cache=True)
def solve_compliant(
    p: FloatArray,
    b: int,
    mode: int,
    sign: float,
    p_base: float,
    volume: float,
    v_comp_prev: float,
    inv_dt: float,
    target_flow: float,
    target_drop: float,
    path: ChamberPath,
    upper: float,
    tol_r: float,
    guess_regime: int,
    guess: float,
    eps: float,
    max_it: int,
) -> StepSolution:
    """:func:`solve_step` for :func:`compliant_residual`: the regime whose interval brackets the
    root, then Newton kept inside the bracket by bisection. ``upper`` bounds the root of the
    ON_STOP unknown: the flow -r(drop = 0) in BALANCE (every other term of r rises from 0), and
    C_o sqrt(target) in DROP_TARGET (the orifice alone drops th^2 / C_o^2 at the stop)."""
    th_crack = crack_flow(p, b)
    r_crack, _ = compliant_residual(
        p, b, CLOSED, th_crack, mode, sign, p_base, volume, v_comp_prev, inv_dt, target_flow, target_drop, path
    )
    y_max = p[b + Y_MAX]
    if r_crack >= 0.0:
        regime, lo, hi = CLOSED, 0.0, th_crack
        x0 = 0.5 * th_crack
    else:
        r_stop, _ = compliant_residual(
            p, b, OPEN, y_max, mode, sign, p_base, volume, v_comp_prev, inv_dt, target_flow, target_drop, path
        )
        if r_stop >= 0.0:
            regime, lo, hi = OPEN, 0.0, y_max
            x0 = y_max * (-r_crack) / (r_stop - r_crack)
        else:
            q_stop, _, _, _, _, q_v_stop, _, _ = circuit_state(p, b, OPEN, y_max)
            lo = q_stop if p[b + TOPOLOGY] < 0.5 else q_v_stop
            hi = max(upper, lo)
            regime = ON_STOP
            x0 = 0.5 * (lo + hi)
    x = guess if (guess_regime == regime and lo <= guess <= hi) else x0
    r = 0.0
    it = 0
    # With a cracking refill on the path the residual's slope is unbounded at its opening pressure,
    # where Newton's steps shrink towards nothing: bisect when two steps have not halved the bracket.
    safeguard = path[PATH_CHECK] > 0.0
    width_before = width_last = math.inf
    while it < max_it:
        it += 1
        r, dr = compliant_residual(
            p, b, regime, x, mode, sign, p_base, volume, v_comp_prev, inv_dt, target_flow, target_drop, path
        )
        if abs(r) <= tol_r:
            return regime, x, it, r, tol_r, True
        if r < 0.0:
            lo = x
        else:
            hi = x
        xn = x - r / dr if dr > 0.0 else lo - 1.0
        if not (lo < xn < hi) or (safeguard and hi - lo > 0.5 * width_before):
            xn = 0.5 * (lo + hi)
        width_before, width_last = width_last, hi - lo
        tol_x = eps * max(abs(x), 1e-300)
        if abs(xn - x) <= tol_x and hi - lo <= 4.0 * tol_x:
            r, _ = compliant_residual(
                p, b, regime, xn, mode, sign, p_base, volume, v_comp_prev, inv_dt, target_flow, target_drop, path
            )
            return regime, xn, it, r, tol_r, True
        x = xn
    return regime, x, it, r, tol_r, False


GAUSS_SEIDEL_SWEEPS = 200
"""Most sweeps (a compression solve, then a rebound solve) in one step of a twin tube [-]. The two
chambers couple only through the piston leak; a plain Gauss-Seidel sweep contracts by
LEAK_P / (LEAK_P + C / dt + dQ/dP) < 1, which a steady first step with a closed, fine bleed and a
wide gap brings near 1, so the sweeps are steered by regula falsi on the coupling pressure (see
:func:`march_twin_compliant`); a step that needs more fails naming itself (docs/physics.md 12.8)."""


ChamberSolution = tuple[float, int, float, float, int, float, float, bool]
"""What :func:`solve_chamber` returns: (pressure [Pa gauge], regime (-1: no circuit flow), regime
unknown, circuit flow [m^3/s], iterations, residual, tolerance, converged)."""


@njit(cache=True)
def refilling_residual(
    p: FloatArray,
    pressure: float,
    p_res: float,
    volume: float,
    v_comp_prev: float,
    inv_dt: float,
    target_flow: float,
    opens: float,
    check: float,
) -> tuple[float, float]:
    """Balance r [m^3/s] and dr/dP of a twin tube chamber whose circuit carries no flow, at gauge
    ``pressure`` [Pa]: the piston leak, the compression term and the refill Q_in = C sqrt(P_k - P)
    below the check valve's opening pressure P_k = ``opens`` (docs/physics.md 12.8, 14.5)."""
    v_comp, compliance = compressed_volume(p, volume, pressure)
    r = p[LEAK_P] * (pressure - p_res) + (v_comp - v_comp_prev) * inv_dt - target_flow
    dr = p[LEAK_P] + compliance * inv_dt
    if pressure < opens:
        root = math.sqrt(opens - pressure)
        r -= check * root
        dr += 0.5 * check / root
    return r, dr


@njit(cache=True)
def solve_refilling(
    p: FloatArray,
    p_res: float,
    volume: float,
    v_comp_prev: float,
    inv_dt: float,
    target_flow: float,
    opens: float,
    check: float,
    p_high: float,
    tol_r: float,
    eps: float,
    max_it: int,
) -> tuple[float, int, float, bool]:
    """Pressure [Pa gauge] of a chamber shut from its circuit, between the refill that a cracking
    check valve lets in below ``opens`` and ``p_high``, at which the balance is >= 0:
    (pressure, iterations, residual, converged). :func:`refilling_residual` rises with P, so the
    root is bracketed: at P_low the refill alone exceeds everything else the balance holds at
    p_high, since those terms rise with P."""
    r_high, _ = refilling_residual(p, p_high, p_res, volume, v_comp_prev, inv_dt, target_flow, opens, check)
    rest = r_high + (check * math.sqrt(opens - p_high) if p_high < opens else 0.0)
    lo = min(opens, p_high) - ((max(rest, 0.0) + tol_r) / check) ** 2
    hi = p_high
    x = min(max(opens, lo), hi)
    r = 0.0
    it = 0
    width_before = width_last = math.inf
    while it < max_it:
        it += 1
        r, dr = refilling_residual(p, x, p_res, volume, v_comp_prev, inv_dt, target_flow, opens, check)
        if abs(r) <= tol_r:
            return x, it, r, True
        if r < 0.0:
            lo = x
        else:
            hi = x
        xn = x - r / dr if dr > 0.0 else 0.5 * (lo + hi)
        # Bisect when two steps have not halved the bracket: just below the opening pressure the
        # refill's slope is unbounded and Newton's steps shrink towards nothing.
        if not (lo < xn < hi) or hi - lo > 0.5 * width_before:
            xn = 0.5 * (lo + hi)
        width_before, width_last = width_last, hi - lo
        if hi - lo <= 4.0 * eps * max(abs(x), 1.0):
            return xn, it, r, True
        x = xn
    return x, it, r, False


@njit(cache=True)
def coasting_flow(
    p: FloatArray,
    b: int,
    q_prev: float,
    dt: float,
    guess_regime: int,
    guess: float,
    eps: float,
    delta: float,
    max_it: int,
) -> tuple[int, float, int, bool]:
    """The flow of zero drop along a chamber's path whose column moved at ``q_prev`` > 0 [m^3/s] the
    step before, decelerating against the circuit and the passage's viscous loss (docs/physics.md
    12.8): (regime, unknown, iterations, converged). It does not depend on the chamber's balance, so
    a step computes it once for all its coupling evaluations, from the chamber's last state (a
    coasting column's flow falls by a like ratio each step, so the last one is a near guess)."""
    path: ChamberPath = (1.0, 1.0, q_prev, dt, 0.0, 0.0)
    regime, th, iters, _, _, ok = solve_compliant(
        p,
        b,
        DROP_TARGET,
        1.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        path,
        q_prev,
        delta * p[PASS_INERTANCE] * q_prev / dt,
        guess_regime,
        guess,
        eps,
        max_it,
    )
    return regime, th, iters, ok


@njit(cache=True)
def solve_chamber(
    p: FloatArray,
    b: int,
    check_at: int,
    p_res: float,
    volume: float,
    v_comp_prev: float,
    inv_dt: float,
    target_flow: float,
    scale: float,
    q_prev: float,
    dt: float,
    inertia_on: bool,
    coast: FloatArray,
    guess_regime: int,
    guess: float,
    eps: float,
    delta: float,
    max_it: int,
) -> ChamberSolution:
    """One twin tube chamber over its circuit and the passage to the reservoir at ``p_res`` (gauge
    [Pa]), refilled from it through the check valve at ``check_at`` (docs/physics.md 12.8).

    The path's flow q >= 0 sets the chamber at P = P_res + drop(q), the passage's fluid inertia on
    the path's own column, of previous flow ``q_prev``. The chamber's balance, with the refill, rises
    with P, and the flow q(P) the path carries rises with P too (0 while P <= P_res + drop(0+)), so
    the state is unique and one of:
    - draining: q > 0, the bracketed solve of :func:`solve_compliant` on the circuit's unknown;
    - on an ideal check valve: P = P_res, with q = 0, or with the decelerating column's flow that
      makes drop(q) = 0 where the draining root would sit below P_res (the column coasts out while
      the chamber refills). That flow (:func:`coasting_flow`) depends on the step alone: ``coast``
      (regime, unknown; regime -2 = not yet solved this step) keeps it for the step's
      other coupling evaluations;
    - shut from its circuit behind a cracking check valve: q = 0, P from :func:`solve_refilling`.
    """
    opens, check = p_res - p[check_at + P_CRACK], p[check_at + C_CHECK]
    inertia = inertia_on and p[PASS_INERTANCE] > 0.0
    v_comp_res, _ = compressed_volume(p, volume, p_res)
    r_res = (v_comp_res - v_comp_prev) * inv_dt - target_flow  # the balance at P_res, no flow
    tol = delta * (scale + abs(r_res))
    # A coasting column's flow decays geometrically and never reaches 0: below the flow tolerance
    # it is taken to have stopped, as round-off would lose it.
    column = q_prev if (inertia and q_prev > tol) else 0.0
    coasting = column > 0.0
    path: ChamberPath = (1.0, 1.0 if inertia else 0.0, column, dt, opens, check)
    upper = max(-r_res, column)  # r >= q + r_res once drop(q) >= 0, which q >= column ensures
    # The chamber's balance with no circuit flow at the path's P(0+), below P_res by a moving
    # column's deceleration (with an ideal check valve, C = 0, no refill term); r_res without one.
    p_zero, r_zero = p_res, r_res
    if coasting or check > 0.0:
        p_zero = p_res - p[PASS_INERTANCE] * column / dt
        r_zero, _ = refilling_residual(p, p_zero, p_res, volume, v_comp_prev, inv_dt, target_flow, opens, check)
    if check <= 0.0:
        if coasting:
            # The draining root, unless none lies above zero flow; below P_res the column pulls the
            # chamber onto its check valve, and the circuit carries the coasting flow.
            iters = 0
            if r_zero < 0.0:
                solution = drain_chamber(
                    p,
                    b,
                    p_res,
                    volume,
                    v_comp_prev,
                    inv_dt,
                    target_flow,
                    path,
                    upper,
                    tol,
                    guess_regime,
                    guess,
                    eps,
                    max_it,
                )
                if not solution[7] or solution[0] >= p_res:
                    return solution
                iters = solution[4]
            if coast[0] < -1.5:
                coast[0], coast[1], it_s, ok_s = coasting_flow(
                    p, b, column, dt, guess_regime, guess, eps, delta, max_it
                )
                iters += it_s
                if not ok_s:
                    return p_res, int(coast[0]), coast[1], 0.0, iters, 0.0, tol, False
            q_s = circuit_state(p, b, int(coast[0]), coast[1])[0]
            return p_res, int(coast[0]), coast[1], q_s, iters, 0.0, tol, True
        if r_res >= 0.0:
            return p_res, -1, 0.0, 0.0, 0, 0.0, 0.0, True  # regime -1: on the check valve, no circuit flow
    elif r_zero >= 0.0:  # behind a cracking check valve, shut or refilling
        pressure, iters, res, ok = solve_refilling(
            p, p_res, volume, v_comp_prev, inv_dt, target_flow, opens, check, p_zero, tol, eps, max_it
        )
        return pressure, -1, 0.0, 0.0, iters, res, tol, ok
    return drain_chamber(
        p, b, p_res, volume, v_comp_prev, inv_dt, target_flow, path, upper, tol, guess_regime, guess, eps, max_it
    )


@njit(cache=True)
def drain_chamber(
    p: FloatArray,
    b: int,
    p_res: float,
    volume: float,
    v_comp_prev: float,
    inv_dt: float,
    target_flow: float,
    path: ChamberPath,
    upper: float,
    tol: float,
    guess_regime: int,
    guess: float,
    eps: float,
    max_it: int,
) -> ChamberSolution:
    """:func:`solve_chamber`'s draining state: the bracketed solve of :func:`solve_compliant` on
    the circuit's unknown, and the chamber's pressure P_res + drop along the path."""
    regime, th, iters, res, tol, ok = solve_compliant(
        p,
        b,
        BALANCE,
        1.0,
        p_res,
        volume,
        v_comp_prev,
        inv_dt,
        target_flow,
        0.0,
        path,
        upper,
        tol,
        guess_regime,
        guess,
        eps,
        max_it,
    )
    q, _, drop, _, _, _, _, _ = circuit_state(p, b, regime, th)
    dp, _ = passage_drop(p, q, path[PATH_Q_PREV], path[PATH_DT], path[PATH_INERTIA] > 0.5)
    return p_res + drop + dp, regime, th, q, iters, res, tol, ok


@njit(cache=True)
def march_twin_compliant(
    p: FloatArray,
    t: FloatArray,
    x: FloatArray,
    v: FloatArray,
    a: FloatArray,
    periodic: bool,
    block_start: int,
    start: int,
    stop: int,
    eps: float,
    delta: float,
    max_it: int,
    store: bool,
    out: FloatArray,
    summ: FloatArray,
    fail: FloatArray,
    state: FloatArray,
) -> None:
    """:func:`march` for a twin tube whose two chamber pressures are states (docs/physics.md 12.8).

    Each chamber drains to the reservoir (the gas, eqs 4.31, 4.34) through its circuit and the
    passage, whose fluid inertia acts on each path's own column (its previous flow carried in the
    state), and refills from it through its check valve: an ideal one keeps it at or above the
    reservoir, a cracking one (docs/physics.md 14.5) opens below P_res - P_crack (:func:`solve_chamber`):
        C: Vc_c'(P_c) = A_c v - Q_comp - Q_lp + Q_in,c,    R: Vc_r'(P_r) = -A_r v + Q_lp - Q_reb + Q_in,r,
    Q_lp = LEAK_P (P_c - P_r) + LEAK_C v the piston leak (eq 4.27), the only coupling. A step solves
    the chambers in turn, each by its bracketed scalar solve given the other's pressure (block
    Gauss-Seidel), until the leak flow the compression chamber assumed differs from the final one by
    at most the residual tolerance. The first step of a block starts steady (no compliance term).
    """
    n = t.shape[0]
    o = np.zeros(N_OUT)  # zeros: the columns of the layouts this march does not solve (base valve)
    if start == block_start:
        _begin_block(summ, fail, state)
    elif fail[F_STEP] >= 0.0:
        return
    p_c_prev, p_r_prev = state[ST_P_OTHER], state[ST_P_SOLVED]
    reg_c, th_c = int(state[ST_REGIME_OTHER]), state[ST_UNKNOWN_OTHER]
    reg_r, th_r = int(state[ST_REGIME]), state[ST_UNKNOWN]
    q_c_prev, q_r_prev = state[ST_Q_PREV], state[ST_Q_PREV_OTHER]
    a_c, a_r, leak_p, leak_c, p_vap = p[A_C], p[A_R], p[LEAK_P], p[LEAK_C], p[P_VAP_GAUGE]
    b_c, b_r = CIRCUIT_BASE, CIRCUIT_BASE + CIRCUIT_SIZE
    # The rebound chamber refills in compression, through the compression valving's check valve,
    # and the compression chamber in rebound (kernel.refill_check_drop).
    check_c, check_r = CHECK_BASE + CHECK_SIZE, CHECK_BASE
    ideal_r = p[check_r + C_CHECK] <= 0.0
    coast_c, coast_r = np.empty(2), np.empty(2)  # each chamber's coasting flow of the step (solve_chamber)
    for k in range(start, stop):
        vk = v[k]
        dt = (t[k] - t[k - 1]) if k > 0 else (t[1] - t[0])
        steady = k == block_start
        inv_dt = 0.0 if steady else 1.0 / dt
        p_res = gas_pressure(p, x[k]) + p[GAS_INERTIA] * a[k]  # eqs 4.34 / 4.35
        volume_c = p[VOL_C0] + p[VOL_C_PER_X] * x[k]
        volume_r = p[VOL_R0] + p[VOL_R_PER_X] * x[k]
        v_comp_c_prev, _ = compressed_volume(p, volume_c, p_c_prev)
        v_comp_r_prev, _ = compressed_volume(p, volume_r, p_r_prev)
        scale = a_c * abs(vk)
        # The coupling unknown is the rebound pressure the compression solve assumes: h(P) = G(P) - P,
        # G the rebound pressure that the two solves in turn give, falls strictly with P (G rises with
        # slope < 1), and h(P_res) >= 0 where an ideal check valve keeps G >= P_res (a cracking one
        # lets G fall below: the lower end is then searched for). So its root is bracketed and regula
        # falsi (Illinois) finds it, however strong the leak coupling.
        inertia_on = not steady
        coast_c[0] = coast_r[0] = -2.0  # the coasting flows not yet solved this step
        iters, ok, converged = 0, True, False
        if steady:
            guess = p_res
        else:
            guess = max(p_r_prev, p_res) if ideal_r else p_r_prev
        down = 0.0
        width_before = width_last = math.inf
        lo, h_lo, hi, h_hi = p_res, -1.0, 0.0, 1.0  # h_lo < 0 / h_hi > 0: that end not yet known
        x_try = guess
        res = tol = mismatch = 0.0
        limit = 0.0
        side = 0
        p_c = p_r = p_res
        for _evaluation in range(GAUSS_SEIDEL_SWEEPS):
            target_c = (a_c - leak_c) * vk - leak_p * (p_res - x_try)
            p_c, reg_c, th_c, q_c, it_c, res_c, tol_c, ok_c = solve_chamber(
                p,
                b_c,
                check_c,
                p_res,
                volume_c,
                v_comp_c_prev,
                inv_dt,
                target_c,
                scale,
                q_c_prev,
                dt,
                inertia_on,
                coast_c,
                reg_c,
                th_c,
                eps,
                delta,
                max_it,
            )
            target_r = -(a_r - leak_c) * vk + leak_p * (p_c - p_res)
            p_r, reg_r, th_r, q_r, it_r, res_r, tol_r, ok_r = solve_chamber(
                p,
                b_r,
                check_r,
                p_res,
                volume_r,
                v_comp_r_prev,
                inv_dt,
                target_r,
                scale,
                q_r_prev,
                dt,
                inertia_on,
                coast_r,
                reg_r,
                th_r,
                eps,
                delta,
                max_it,
            )
            iters += it_c + it_r
            res, tol = (res_c, tol_c) if abs(res_c) >= abs(res_r) else (res_r, tol_r)
            if not (ok_c and ok_r):
                ok = False
                break
            h = p_r - x_try
            mismatch = leak_p * abs(h)  # the leak flow the compression solve got wrong [m^3/s]
            limit = delta * (scale + abs(target_c) + abs(target_r))
            if mismatch <= limit:
                converged = True
                break
            x_last, h_last = (lo, h_lo) if h > 0.0 else (hi, h_hi)  # the previous point on this side
            if h > 0.0:
                if side == 1:
                    h_hi *= 0.5  # Illinois: the kept end's value halved after two steps on one side
                lo, h_lo, side = x_try, h, 1
            else:
                if side == -1:
                    h_lo *= 0.5
                hi, h_hi, side = x_try, h, -1
            if h_hi > 0.0:  # no end with h < 0 yet: go past the root the last two points point to
                step = 2.0 * h + 1.0
                if h_last > h and x_last < x_try:
                    step = max(step, 1.5 * h * (x_try - x_last) / (h_last - h))
                x_next = lo + step
            elif h_lo < 0.0 and ideal_r:  # the guess overshot: the check valve's end h(P_res) >= 0 is the other
                x_next = p_res
            elif h_lo < 0.0:  # overshot, and no known end below: step down, at least doubling
                down = max(2.0 * abs(h) + 1.0, 2.0 * down)
                if h_last < h and x_last > x_try:  # past the root the last two points point to
                    down = max(down, 1.5 * h * (x_try - x_last) / (h - h_last))
                x_next = hi - down
            else:
                x_next = hi - h_hi * (hi - lo) / (h_hi - h_lo)
                # Bisect when two evaluations have not halved the bracket: near a kink of h (a
                # chamber switching between its check valve and its circuit) the secant crawls.
                if not lo < x_next < hi or hi - lo > 0.5 * width_before:
                    x_next = 0.5 * (lo + hi)
                width_before, width_last = width_last, hi - lo
            if x_next == x_try:
                # No float between the ends: with h continuous the mismatch is then the rounding of
                # the two chamber solves (COLLAPSE_SLACK). A jump of h (a circuit whose drop falls as
                # its valve opens: the flow force of eq 4.21) leaves it far above, and the step fails
                # naming that cause.
                converged = mismatch <= COLLAPSE_SLACK * limit
                if converged:
                    res, tol = mismatch, limit  # reported: the summary's largest relative residual
                else:
                    fail[F_CAUSE] = FAIL_COUPLING_JUMP
                break
            x_try = x_next
        if ok and not converged:
            ok, res, tol = False, mismatch, limit
            if h_lo > 0.0 and h_hi < 0.0:
                # Bracketed and bisected at least every other evaluation, yet not closed: the ends
                # alternate at adjacent floats across a jump of h.
                fail[F_CAUSE] = FAIL_COUPLING_JUMP
        if not ok:
            fail[F_STEP] = k
            fail[F_RESIDUAL] = res
            fail[F_TOLERANCE] = tol
            fail[F_ITERATIONS] = iters
            return
        # Outputs: the circuit carrying the larger flow is the active one (section 8).
        dirn = 1.0 if (q_c > q_r or (q_c == q_r and vk >= 0.0)) else -1.0
        b, regime, th = (b_c, reg_c, th_c) if dirn > 0.0 else (b_r, reg_r, th_r)
        column = q_c_prev if dirn > 0.0 else q_r_prev
        dp = 0.0
        if regime >= 0:
            q, _, drop, _, s, q_v, q_b, y = circuit_state(p, b, regime, th)
            dp, _ = passage_drop(p, q, column, dt, inertia_on)
        else:  # the chamber sits on its check valve, or behind a cracking one: no flow through its circuit
            regime, q, drop, s, q_v, q_b, y = CLOSED, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
        d_o = drop - s
        if dirn > 0.0:  # compression: valves, then the passage to the reservoir
            p_v = p_c - d_o
            p_t = p_v - s
        else:  # rebound: the passage between the rebound chamber and the valves
            p_t = p_r - dp
            p_v = p_t - d_o
        q_leak = leak_p * (p_c - p_r) + leak_c * vk
        o[O_FORCE] = p_c * a_c - p_r * a_r + friction_force(p, vk) + p[MASS] * a[k]  # eq 4.3
        o[O_FORCE_NET] = o[O_FORCE] - p[STATIC_FORCE_REF]
        o[O_P_C] = p_c
        o[O_P_R] = p_r
        o[O_P_GAS] = gas_pressure(p, x[k])
        o[O_P_V] = p_v
        o[O_P_T] = p_t
        o[O_Q_V] = dirn * q_v
        o[O_Q_B] = dirn * q_b
        o[O_Q_LEAK] = q_leak
        o[O_Q_TOTAL] = (a_c if vk > 0.0 else a_r) * vk
        o[O_LIFT] = y
        o[O_OPEN] = 1.0 if y > 0.0 else 0.0
        lowest = min(min(p_c, p_r), min(p_v, p_t))
        o[O_CAVITATION] = 1.0 if lowest < p_vap else 0.0
        o[O_REGIME] = regime
        o[O_Q_PASSAGE] = dirn * q
        o[O_REYNOLDS] = p[PASS_RE_PER_Q] * abs(q)
        o[O_MARGIN] = lowest - p_vap
        o[O_DP_PASSAGE] = dp
        o[O_VOLUME_C] = volume_c
        o[O_VOLUME_R] = volume_r
        o[O_VAPOUR] = 0.0
        o[O_BULK] = bulk_modulus_pa(p, p_c if dirn > 0.0 else p_r)
        o[O_Q_OTHER] = -dirn * (q_r if dirn > 0.0 else q_c)
        o[O_ITERATIONS] = iters
        o[O_RESIDUAL] = res
        if tol > 0.0:
            summ[S_MAX_RESIDUAL_REL] = max(summ[S_MAX_RESIDUAL_REL], abs(res) * delta / tol)
        _accumulate(summ, o, vk, o[O_FORCE] * _dx(x, k, n, periodic))
        if store:
            out[k, :] = o
        p_c_prev, p_r_prev = p_c, p_r
        q_c_prev, q_r_prev = q_c, q_r
    state[ST_Q_PREV], state[ST_Q_PREV_OTHER] = q_c_prev, q_r_prev
    state[ST_P_OTHER] = p_c_prev
    state[ST_P_SOLVED] = p_r_prev
    state[ST_REGIME_OTHER], state[ST_UNKNOWN_OTHER] = reg_c, th_c
    state[ST_REGIME], state[ST_UNKNOWN] = reg_r, th_r


@njit(cache=True)
def march_compliant(
    p: FloatArray,
    t: FloatArray,
    x: FloatArray,
    v: FloatArray,
    a: FloatArray,
    periodic: bool,
    block_start: int,
    start: int,
    stop: int,
    eps: float,
    delta: float,
    max_it: int,
    store: bool,
    out: FloatArray,
    summ: FloatArray,
    fail: FloatArray,
    state: FloatArray,
) -> None:
    """:func:`march` for a monotube whose rebound chamber pressure is a state (compressibility,
    cavitation with vapour; docs/physics.md 12.8-12.9).

    P_c is the gas law's (eqs 4.31, 4.34): the floating piston's gas is about four orders more
    compliant than the oil, so the compression chamber is kept incompressible. The circuit is the
    one the residual at zero drop points to, not the velocity's: after a reversal the flow goes on
    through the old circuit while the chamber pressure relaxes. The first step of a block starts
    steady (no compliance term, no vapour), as inertia does.
    """
    n = t.shape[0]
    o = np.zeros(N_OUT)  # zeros: the columns of the layouts this march does not solve (base valve)
    if start == block_start:
        _begin_block(summ, fail, state)
    elif fail[F_STEP] >= 0.0:
        return
    regime_prev, th_prev, dir_prev = int(state[ST_REGIME]), state[ST_UNKNOWN], state[ST_DIRECTION]
    p_prev, vapour_prev = state[ST_P_SOLVED], state[ST_VAPOUR]
    a_r, leak_p, leak_c, p_vap = p[A_R], p[LEAK_P], p[LEAK_C], p[P_VAP_GAUGE]
    vapour_on = p[VAPOUR] > 0.5
    for k in range(start, stop):
        vk = v[k]
        dt = (t[k] - t[k - 1]) if k > 0 else (t[1] - t[0])
        steady = k == block_start
        inv_dt = 0.0 if steady else 1.0 / dt
        held = 0.0 if steady else vapour_prev
        p_c = gas_pressure(p, x[k]) + p[GAS_INERTIA] * a[k]  # eqs 4.34 / 4.35
        volume_r = p[VOL_R0] + p[VOL_R_PER_X] * x[k]
        v_comp_prev, _ = compressed_volume(p, volume_r, p_prev)
        v_comp_c, _ = compressed_volume(p, volume_r, p_c)
        demand = (a_r - leak_c) * vk + held * inv_dt
        f0 = (v_comp_prev - v_comp_c) * inv_dt - demand  # the balance at P_r = P_c
        if f0 < 0.0:
            dirn = 1.0
        elif f0 > 0.0:
            dirn = -1.0
        else:
            dirn = dir_prev if dir_prev != 0.0 else 1.0
        b = CIRCUIT_BASE if dirn > 0.0 else CIRCUIT_BASE + CIRCUIT_SIZE
        tol = delta * (abs(f0) + a_r * abs(vk))
        guess_regime = regime_prev if dirn == dir_prev else -1
        if f0 == 0.0:
            regime, th, iters, res, ok = CLOSED, 0.0, 0, 0.0, True
        else:
            regime, th, iters, res, tol, ok = solve_compliant(
                p,
                b,
                BALANCE,
                -dirn,
                p_c,
                volume_r,
                v_comp_prev,
                inv_dt,
                dirn * demand,
                0.0,
                NO_PATH,
                -dirn * f0,
                tol,
                guess_regime,
                th_prev,
                eps,
                max_it,
            )
        vapour = 0.0
        if ok and vapour_on and dirn > 0.0:
            _, _, drop, _, _, _, _, _ = circuit_state(p, b, regime, th)
            drop_vap = p_c - p_vap  # the largest drop: P_r at the vapour pressure
            if drop > drop_vap and drop_vap <= 0.0:
                # The floating piston's inertia has taken P_c itself to the vapour pressure (eq 4.34
                # at a hard stop): no flow crosses, and the displaced volume is all vapour.
                regime, th, res = CLOSED, 0.0, 0.0
                v_comp_vap, _ = compressed_volume(p, volume_r, p_vap)
                vapour = dt * demand + (v_comp_vap - v_comp_prev) * inv_dt * dt  # > 0 since f0 < 0
            elif drop > drop_vap:
                regime, th, it2, res, tol_d, ok = solve_compliant(
                    p,
                    b,
                    DROP_TARGET,
                    -dirn,
                    p_c,
                    volume_r,
                    v_comp_prev,
                    inv_dt,
                    dirn * demand,
                    drop_vap,
                    NO_PATH,
                    p[b + C_O] * math.sqrt(drop_vap),
                    delta * drop_vap,
                    regime,
                    th,
                    eps,
                    max_it,
                )
                iters += it2
                if ok:
                    r_vap, _ = compliant_residual(
                        p,
                        b,
                        regime,
                        th,
                        BALANCE,
                        -dirn,
                        p_c,
                        volume_r,
                        v_comp_prev,
                        inv_dt,
                        dirn * demand,
                        0.0,
                        NO_PATH,
                    )
                    vapour = max(-dt * r_vap, 0.0)  # backward Euler on the vapour volume
                    res = 0.0
                else:
                    tol = tol_d
        if not ok:
            fail[F_STEP] = k
            fail[F_RESIDUAL] = res
            fail[F_TOLERANCE] = tol
            fail[F_ITERATIONS] = iters
            return
        fill_outputs(p, b, dirn, regime, th, vk, x[k], a[k], 0.0, dt, False, o)
        if vapour > 0.0:
            o[O_P_R] = p_vap
            o[O_P_V] = max(o[O_P_V], p_vap)
            o[O_P_T] = max(o[O_P_T], p_vap)
        delta_p = o[O_P_C] - o[O_P_R]
        o[O_FORCE] = o[O_P_C] * p[A_C] - o[O_P_R] * a_r + friction_force(p, vk) + p[MASS] * a[k]  # eq 4.3
        o[O_FORCE_NET] = o[O_FORCE] - p[STATIC_FORCE_REF]
        o[O_Q_LEAK] = leak_p * delta_p + leak_c * vk  # eq 4.27, signed
        o[O_Q_TOTAL] = a_r * vk
        lowest = min(min(o[O_P_C], o[O_P_R]), min(o[O_P_V], o[O_P_T]))
        o[O_MARGIN] = lowest - p_vap
        o[O_CAVITATION] = 1.0 if (lowest < p_vap or vapour > 0.0) else 0.0
        o[O_VOLUME_C] = p[VOL_C0] + p[VOL_C_PER_X] * x[k]
        o[O_VOLUME_R] = volume_r
        o[O_VAPOUR] = vapour
        o[O_BULK] = bulk_modulus_pa(p, o[O_P_R])
        o[O_ITERATIONS] = iters
        o[O_RESIDUAL] = res
        if tol > 0.0:
            summ[S_MAX_RESIDUAL_REL] = max(summ[S_MAX_RESIDUAL_REL], abs(res) * delta / tol)
        _accumulate(summ, o, vk, o[O_FORCE] * _dx(x, k, n, periodic))
        summ[S_MAX_VAPOUR] = max(summ[S_MAX_VAPOUR], vapour)
        if store:
            out[k, :] = o
        p_prev, vapour_prev = o[O_P_R], vapour
        regime_prev, th_prev, dir_prev = regime, th, dirn
    state[ST_Q_PREV] = 0.0
    state[ST_REGIME] = regime_prev
    state[ST_UNKNOWN] = th_prev
    state[ST_DIRECTION] = dir_prev
    state[ST_P_SOLVED] = p_prev
    state[ST_VAPOUR] = vapour_prev


@njit(cache=True)
def _dx(x: FloatArray, k: int, n: int, periodic: bool) -> float:
    """Central displacement of step k [m] for the work sum (as :func:`march`'s)."""
    if periodic:
        dx: float = 0.5 * (x[(k + 1) % n] - x[(k - 1) % n])
    elif k == 0:
        dx = 0.5 * (x[1] - x[0])
    elif k == n - 1:
        dx = 0.5 * (x[n - 1] - x[n - 2])
    else:
        dx = 0.5 * (x[k + 1] - x[k - 1])
    return dx


@njit(cache=True)
def march(
    p: FloatArray,
    t: FloatArray,
    x: FloatArray,
    v: FloatArray,
    a: FloatArray,
    periodic: bool,
    block_start: int,
    start: int,
    stop: int,
    eps: float,
    delta: float,
    max_it: int,
    store: bool,
    out: FloatArray,
    summ: FloatArray,
    fail: FloatArray,
    state: FloatArray,
) -> None:
    """March steps [start, stop) of the block of one configuration that begins at ``block_start``;
    write rows of ``out`` when ``store``.

    A call that starts at ``block_start`` begins the block (summary, failure record and ``state``
    reset); a later call continues it from ``state`` (previous passage flow, regime, unknown and
    direction), so marching a block in several calls gives the same bits as marching it in one.
    """
    if p[COMPLIANT] > 0.5 and p[TWIN] > 0.5:
        march_twin_compliant(
            p, t, x, v, a, periodic, block_start, start, stop, eps, delta, max_it, store, out, summ, fail, state
        )
        return
    if p[COMPLIANT] > 0.5:
        march_compliant(
            p, t, x, v, a, periodic, block_start, start, stop, eps, delta, max_it, store, out, summ, fail, state
        )
        return
    n = t.shape[0]
    o = np.zeros(N_OUT)  # zeros: the base valve's columns of every other layout
    base_valve = p[BASE_VALVE] > 0.5
    pb = base_valve_row(p) if base_valve else p
    dynamics = p[VALVE_DYNAMICS] > 0.5
    pd = p.copy() if dynamics else p  # the row the step solves: with the valve's motion folded in
    if start == block_start:
        _begin_block(summ, fail, state)
    elif fail[F_STEP] >= 0.0:
        return
    q_prev = state[ST_Q_PREV]
    regime_prev, th_prev, dir_prev = int(state[ST_REGIME]), state[ST_UNKNOWN], state[ST_DIRECTION]
    y1, y2 = state[ST_Y1], state[ST_Y2]
    for k in range(start, stop):
        vk = v[k]
        if vk > 0.0:
            dirn = 1.0
        elif vk < 0.0:
            dirn = -1.0
        else:
            dirn = 1.0 if q_prev >= 0.0 else -1.0
        b = CIRCUIT_BASE if dirn > 0.0 else CIRCUIT_BASE + CIRCUIT_SIZE
        dt = (t[k] - t[k - 1]) if k > 0 else (t[1] - t[0])
        inertia_on = k > block_start  # the first step starts from steady flow (dQ/dt = 0)
        q_prev_dir = dirn * q_prev
        guess_regime = regime_prev if dirn == dir_prev else -1
        if dynamics:
            if dirn != dir_prev:
                # The valve of the new direction was inactive, held shut by its preload and the
                # other circuit's flow: it starts from rest on its seat (docs/physics.md 12.10).
                y1, y2 = 0.0, 0.0
            if inertia_on:
                valve_dynamics_row(p, pd, b, dt, y1, y2)
            else:  # the block's first step starts steady, as the passage flow does: the valve at rest
                pd[b + K_SPRING] = p[b + K_SPRING]
                pd[b + F_PRELOAD] = p[b + F_PRELOAD]
        regime, th, iters, res, tol, ok = solve_step(
            pd, b, abs(vk), q_prev_dir, dt, inertia_on, guess_regime, th_prev, eps, delta, max_it
        )
        if not ok:
            fail[F_STEP] = k
            fail[F_RESIDUAL] = res
            fail[F_TOLERANCE] = tol
            fail[F_ITERATIONS] = iters
            return
        fill_outputs(pd, b, dirn, regime, th, vk, x[k], a[k], q_prev_dir, dt, inertia_on, o)
        if dynamics:
            if regime == CLOSED:
                y1, y2 = 0.0, 0.0  # landed: the seat stops it, and it rests there
            elif regime == ON_STOP:
                y1, y2 = p[b + Y_MAX], p[b + Y_MAX]  # the stop takes it inelastically too
            elif inertia_on:
                y1, y2 = o[O_LIFT], y1
            else:
                y1, y2 = o[O_LIFT], o[O_LIFT]
        o[O_ITERATIONS] = iters
        o[O_RESIDUAL] = res
        o[O_VOLUME_C] = p[VOL_C0] + p[VOL_C_PER_X] * x[k]
        o[O_VOLUME_R] = p[VOL_R0] + p[VOL_R_PER_X] * x[k]
        o[O_VAPOUR] = 0.0
        o[O_BULK] = 0.0  # incompressible
        if base_valve:
            # The base's flow A_rod v is known from the kinematics: its own scalar solve, always
            # from a cold start so that a block marched in windows gives the same bits.
            base_regime, base_th, base_iters = CLOSED, 0.0, 0
            if dirn > 0.0:
                base_regime, base_th, base_iters, base_res, base_tol, base_ok = solve_step(
                    pb, CIRCUIT_BASE, abs(vk), 0.0, dt, False, -1, 0.0, eps, delta, max_it
                )
                if not base_ok:
                    fail[F_STEP] = k
                    fail[F_RESIDUAL] = base_res
                    fail[F_TOLERANCE] = base_tol
                    fail[F_ITERATIONS] = base_iters
                    return
                if base_tol > 0.0:
                    summ[S_MAX_RESIDUAL_REL] = max(summ[S_MAX_RESIDUAL_REL], abs(base_res) * delta / base_tol)
            apply_base_valve(p, pb, dirn, base_regime, base_th, vk, a[k], o)
            o[O_BASE_ITERATIONS] = base_iters
        if tol > 0.0:  # relative to the flow scale the tolerance was set on
            summ[S_MAX_RESIDUAL_REL] = max(summ[S_MAX_RESIDUAL_REL], abs(res) * delta / tol)
        if periodic:
            dx = 0.5 * (x[(k + 1) % n] - x[(k - 1) % n])
        elif k == 0:
            dx = 0.5 * (x[1] - x[0])
        elif k == n - 1:
            dx = 0.5 * (x[n - 1] - x[n - 2])
        else:
            dx = 0.5 * (x[k + 1] - x[k - 1])
        _accumulate(summ, o, vk, o[O_FORCE] * dx)
        if store:
            out[k, :] = o
        q_prev = o[O_Q_PASSAGE]
        regime_prev, th_prev, dir_prev = regime, th, dirn
    state[ST_Q_PREV] = q_prev
    state[ST_REGIME] = regime_prev
    state[ST_UNKNOWN] = th_prev
    state[ST_DIRECTION] = dir_prev
    state[ST_Y1] = y1
    state[ST_Y2] = y2


@njit(cache=True, nogil=True)
def solve_item(
    params: FloatArray,
    t: FloatArray,
    x: FloatArray,
    v: FloatArray,
    a: FloatArray,
    periodic: bool,
    item: int,
    item_cfg: IntArray,
    item_lo: IntArray,
    item_hi: IntArray,
    w0: int,
    w1: int,
    eps: float,
    delta: float,
    max_it: int,
    store: bool,
    out: FloatArray,
    summ: FloatArray,
    fail: FloatArray,
    state: FloatArray,
) -> None:
    """March the steps [w0, w1) of work item ``item``: block [item_lo, item_hi) of configuration row
    ``item_cfg`` of ``params`` over its motion row (or the shared row 0)."""
    i = item_cfg[item]
    lo = item_lo[item]
    start = max(lo, w0)
    stop = min(item_hi[item], w1)
    if start >= stop:
        return
    m = 0 if t.shape[0] == 1 else i
    row = i if store else 0
    march(
        params[i],
        t[m],
        x[m],
        v[m],
        a[m],
        periodic,
        lo,
        start,
        stop,
        eps,
        delta,
        max_it,
        store,
        out[row],
        summ[item],
        fail[item],
        state[item],
    )


# nogil: a solve in one of the API's threads leaves the event loop and the other threads running.
@njit(cache=True, parallel=True, nogil=True)
def solve_batch(
    params: FloatArray,
    t: FloatArray,
    x: FloatArray,
    v: FloatArray,
    a: FloatArray,
    periodic: bool,
    item_cfg: IntArray,
    item_lo: IntArray,
    item_hi: IntArray,
    w0: int,
    w1: int,
    eps: float,
    delta: float,
    max_it: int,
    store: bool,
    out: FloatArray,
    summ: FloatArray,
    fail: FloatArray,
    state: FloatArray,
) -> None:
    """March the steps [w0, w1) of every work item (see :func:`solve_item`), items in parallel.

    ``summ``, ``fail`` and ``state`` have one row per work item and carry a block from one window
    to the next. Which thread takes an item changes nothing: each item is marched alone, in order.
    """
    for item in prange(item_cfg.shape[0]):
        solve_item(
            params,
            t,
            x,
            v,
            a,
            periodic,
            item,
            item_cfg,
            item_lo,
            item_hi,
            w0,
            w1,
            eps,
            delta,
            max_it,
            store,
            out,
            summ,
            fail,
            state,
        )


@njit(cache=True, nogil=True)
def solve_batch_serial(
    params: FloatArray,
    t: FloatArray,
    x: FloatArray,
    v: FloatArray,
    a: FloatArray,
    periodic: bool,
    item_cfg: IntArray,
    item_lo: IntArray,
    item_hi: IntArray,
    w0: int,
    w1: int,
    eps: float,
    delta: float,
    max_it: int,
    store: bool,
    out: FloatArray,
    summ: FloatArray,
    fail: FloatArray,
    state: FloatArray,
) -> None:
    """:func:`solve_batch` on the calling thread alone, which any number of threads may run at once
    whatever numba's threading layer (its "workqueue" aborts on concurrent parallel launches)."""
    for item in range(item_cfg.shape[0]):
        solve_item(
            params,
            t,
            x,
            v,
            a,
            periodic,
            item,
            item_cfg,
            item_lo,
            item_hi,
            w0,
            w1,
            eps,
            delta,
            max_it,
            store,
            out,
            summ,
            fail,
            state,
        )


@njit(cache=True)
def combine_blocks(summ: FloatArray, first_item: IntArray, combined: FloatArray) -> None:
    """Summary row per configuration from those of its blocks, items [first_item[i],
    first_item[i + 1]), folded in time order (so a configuration's sum never depends on how many
    others share its batch)."""
    for i in range(combined.shape[0]):
        first, end = first_item[i], first_item[i + 1]
        combined[i, :] = summ[first]
        for item in range(first + 1, end):
            part = summ[item]
            for column in range(N_SUM):
                if column in (
                    S_PEAK_COMP,
                    S_MAX_ITER,
                    S_MAX_DP_PASSAGE,
                    S_MAX_RE,
                    S_MAX_LIFT_COMP,
                    S_MAX_LIFT_REB,
                    S_MAX_RESIDUAL_REL,
                    S_MAX_VAPOUR,
                ):
                    combined[i, column] = max(combined[i, column], part[column])
                elif column in (S_PEAK_REB, S_MIN_MARGIN):
                    combined[i, column] = min(combined[i, column], part[column])
                else:
                    combined[i, column] += part[column]
