"""Which way a time series' position and force run, from the physics of a gas-charged damper.

A file writes position x_raw and force F_raw with signs of its own: x = s_x x_raw and F = s_f
F_raw in the thesis convention (x > 0 rod inserted, F > 0 in compression; thesis section 2.3),
with s_x, s_f = +1 or -1 unknown. Three signals of the log say something about them:

(a) static force. The gas charge pushes the rod out, which is a positive force in the thesis sign
    (eq 4.2, F_s = P_g A_rod). It is the force at v -> 0: one least-squares fit over the low-speed
    samples near the stroke ends, F_raw = a_c + b_c v + k x (raw v > 0) and a_r + b_r v + k x
    (raw v < 0), gives it as (a_c + a_r) / 2, in which Coulomb friction cancels (an unequal
    friction leaves half its difference, ~4 N for the thesis damper's 38 N / 30 N) and so does
    the difference of the two valves' low-speed slopes. Its sign is s_f.
(b) gas spring. The gas force grows as the rod goes in: the fit's shared slope k is the gas
    spring's stiffness, positive in the thesis sign; its raw sign is s_x s_f. The gas spring is
    weak beside the damping (the preset's 4 N over a 26 mm stroke), so on most logs it only
    confirms.
(c) work. A damper dissipates, so the integral of F dx over the log is positive in the thesis
    sign; its raw sign is s_x s_f too. It says only that force and velocity agree, never which way
    is compression: a file with both axes inverted shows the same work as a normal one.

Each signal has a strength and a threshold: (a) |a| against both its standard error
(``MIN_STATIC_T``) and the force range (``MIN_STATIC_FRACTION`` of max - min), so that the
small offsets a fit leaves on a damper without gas charge are never read as a sign; (b) |k|
against its standard error (``MIN_STIFFNESS_T``); (c) |W| against the absolute work, integral of
|F dx| (``MIN_WORK_FRACTION``).

Decision: s_f from a hint (``force_positive``, or its older name ``sign_convention``), else from
(a). The product s_x s_f from (c) and (b): a strong signal decides, two strong ones that disagree
decide nothing. s_x from a hint (``position_increases``), else s_f times the product. With a hint
for position and none for force, a weak (a) lets the product decide s_f. An axis that cannot be
decided is kept as in the file, recorded as ``undetermined``, and a warning names the option that
would settle it; a hint that a strong signal contradicts is kept with a warning.

The fit needs the period for its Savitzky-Golay velocity (a twentieth of it): the median spacing
of the centred position's crossings of midstroke (Schmitt trigger at a tenth of the range). A log
with fewer than two crossings has no static force or stiffness, only work.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt

from .cycles import upward_crossings
from .model import AxisRecord, Direction, DirectionRecord, SignalRecord
from .signals import odd_window, savgol

MIN_STATIC_T = 4.0  # |static force| / its standard error [-]
MIN_STATIC_FRACTION = 0.02  # |static force| / (max - min force) [-]
MIN_STIFFNESS_T = 3.0  # |gas-spring stiffness| / its standard error [-]
MIN_WORK_FRACTION = 0.05  # |integral F dx| / integral |F dx| [-]
LOW_SPEED_BAND = (0.02, 0.15)  # |v| of the fit, fractions of the 99th percentile of |v| [-]
VELOCITY_WINDOW_PERIODS = 1.0 / 20.0  # Savitzky-Golay window [periods]

Sign = Literal[1, -1]
_NAMES: dict[Sign, Literal["compression", "extension"]] = {1: "compression", -1: "extension"}


@dataclass(frozen=True)
class Signals:
    """The three signals in the file's own signs (None where the log cannot give one)."""

    static_force_n: float | None
    static_force_se_n: float | None
    stiffness_n_m: float | None
    stiffness_se_n_m: float | None
    force_range_n: float
    work_j: float
    absolute_work_j: float
    note: str  # why the fit is missing, else ""


@dataclass(frozen=True)
class Decision:
    """Signs to apply to the file's position and force, the report, and the warnings."""

    position_sign: Sign
    force_sign: Sign
    record: DirectionRecord
    warnings: list[str]


def work_j(x_m: npt.NDArray[np.float64], force_n: npt.NDArray[np.float64]) -> tuple[float, float]:
    """(integral of F dx, integral of |F dx|) over the log [J], trapezoid rule."""
    if x_m.size < 2:
        return 0.0, 0.0
    dw = 0.5 * (force_n[1:] + force_n[:-1]) * np.diff(x_m)
    return float(dw.sum()), float(np.abs(dw).sum())


def _period_s(x_m: npt.NDArray[np.float64], dt_s: float) -> float | None:
    span = float(np.ptp(x_m))
    if span == 0.0:
        return None
    centred = x_m - 0.5 * (float(x_m.max()) + float(x_m.min()))
    hysteresis = 0.1 * span
    crossings = np.sort(
        np.concatenate([upward_crossings(centred, 0.0, hysteresis), upward_crossings(-centred, 0.0, hysteresis)])
    )
    if crossings.size < 2:
        return None
    return 2.0 * float(np.median(np.diff(crossings))) * dt_s


