"""Physics sanity checks on a characterisation (issue 12, item 7): each failed check is a warning
that states the numbers, the tolerance and what the failure usually means.

- friction < 0 in either direction (beyond a tolerance): the damper cannot push the rod along; usually the static force
  is wrong (a rest reading off midstroke, the symmetric-friction assumption) or force and position
  disagree in sign;
- energy per cycle <= 0: a passive damper dissipates; a negative loop integral means force or
  position runs the other way (a swapped sign convention);
- static force from the low-speed fit against the force read at rest in the log's first or last
  quiet part (corrected by the fitted gas stiffness to the rest position), off by more than
  ``max(tolerance_n, tolerance_fraction * |rest|)``;
- a velocity column against dx/dt of the position: a ratio off 1 by more than the tolerance,
  with the unit mix-up the ratio matches (10x: a cm/s column read as mm/s);
- a sampling rate the file states (its metadata, or a sample-rate column) against the rate of its
  time stamps.

The checks only read numbers already computed; none changes a result.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping

import numpy as np
import numpy.typing as npt

from app.core.units import factor

from .signals import rest_mask

_VELOCITY_UNITS = ("m/s", "cm/s", "mm/s", "in/s", "ft/s")
"""The velocity units a rig writes, whose mix-ups the velocity check names (factors from the unit
registry, :mod:`app.core.units`)."""

_RATE_KEY = re.compile(r"(sampl\w*|scan|acquisition|logging|daq)[\s_-]*(rate|freq\w*)|^fs$|^rate$", re.I)
_RATE_VALUE = re.compile(r"^\s*([0-9]+(?:[.,][0-9]*)?(?:[eE][+-]?[0-9]+)?)\s*(k?hz|/s|sps|s-1)?\s*$", re.I)


def friction(
    segment: int | None, friction_compression_n: float, friction_rebound_n: float, tolerance_n: float = 0.0
) -> list[str]:
    """A warning for each direction whose friction is below ``-tolerance_n`` [N]."""
    where = "log" if segment is None else f"segment {segment}"
    out = []
    for direction, value in (("compression", friction_compression_n), ("rebound", friction_rebound_n)):
        if value < -tolerance_n:
            out.append(
                f"{where}: friction in {direction} is {value:.3g} N < 0 (beyond the {tolerance_n:g} N the fit "
                "scatters by), which no damper has: the static force "
                "is probably off (set static_force_method 'rest' or 'given'), or force and position "
                "disagree in sign"
            )
    return out


def energy(segment: int, energy_per_cycle_j: float) -> list[str]:
    """A warning when a segment's mean energy per cycle is not positive."""
    if energy_per_cycle_j > 0:
        return []
    return [
        f"segment {segment}: energy per cycle is {energy_per_cycle_j:.3g} J <= 0, but a damper dissipates: "
        "the force or the position probably runs the other way (check the sign convention and which way "
        "position increases)"
    ]


def rest_reading(
    x_m: npt.NDArray[np.float64],
    force_n: npt.NDArray[np.float64],
    window_samples: int,
    tolerance_m: float,
    first_moving: int,
    last_moving: int,
) -> tuple[float, float, str] | None:
    """(median force [N], median position [m], where) of the rest at the log's start (before
    sample ``first_moving``) or else its end (from ``last_moving``); None without a rest of
    ``window_samples``."""
    for where, part in (("start", slice(0, first_moving)), ("end", slice(last_moving, x_m.size))):
        x, f = x_m[part], force_n[part]
        if x.size < window_samples:
            continue
        resting = rest_mask(x, window_samples, tolerance_m)
        if int(resting.sum()) >= window_samples:
            return float(np.median(f[resting])), float(np.median(x[resting])), where
    return None


