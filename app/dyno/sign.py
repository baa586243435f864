"""Sign conventions: make force positive in compression (thesis section 2.3).

Time series: which way position and force run is decided in ``direction`` (from the static gas
force, the gas spring and the work); ``sign_record`` writes the force part of that decision as the
``detected["sign_convention"]`` record that readers of earlier versions know.

A velocity column is compared with dx/dt: when they are anti-correlated (r < -0.5) the velocity is
flipped, so that v > 0 is compression like x.

Peak-velocity tables: compression forces must be positive. ``auto`` flips both force columns when
the compression column's median is negative; rebound forces that are still positive (the file
gives magnitudes) are then made negative. Signed tables (one force column per setting, its sign
telling the direction): ``signed_table_directions``.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from .model import AxisRecord, Direction, DynoFormatError, SignConvention, SignRecord, VelocitySignRecord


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


def signed_table_directions(
    velocity_m_s: npt.NDArray[np.float64],
    force_n: npt.NDArray[np.float64],
    force_positive: Direction,
    column: str,
    number: int,
    lines: list[int],
) -> tuple[npt.NDArray[np.bool_], float, SignRecord]:
    """Which rows of a signed force-velocity table are compression, the factor that turns its
    forces to the thesis sign (+1 or -1), and the record for ``detected["sign_convention"]``.

    A table cannot tell which sign is compression: negating velocity and force together gives the
    same points with their directions swapped, and at one speed neither direction's force is
    reliably the larger. So the hint ``force_positive`` says which way the force is positive, and
    the velocity is taken to share the force's sign when most rows say so (the opposite when most
    rows disagree: the velocity is then negated). Under ``auto`` the velocity and the force must
    share their sign (a few rows may not: the gas force lifts slow rebound above zero) and
    positive is taken as compression, the thesis convention; a table whose signs disagree on most
    rows is refused, naming ``force_positive``. Velocities are non-zero here.
    """
    both = (velocity_m_s != 0) & (force_n != 0)
    same = np.sign(velocity_m_s) == np.sign(force_n)
    agree, disagree = int(np.count_nonzero(both & same)), int(np.count_nonzero(both & ~same))
    n = agree + disagree
    if force_positive == "auto":
        if disagree > agree:
            k = int(np.flatnonzero(both & ~same)[0])
            raise DynoFormatError(
                f"velocity and force have opposite signs in {disagree} of {n} rows of {column!r}: which direction "
                f"is positive cannot be told; set ParseHints.force_positive ('compression' if positive force is "
                f"compression, else 'extension')",
                line=lines[k],
                column=number,
            )
        force_sign = 1.0
        record: SignRecord = {
            "value": "compression_positive",
            "source": "undetermined",
            "evidence": f"velocity and force share their sign in {agree} of {n} rows: positive taken as "
            f"compression (the thesis convention); a table cannot tell, set force_positive='extension' if "
            f"positive is rebound",
        }
        velocity_sign = 1.0
    else:
        force_sign = 1.0 if force_positive == "compression" else -1.0
        velocity_sign = force_sign if agree >= disagree else -force_sign
        record = {
            "value": "compression_positive" if force_sign > 0 else "compression_negative",
            "source": "hint",
            "evidence": f"velocity {'shares' if agree >= disagree else 'opposes'} the force's sign in "
            f"{max(agree, disagree)} of {n} rows",
        }
        applied = (["forces negated"] if force_sign < 0 else []) + (["velocity negated"] if velocity_sign < 0 else [])
        if applied:
            record["applied"] = ", ".join(applied)
    return np.sign(velocity_m_s) == velocity_sign, force_sign, record