def measure(t_s: npt.NDArray[np.float64], x_m: npt.NDArray[np.float64], force_n: npt.NDArray[np.float64]) -> Signals:
    """The signals of a log in its own signs: t_s [s], x_m [m] centred, force_n [N]."""
    work, total = work_j(x_m, force_n)
    force_range = float(np.ptp(force_n)) if force_n.size else 0.0

    def without(note: str) -> Signals:
        return Signals(None, None, None, None, force_range, work, total, note)

    if x_m.size < 8:
        return without("too few samples for the low-speed fit")
    dt_s = float(np.median(np.diff(t_s)))
    period = _period_s(x_m, dt_s) if dt_s > 0 else None
    if period is None:
        return without("no cycle of the position found: no low-speed fit")
    window = odd_window(round(VELOCITY_WINDOW_PERIODS * period / dt_s), 2)
    if window > x_m.size:
        return without("the log is shorter than the velocity filter")
    v = savgol(x_m, window, 2, 1, dt_s)
    peak = float(np.percentile(np.abs(v), 99.0))
    low, high = LOW_SPEED_BAND[0] * peak, LOW_SPEED_BAND[1] * peak
    up = (v > low) & (v < high)
    down = (v < -low) & (v > -high)
    use = up | down
    if peak == 0.0 or int(up.sum()) < 3 or int(down.sum()) < 3:
        return without("too few low-speed samples in one direction for the fit")
    is_up = up[use]
    vv, xx = v[use], x_m[use]
    design = np.stack([is_up.astype(float), vv * is_up, (~is_up).astype(float), vv * ~is_up, xx], axis=1)
    solution, _, rank, _ = np.linalg.lstsq(design, force_n[use], rcond=None)
    dof = design.shape[0] - design.shape[1]
    if rank < design.shape[1] or dof < 1:
        return without("the low-speed samples do not determine the fit")
    residual = force_n[use] - design @ solution
    covariance = float(residual @ residual) / dof * np.linalg.inv(design.T @ design)
    static = 0.5 * float(solution[0] + solution[2])
    static_se = 0.5 * math.sqrt(max(float(covariance[0, 0] + covariance[2, 2] + 2.0 * covariance[0, 2]), 0.0))
    stiffness, stiffness_se = float(solution[4]), math.sqrt(max(float(covariance[4, 4]), 0.0))
    return Signals(static, static_se, stiffness, stiffness_se, force_range, work, total, "")


def _ratio(value: float, scale: float) -> float:
    """|value| / scale, infinite for a zero scale (an exact fit) unless value is zero too."""
    if scale > 0.0:
        return abs(value) / scale
    return math.inf if value != 0.0 else 0.0


def _sign(value: float) -> Sign:
    return 1 if value >= 0 else -1


def _report(s: Signals) -> tuple[dict[str, SignalRecord], Sign | None, Sign | None, Sign | None]:
    """Signal records, and the sign each strong signal gives (None when weak)."""
    records: dict[str, SignalRecord] = {}
    static_sign = stiffness_sign = work_sign = None
    if s.static_force_n is None or s.static_force_se_n is None:
        records["static_force"] = {
            "value": None,
            "unit": "N",
            "strength": None,
            "threshold": MIN_STATIC_T,
            "says": s.note,
        }
    else:
        t = _ratio(s.static_force_n, s.static_force_se_n)
        fraction = _ratio(s.static_force_n, s.force_range_n)
        strong = t >= MIN_STATIC_T and fraction >= MIN_STATIC_FRACTION
        static_sign = _sign(s.static_force_n) if strong else None
        records["static_force"] = {
            "value": s.static_force_n,
            "unit": "N",
            "strength": t,
            "threshold": MIN_STATIC_T,
            "says": (
                f"{s.static_force_n:.4g} +- {s.static_force_se_n:.2g} N at v -> 0, {fraction:.1%} of the force range: "
                + (
                    f"force positive in {_NAMES[static_sign]}"
                    if static_sign is not None
                    else f"too weak (needs {MIN_STATIC_T:g} standard errors and {MIN_STATIC_FRACTION:.0%} of the range)"
                )
            ),
        }
    if s.stiffness_n_m is None or s.stiffness_se_n_m is None:
        records["gas_spring"] = {
            "value": None,
            "unit": "N/m",
            "strength": None,
            "threshold": MIN_STIFFNESS_T,
            "says": s.note,
        }
    else:
        t = _ratio(s.stiffness_n_m, s.stiffness_se_n_m)
        stiffness_sign = _sign(s.stiffness_n_m) if t >= MIN_STIFFNESS_T else None
        records["gas_spring"] = {
            "value": s.stiffness_n_m,
            "unit": "N/m",
            "strength": t,
            "threshold": MIN_STIFFNESS_T,
            "says": f"{s.stiffness_n_m:.4g} +- {s.stiffness_se_n_m:.2g} N/m: "
            + (
                ("position and force agree" if stiffness_sign > 0 else "position and force disagree")
                if stiffness_sign is not None
                else f"too weak (needs {MIN_STIFFNESS_T:g} standard errors)"
            ),
        }
    fraction = s.work_j / s.absolute_work_j if s.absolute_work_j > 0 else 0.0
    work_sign = _sign(s.work_j) if abs(fraction) >= MIN_WORK_FRACTION else None
    records["work"] = {
        "value": s.work_j,
        "unit": "J",
        "strength": abs(fraction),
        "threshold": MIN_WORK_FRACTION,
        "says": f"work over the log was {s.work_j:.4g} J ({fraction:+.0%} of the absolute work): "
        + (
            ("position and force agree" if work_sign > 0 else "position and force disagree")
            if work_sign is not None
            else f"too weak (needs {MIN_WORK_FRACTION:.0%})"
        ),
    }
    return records, static_sign, stiffness_sign, work_sign


