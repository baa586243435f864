"""The thesis's full system of section 4.5 for one time step, in its own seven unknowns.

    u = [Q_v, Q_b, Q_lp, y, P_x, P_v, P_t]

Q_v, Q_b, Q_lp [m^3/s] (flows in the stroke direction), y [m], P_x the unknown chamber pressure
(P_r in a monotube, the compressed chamber in a twin tube), P_v the valve pressure and P_t the
valve-side end of the passage (equal to the valve exit when there is no passage), all gauge [Pa].

The equations are written as the thesis writes them (eqs 4.7, 4.13, 4.14 or 4.15, 4.17, 4.22,
4.27 and 4.39/4.45/4.47), with the series bleed across P_v - P_out (PHYSICS.md). The compiled
solver (:mod:`.kernel`) solves the same equations in reduced form; this module is the reference
it is checked against (residuals at its solution, the analytic Jacobian against finite
differences) and the per-step ``scipy.optimize.fsolve`` baseline of the benchmark.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import fsolve

from . import kernel
from .arrays import AnyArray, FloatArray
from .packing import (
    A_FLOW,
    A_V,
    BETA,
    C_B,
    C_O,
    C_V,
    CIRCUIT_BASE,
    CIRCUIT_SIZE,
    F_PRELOAD,
    GAS_INERTIA,
    K_SPRING,
    LEAK_C,
    LEAK_P,
    TOPOLOGY,
    TWIN,
    Y_MAX,
)

Q_V, Q_B, Q_LP, Y, P_X, P_V, P_T = range(7)
N_UNKNOWNS = 7

Node = tuple[float, dict[int, float]]
"""A pressure [Pa gauge] and its derivative by the unknowns, as unknown index -> coefficient."""


@dataclass(frozen=True)
class StepInputs:
    """What one step knows: the coefficient row, stroke direction (+1 compression, -1 rebound),
    piston speed |v| [m/s], the known chamber pressure [Pa gauge], the previous passage flow in
    this direction [m^3/s], the time step [s], whether inertia couples the steps, and the regime
    (kernel.CLOSED, OPEN or ON_STOP) whose loop is solved."""

    row: FloatArray
    direction: float
    speed_m_s: float
    p_known_pa: float
    q_prev_m3_s: float
    dt_s: float
    inertia_on: bool
    regime: int

    @property
    def base(self) -> int:
        return CIRCUIT_BASE if self.direction > 0 else CIRCUIT_BASE + CIRCUIT_SIZE

    @property
    def twin(self) -> bool:
        twin: bool = self.row[TWIN] > 0.5
        return twin

    @property
    def unknown_is_upstream(self) -> bool:
        """In a monotube's compression the known (gas-side) chamber is upstream."""
        return self.twin or self.direction < 0


def step_inputs(
    row: FloatArray,
    v_m_s: float,
    x_m: float,
    a_m_s2: float,
    q_prev_signed_m3_s: float,
    dt_s: float,
    inertia_on: bool,
    regime: int,
) -> StepInputs:
    """The inputs of one step at rod velocity v [m/s], position x [m] and acceleration a [m/s^2],
    given the previous passage flow signed as the kernel keeps it (+ = compression) [m^3/s]."""
    direction = 1.0 if v_m_s > 0 else -1.0 if v_m_s < 0 else (1.0 if q_prev_signed_m3_s >= 0 else -1.0)
    p_known = kernel.gas_pressure(row, x_m) + row[GAS_INERTIA] * a_m_s2  # eqs 4.34 / 4.35
    return StepInputs(row, direction, abs(v_m_s), p_known, direction * q_prev_signed_m3_s, dt_s, inertia_on, regime)


def _sqrt_signed(z: float) -> tuple[float, float]:
    root: float = np.sqrt(abs(z))
    return (root if z >= 0 else -root), (0.5 / root if root > 0 else np.inf)