def static_against_rest(
    static_force_n: float,
    rest_force_n: float,
    where: str,
    tolerance_n: float,
    tolerance_fraction: float,
    fit_samples: int,
) -> list[str]:
    """A warning when the fitted static force and the rest reading differ by more than the
    tolerance (both at midstroke); ``fit_samples`` is how many samples the low-speed fit used."""
    allowed = max(tolerance_n, tolerance_fraction * abs(rest_force_n))
    difference = static_force_n - rest_force_n
    if abs(difference) <= allowed:
        return []
    ratio = f" ({static_force_n / rest_force_n:.3g} times it)" if rest_force_n != 0 else ""
    return [
        f"static force from the low-speed fit is {static_force_n:.4g} N, the force read at rest at the log's "
        f"{where} is {rest_force_n:.4g} N{ratio}: they differ by {difference:+.3g} N, more than the "
        f"{allowed:.3g} N allowed; the friction is unequal between directions (the fit assumes equal), the "
        f"load cell drifted, or the {fit_samples} low-speed samples of the fit are too few (a slower test or a "
        "higher sampling rate gives more): consider static_force_method 'rest'"
    ]


def velocity_ratio(v_column_m_s: npt.NDArray[np.float64], v_dx_dt_m_s: npt.NDArray[np.float64]) -> float | None:
    """Least-squares factor r of v_column = r * dx/dt over the samples [-]; None when dx/dt is 0."""
    denominator = float(np.dot(v_dx_dt_m_s, v_dx_dt_m_s))
    if not denominator > 0:
        return None
    return float(np.dot(v_column_m_s, v_dx_dt_m_s) / denominator)


def velocity_column(segment: int, ratio: float | None, tolerance: float) -> list[str]:
    """A warning when the velocity column is not dx/dt within ``tolerance`` (relative), naming the
    unit mix-up whose factor the ratio matches within the same tolerance."""
    if ratio is None or abs(ratio - 1.0) <= tolerance:
        return []
    si_m_s = {unit: factor(unit, "velocity") for unit in _VELOCITY_UNITS}
    matches = [
        f"a {true} column read as {read}"
        for read, read_si in si_m_s.items()
        for true, true_si in si_m_s.items()
        if read != true and abs(ratio / (read_si / true_si) - 1.0) <= tolerance
    ]
    looks = f"; it looks like {' or '.join(matches)}: set velocity_unit" if matches else ""
    return [
        f"segment {segment}: the velocity column is {ratio:.4g} times dx/dt of the position (tolerance "
        f"{100 * tolerance:.3g} %){looks}; peaks and diagrams use the column as read"
    ]


def stated_sample_rates(metadata: Mapping[str, str], detected: Mapping[str, object]) -> list[tuple[str, float]]:
    """Sampling rates the file itself states [Hz], with where each was found: metadata entries
    named like a sampling rate (``Sample rate: 1 kHz``, ``Scan rate``, ``fs``) and a sample-rate
    column's value (``detected["sample_rate_column_hz"]``, set by the parser when the file has one)."""
    out: list[tuple[str, float]] = []
    for key, value in metadata.items():
        if not _RATE_KEY.search(key.strip()):
            continue
        m = _RATE_VALUE.match(str(value))
        if m is None:
            continue
        number = float(m.group(1).replace(",", "."))
        scale = 1000.0 if (m.group(2) or "").lower() == "khz" else 1.0
        if number > 0:
            out.append((f"metadata {key!r}", number * scale))
    column = detected.get("sample_rate_column_hz")
    if isinstance(column, int | float) and column > 0:
        out.append(("the sample-rate column", float(column)))
    return out


def sample_rate(stated: Iterable[tuple[str, float]], time_base_hz: float, tolerance: float) -> list[str]:
    """A warning for each stated rate that is not the time stamps' rate within ``tolerance``."""
    out = []
    for where, rate_hz in stated:
        if abs(rate_hz / time_base_hz - 1.0) <= tolerance:
            continue
        out.append(
            f"{where} states {rate_hz:.6g} Hz but the time stamps step at {time_base_hz:.6g} Hz "
            f"({rate_hz / time_base_hz:.3g} times): the log was probably decimated or resampled after it was "
            "recorded, or the time column's unit is wrong; the time stamps were used"
        )
    return out