def _hint(direction: Direction) -> Sign | None:
    return None if direction == "auto" else (1 if direction == "compression" else -1)


def decide(signals: Signals, position_increases: Direction, force_positive: Direction) -> Decision:
    """Signs for the file's position and force from the hints and the signals (module docstring)."""
    records, static_sign, stiffness_sign, work_sign = _report(signals)
    warnings: list[str] = []
    if work_sign is not None and stiffness_sign is not None and work_sign != stiffness_sign:
        product: Sign | None = None
        product_note = "work and gas spring disagree on whether position and force agree"
    elif work_sign is not None or stiffness_sign is not None:
        product = work_sign if work_sign is not None else stiffness_sign
        product_note = "work" if work_sign is not None else "gas spring"
        if work_sign is not None and stiffness_sign is not None:
            product_note = "work and gas spring"
        product_note += " say position and force " + ("agree" if product == 1 else "disagree")
    else:
        product = None
        product_note = "neither work nor gas spring is strong enough to tell whether position and force agree"

    hint_x, hint_f = _hint(position_increases), _hint(force_positive)
    force: tuple[Sign, Literal["hint", "detected", "undetermined"], str]
    if hint_f is not None:
        force = (hint_f, "hint", f"force_positive={force_positive!r}")
        if static_sign is not None and static_sign != hint_f:
            warnings.append(
                f"force_positive={force_positive!r} is used, but the static gas force says force is positive in "
                f"{_NAMES[static_sign]}: check force_positive"
            )
    elif static_sign is not None:
        force = (
            static_sign,
            "detected",
            f"the static gas force, which pushes the rod out, reads {signals.static_force_n:.4g} N in the file",
        )
    elif hint_x is not None and product is not None:
        force = (_sign(product * hint_x), "detected", f"position_increases={position_increases!r} and {product_note}")
    else:
        force = (1, "undetermined", "the static force is too weak to tell: kept as in the file")

    position: tuple[Sign, Literal["hint", "detected", "undetermined"], str]
    if hint_x is not None:
        position = (hint_x, "hint", f"position_increases={position_increases!r}")
        if force[1] != "undetermined" and product is not None and _sign(product * force[0]) != hint_x:
            warnings.append(
                f"position_increases={position_increases!r} is used, but {product_note} with force positive in "
                f"{_NAMES[force[0]]}: check position_increases"
            )
    elif force[1] != "undetermined" and product is not None:
        position = (_sign(product * force[0]), "detected", f"{product_note}, force positive in {_NAMES[force[0]]}")
    else:
        why = product_note if product is None else "the force sign is undetermined"
        position = (1, "undetermined", f"{why}: kept as in the file")

    if force[1] == "undetermined":
        warnings.append(
            "the force sign could not be decided (no clear static gas force): kept as in the file; "
            "set force_positive to 'compression' or 'extension'"
        )
    if position[1] == "undetermined":
        warnings.append(
            f"the position direction could not be decided ({position[2].removesuffix(': kept as in the file')}): "
            "kept as in the file; set position_increases to 'compression' or 'extension'"
        )

    def axis(choice: tuple[Sign, Literal["hint", "detected", "undetermined"], str], what: str) -> AxisRecord:
        record: AxisRecord = {"value": _NAMES[choice[0]], "source": choice[1], "evidence": choice[2]}
        if choice[0] < 0:
            record["applied"] = f"{what} negated"
        return record

    return Decision(
        position_sign=position[0],
        force_sign=force[0],
        record={
            "signals": records,
            "position_increases": axis(position, "position"),
            "force_positive": axis(force, "force"),
        },
        warnings=warnings,
    )
