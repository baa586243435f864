"""Sign conventions: make force positive in compression (thesis section 2.3).

Time series, ``sign_convention="auto"``: a damper dissipates energy, so over a dyno log the work
W = integral of F dx (trapezoid rule) is positive in the thesis convention (x > 0 rod inserted,
F > 0 compression). W < 0 means the file writes compression force negative, and the force is
flipped. When |W| is below ``MIN_WORK_FRACTION`` of the absolute work (integral of |F dx|), the
log cannot tell (a pure spring, no motion): the force is kept as it is and the convention recorded
as undetermined. The rule assumes the file's position increases as the damper compresses; a file
whose position and force are both inverted is indistinguishable from a normal one by this test.

A velocity column is compared with dx/dt: when they are anti-correlated (r < -0.5) the velocity is
flipped, so that v > 0 is compression like x.

Peak-velocity tables: compression forces must be positive. ``auto`` flips both force columns when
the compression column's median is negative; rebound forces that are still positive (the file
gives magnitudes) are then made negative.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from .model import SignConvention, SignRecord, VelocitySignRecord

MIN_WORK_FRACTION = 0.05


def work_j(x_m: npt.NDArray[np.float64], force_n: npt.NDArray[np.float64]) -> tuple[float, float]:
    """(integral of F dx, integral of |F dx|) over the log [J], trapezoid rule."""
    if x_m.size < 2:
        return 0.0, 0.0
    dw = 0.5 * (force_n[1:] + force_n[:-1]) * np.diff(x_m)
    return float(dw.sum()), float(np.abs(dw).sum())


def time_series_force(
    force_n: npt.NDArray[np.float64], x_m: npt.NDArray[np.float64], convention: SignConvention
) -> tuple[npt.NDArray[np.float64], SignRecord]:
    """Force with compression positive, and the record for ``detected["sign_convention"]``."""
    if convention == "compression_positive":
        return force_n, {"value": convention, "source": "hint"}
    if convention == "compression_negative":
        return -force_n, {"value": convention, "source": "hint", "applied": "force negated"}
    work, total = work_j(x_m, force_n)
    evidence = f"work over the log was {work:.4g} J ({(work / total if total else 0.0):+.0%} of the absolute work)"
    if total == 0.0 or abs(work) < MIN_WORK_FRACTION * total:
        return force_n, {
            "value": "compression_positive",
            "source": "undetermined",
            "evidence": f"{evidence}; needs more than {MIN_WORK_FRACTION:.0%} to decide: kept as in the file",
        }
    if work < 0:
        return -force_n, {
            "value": "compression_negative",
            "source": "detected",
            "evidence": evidence,
            "applied": "force negated",
        }
    return force_n, {"value": "compression_positive", "source": "detected", "evidence": evidence}


def velocity_against_position(
    v_m_s: npt.NDArray[np.float64], t_s: npt.NDArray[np.float64], x_m: npt.NDArray[np.float64]
) -> tuple[npt.NDArray[np.float64], VelocitySignRecord]:
    """Velocity with the sign of dx/dt, and the record for ``detected["velocity_sign"]``."""
    if v_m_s.size < 3:
        return v_m_s, {"flipped": False, "evidence": "too few samples to compare with dx/dt"}
    dxdt = np.gradient(x_m, t_s)
    if np.std(v_m_s) == 0 or np.std(dxdt) == 0:
        return v_m_s, {"flipped": False, "evidence": "velocity or position constant: not compared"}
    r = float(np.corrcoef(v_m_s, dxdt)[0, 1])
    if r < -0.5:
        return -v_m_s, {"flipped": True, "evidence": f"correlation with dx/dt was {r:.3f}: velocity negated"}
    return v_m_s, {"flipped": False, "evidence": f"correlation with dx/dt was {r:.3f}"}


def peak_velocity_forces(
    compression_n: npt.NDArray[np.float64], rebound_n: npt.NDArray[np.float64], convention: SignConvention
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], SignRecord, str]:
    """(compression > 0, rebound < 0, sign record, note on the rebound column)."""
    if convention == "compression_negative":
        compression_n, rebound_n = -compression_n, -rebound_n
        record: SignRecord = {"value": convention, "source": "hint", "applied": "forces negated"}
    elif convention == "compression_positive":
        record = {"value": convention, "source": "hint"}
    elif compression_n.size and float(np.median(compression_n)) < 0:
        compression_n, rebound_n = -compression_n, -rebound_n
        record = {
            "value": "compression_negative",
            "source": "detected",
            "applied": "forces negated",
            "evidence": f"compression forces were negative (median {-float(np.median(compression_n)):.4g} N)",
        }
    else:
        record = {
            "value": "compression_positive",
            "source": "detected",
            "evidence": f"compression forces are positive (median {float(np.median(compression_n)):.4g} N)"
            if compression_n.size
            else "no rows",
        }
    if rebound_n.size and float(np.median(rebound_n)) > 0:
        return compression_n, -rebound_n, record, "given as magnitudes: made negative"
    return compression_n, rebound_n, record, "given negative"