def _nodes(u: FloatArray, s: StepInputs) -> tuple[Node, Node, Node, Node]:
    """(P_up, P_down, P_in, P_out) and d/du of each as index -> coefficient maps."""
    up: Node = (u[P_X], {P_X: 1.0}) if s.unknown_is_upstream else (s.p_known_pa, {})
    down: Node = (s.p_known_pa, {}) if s.unknown_is_upstream else (u[P_X], {P_X: 1.0})
    t: Node = (u[P_T], {P_T: 1.0})
    if s.twin and s.direction < 0:
        return up, down, t, down  # passage upstream of the valving
    if s.twin:
        return up, down, up, t  # passage downstream of the valving
    return up, down, up, down


def residuals_and_jacobian(u: FloatArray, s: StepInputs) -> tuple[FloatArray, FloatArray]:
    """F(u) [mixed units: m^3/s, N, Pa] and its analytic Jacobian dF/du."""
    p, b = s.row, s.base
    f = np.zeros(N_UNKNOWNS)
    jac = np.zeros((N_UNKNOWNS, N_UNKNOWNS))
    (p_up, d_up), (p_down, d_down), (p_in, d_in), (p_out, d_out) = _nodes(u, s)
    series = p[b + TOPOLOGY] < 0.5

    def add(row_index: int, coeffs: dict[int, float], scale: float) -> None:
        for col, c in coeffs.items():
            jac[row_index, col] += scale * c

    # (4.7) volume balance
    f[0] = u[Q_V] + u[Q_B] + u[Q_LP] - p[b + A_FLOW] * s.speed_m_s
    jac[0, [Q_V, Q_B, Q_LP]] = 1.0
    # (4.13) bleed: series across P_v - P_out, parallel across P_in - P_out
    bleed_hi, d_bleed_hi = (u[P_V], {P_V: 1.0}) if series else (p_in, d_in)
    root, droot = _sqrt_signed(bleed_hi - p_out)
    f[1] = u[Q_B] - p[b + C_B] * root
    jac[1, Q_B] = 1.0
    add(1, d_bleed_hi, -p[b + C_B] * droot)
    add(1, d_out, p[b + C_B] * droot)
    # (4.15) series / (4.14) parallel: the valve orifice
    root, droot = _sqrt_signed(p_in - u[P_V])
    f[2] = u[Q_V] + (u[Q_B] if series else 0.0) - p[b + C_O] * root
    jac[2, Q_V] = 1.0
    if series:
        jac[2, Q_B] = 1.0
    add(2, d_in, -p[b + C_O] * droot)
    jac[2, P_V] += p[b + C_O] * droot
    # (4.17) valve flow and (4.22) valve force, or the closed / on-stop loop
    if s.regime == kernel.CLOSED:
        f[3], jac[3, Q_V] = u[Q_V], 1.0
        f[4], jac[4, Y] = u[Y], 1.0
    else:
        root, droot = _sqrt_signed(u[P_V] - p_out)
        c_v = p[b + C_V]
        f[3] = u[Q_V] - c_v * u[Y] * root
        jac[3, Q_V] = 1.0
        jac[3, Y] = -c_v * root
        jac[3, P_V] += -c_v * u[Y] * droot
        add(3, d_out, c_v * u[Y] * droot)
        if s.regime == kernel.ON_STOP:
            f[4], jac[4, Y] = u[Y] - p[b + Y_MAX], 1.0
        else:
            momentum = p[b + BETA] / c_v**2  # rho C_f / A_o
            a_v = p[b + A_V]
            f[4] = p[b + K_SPRING] * u[Y] - (u[P_V] - p_out) * a_v - momentum * u[Q_V] ** 2 + p[b + F_PRELOAD]
            jac[4, Y] = p[b + K_SPRING]
            jac[4, P_V] += -a_v
            add(4, d_out, a_v)
            jac[4, Q_V] = -2.0 * momentum * u[Q_V]
    # (4.27) leakage past the main piston
    f[5] = u[Q_LP] - p[LEAK_P] * (p_up - p_down) - p[LEAK_C] * s.speed_m_s
    jac[5, Q_LP] = 1.0
    add(5, d_up, -p[LEAK_P])
    add(5, d_down, p[LEAK_P])
    # (4.39 / 4.45 / 4.47) passage, or P_t = valve exit without one
    q = u[Q_V] + u[Q_B]
    dp, ddp = kernel.passage_drop(p, q, s.q_prev_m3_s, s.dt_s, s.inertia_on)
    if s.twin and s.direction < 0:
        f[6] = (p_up - u[P_T]) - dp
        add(6, d_up, 1.0)
        jac[6, P_T] += -1.0
    else:
        f[6] = (u[P_T] - p_down) - dp
        jac[6, P_T] += 1.0
        add(6, d_down, -1.0)
    jac[6, [Q_V, Q_B]] += -ddp
    return f, jac


