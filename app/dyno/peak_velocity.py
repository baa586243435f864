"""Peak-velocity tables (one row per test speed: velocity, compression force, rebound force), as
vendors export them, e.g. ``Velocity (in/s), Comp (lbf), Reb (lbf)`` or
``v [m/s];F_bump [N];F_rebound [N]``, to a ``DynoLog`` of kind ``peak_velocity`` in SI.

Velocities are peak speeds, so they are magnitudes: a table that writes them all negative is
taken by absolute value (recorded); mixed signs are an error. Forces follow
``sign.peak_velocity_forces``: compression positive, rebound negative.
"""

from __future__ import annotations

import numpy as np

from . import units as U
from .columns import Selection, require, unit_of
from .datablock import FloatParser, extract, report
from .layout import Layout, Source
from .model import Detected, DynoFormatError, DynoLog, ParseHints, SignConvention
from .sign import peak_velocity_forces


def build(
    source: Source, layout: Layout, selection: Selection, hints: ParseHints, detected: Detected, names: dict[int, str]
) -> DynoLog:
    velocity = require(selection, "velocity", layout.header_line, "Velocity, Vel, Speed or v")
    compression = selection.used["compression_force"]
    rebound = selection.used["rebound_force"]
    used = {"velocity": velocity, "compression_force": compression, "rebound_force": rebound}
    detected["columns"] = {c.name: quantity for quantity, c in used.items()}
    for quantity, col in selection.used.items():
        if col not in used.values():
            detected["ignored_columns"][col.name] = f"{quantity} column: not used in a peak-velocity table"
    block = extract(source, layout.data_start, layout.ncols, {c.index: FloatParser() for c in used.values()}, names)
    report(block, detected)
    if block.rows < 1:
        raise DynoFormatError("no data rows in the peak-velocity table", line=layout.header_line)

    units = {quantity: unit_of(c, block.values[c.index], hints) for quantity, c in used.items()}
    detected["units"] = units
    v = U.to_si(block.values[velocity.index], "velocity", units["velocity"]["unit"])
    if np.any(v < 0):
        if np.all(v <= 0):
            v = -v
            detected["velocity_note"] = "velocities given negative: magnitudes used"
        else:
            first = np.sign(v[v != 0][0])
            k = int(np.flatnonzero(np.sign(v) == -first)[0])
            raise DynoFormatError(
                f"peak velocities change sign ({block.values[velocity.index][k]:g}): expected magnitudes, one "
                f"row per test speed",
                line=int(block.lines[k]),
                column=velocity.number,
            )
    comp = U.to_si(block.values[compression.index], "force", units["compression_force"]["unit"])
    reb = U.to_si(block.values[rebound.index], "force", units["rebound_force"]["unit"])
    force = hints.force_direction
    convention: SignConvention = (
        "auto" if force == "auto" else "compression_positive" if force == "compression" else "compression_negative"
    )
    comp, reb, detected["sign_convention"], detected["rebound_force"] = peak_velocity_forces(comp, reb, convention)
    if hints.position_increases != "auto":
        detected["warnings"].append("ParseHints.position_increases ignored: a peak-velocity table has no position")
    if comp.size and float(np.median(comp)) < 0:
        detected["warnings"].append("compression forces are negative after the sign convention was applied")
    return DynoLog(
        kind="peak_velocity",
        pv_velocity_m_s=v,
        pv_compression_force_n=comp,
        pv_rebound_force_n=reb,
        metadata=layout.metadata,
        detected=detected,
    )
