"""Sign conventions: make force positive in compression (thesis section 2.3).

Time series: which way position and force run is decided in ``direction`` (from the static gas
force, the gas spring and the work); ``sign_record`` writes the force part of that decision as the
``detected["sign_convention"]`` record that readers of earlier versions know.

A velocity column is compared with dx/dt: when they are anti-correlated (r < -0.5) the velocity is
flipped, so that v > 0 is compression like x.

Peak-velocity tables: compression forces must be positive. ``auto`` flips both force columns when
the compression column's median is negative; rebound forces that are still positive (the file
gives magnitudes) are then made negative.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from .model import AxisRecord, SignConvention, SignRecord, VelocitySignRecord


def sign_record(force: AxisRecord) -> SignRecord:
    """``detected["sign_convention"]`` (the older record, kept for its readers) from the force axis
    of ``direction.decide``."""
    record: SignRecord = {
        "value": "compression_positive" if force["value"] == "compression" else "compression_negative",
        "source": force["source"],
    }
    if force["source"] != "hint":
        record["evidence"] = force["evidence"]
    if "applied" in force:
        record["applied"] = force["applied"]
    return record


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