def residuals(u: FloatArray, s: StepInputs) -> FloatArray:
    return residuals_and_jacobian(u, s)[0]


def jacobian(u: FloatArray, s: StepInputs) -> FloatArray:
    return residuals_and_jacobian(u, s)[1]


def unknowns_from_outputs(arrays: dict[str, AnyArray], k: int, s: StepInputs) -> FloatArray:
    """The thesis unknowns of step k read back from a solve's public output arrays."""
    d = s.direction
    p_c, p_r = arrays["p_compression_pa"][k], arrays["p_rebound_pa"][k]
    p_x = p_c if (s.twin and d > 0) else p_r
    return np.array(
        [
            d * arrays["q_valve_m3_s"][k],
            d * arrays["q_bleed_m3_s"][k],
            d * arrays["q_leak_m3_s"][k],
            arrays["lift_m"][k],
            p_x,
            arrays["p_valve_pa"][k],
            arrays["p_passage_pa"][k],
        ]
    )


def solve_step_fsolve(s_closed: StepInputs, u0: FloatArray) -> tuple[FloatArray, int]:
    """The thesis's two-loop procedure with plain ``scipy.optimize.fsolve`` (no Jacobian given):
    solve the closed-valve loop; if the valve force then exceeds the preload, solve the open loop;
    if the lift passes the stop, solve the on-stop loop. Returns (u, regime).

    Unknowns and equations are scaled to order one (flows by the displaced flow, pressures by
    1 bar, lift by the stop) so that MINPACK's finite differences see a balanced problem."""
    b = s_closed.base
    p = s_closed.row
    q_scale = p[b + A_FLOW] * s_closed.speed_m_s + abs(s_closed.q_prev_m3_s) + 1e-12
    u_scale: FloatArray = np.array([q_scale, q_scale, q_scale, p[b + Y_MAX], 1e5, 1e5, 1e5])
    f_scale: FloatArray = np.array([q_scale, q_scale, q_scale, q_scale, 1.0, q_scale, 1e5])

    def solve(step: StepInputs, guess: FloatArray) -> FloatArray:
        def scaled_residuals(z: FloatArray) -> FloatArray:
            return residuals(z * u_scale, step) / f_scale

        z = fsolve(scaled_residuals, guess / u_scale, xtol=1e-13)
        u: FloatArray = z * u_scale
        return u

    u = solve(s_closed, u0)
    (_, _), (_, _), (_, _), (p_out, _) = _nodes(u, s_closed)
    if (u[P_V] - p_out) * p[b + A_V] <= p[b + F_PRELOAD]:
        return u, kernel.CLOSED
    s_open = StepInputs(**{**s_closed.__dict__, "regime": kernel.OPEN})
    guess = u0.copy() if u0[Y] > 0 else _open_guess(u, s_closed)
    u = solve(s_open, guess)
    if u[Y] <= p[b + Y_MAX]:
        return u, kernel.OPEN
    s_stop = StepInputs(**{**s_closed.__dict__, "regime": kernel.ON_STOP})
    return solve(s_stop, u), kernel.ON_STOP


def _open_guess(closed: FloatArray, s: StepInputs) -> FloatArray:
    """A start for the open loop from the closed-loop solution: most of the flow through the
    valve, pressures pulled most of the way back toward the known chamber pressure."""
    guess = closed.copy()
    q = closed[Q_V] + closed[Q_B]
    guess[Q_V], guess[Q_B] = 0.8 * q, 0.2 * q
    guess[Y] = 0.1 * s.row[s.base + Y_MAX]
    for i in (P_X, P_V, P_T):
        guess[i] = s.p_known_pa + 0.2 * (closed[i] - s.p_known_pa)
    return guess
