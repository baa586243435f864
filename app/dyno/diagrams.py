"""Integrals and fits over the measured characteristic (CVP) and work diagrams.

- Work diagram (x, F): energy per cycle E = closed-loop integral of F dx [J] (compare eq 5.4,
  E = 2 pi^2 A^2 c f for a linear damper).
- CVP (v, F): hysteresis loop area per direction, -integral of F dv over the samples of one stroke
  direction [N m/s] (see :func:`cumulative_direction_integrals` for the precise definition).
- CVP low-speed region: F = a + b v (+ k x) per direction, whose intercepts give the static force
  and friction (thesis sections 5.3 and 6.1.1; the procedure is in app.dyno.characterise).

Integrals are cumulative trapezoid sums over the samples, evaluated at fractional cycle boundaries
by linear interpolation, so a cycle is integrated over exactly one period, not a whole number of
samples (at 300 samples a cycle a missing sample at midstroke would cost 0.6 % of the energy).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from .cycles import at_fraction


def cumulative_work(x_m: npt.NDArray[np.float64], force_n: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """C[i] = integral of F dx from sample 0 to sample i, trapezoid rule [J]."""
    out = np.empty(x_m.size)
    out[0] = 0.0
    np.cumsum(0.5 * (force_n[1:] + force_n[:-1]) * np.diff(x_m), out=out[1:])
    return out


def cumulative_direction_integrals(
    v_m_s: npt.NDArray[np.float64], force_n: npt.NDArray[np.float64]
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Cumulative integral of F dv [N m/s] split by stroke direction: (compression v > 0,
    rebound v <= 0). A sample interval through v = 0 is cut at the interpolated zero, each part
    going to its own direction, so each direction's path starts and ends exactly at v = 0 and a
    constant force (the static gas force) integrates to zero over it.

    The hysteresis area of a direction over a cycle is -(C(end) - C(start)). Over a steady cycle
    this is the area enclosed by that direction's loop in the (v, F) plane, positive when the
    force lags the velocity (the accelerating branch below the decelerating one in magnitude).
    """
    v0, v1 = v_m_s[:-1], v_m_s[1:]
    c0, c1 = v0 > 0, v1 > 0
    increment = 0.5 * (force_n[1:] + force_n[:-1]) * (v1 - v0)
    compression = np.where(c0 & c1, increment, 0.0)
    rebound = np.where(~c0 & ~c1, increment, 0.0)
    cut = np.flatnonzero(c0 != c1)
    if cut.size:
        va, vb = v0[cut], v1[cut]
        fa, fb = force_n[cut], force_n[cut + 1]
        alpha = va / (va - vb)
        fz = fa + alpha * (fb - fa)
        first = 0.5 * (fa + fz) * (0.0 - va)  # from v_a to 0, direction of v_a
        second = 0.5 * (fz + fb) * (vb - 0.0)  # from 0 to v_b, direction of v_b
        a_comp = c0[cut]
        compression[cut] = np.where(a_comp, first, second)
        rebound[cut] = np.where(a_comp, second, first)
    c_comp = np.concatenate(([0.0], np.cumsum(compression)))
    c_reb = np.concatenate(([0.0], np.cumsum(rebound)))
    return c_comp, c_reb


def between(cumulative: npt.NDArray[np.float64], boundaries: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """Integral between consecutive fractional sample ``boundaries`` of a cumulative array."""
    values = at_fraction(cumulative, boundaries)
    return np.diff(values)


MIN_LOW_SPEED_SAMPLES = 10
"""Fewest samples per direction of a low-speed fit [-]. The fit has five unknowns; a coarse log (25
samples a cycle, about one a cycle in the band) with fewer gave static forces 3x the gas force."""


@dataclass(frozen=True)
class LowSpeedFit:
    """F = a_c + b_c v (+ k x) for compression samples and F = a_r + b_r v (+ k x) for rebound
    samples in the low-speed band, one least-squares fit (k shared).

    intercept_*_n are F at v -> 0 of each direction at x = centre (midstroke) [N]; slope_*_n_s_m
    [N s/m]; stiffness_n_m the shared slope dF/dx [N/m] (None when not fitted); the band
    [m/s] is of |v|; samples_* the number of samples used; rms_residual_n the fit's RMS residual [N].
    """

    intercept_compression_n: float
    intercept_rebound_n: float
    slope_compression_n_s_m: float
    slope_rebound_n_s_m: float
    stiffness_n_m: float | None
    band_compression_m_s: tuple[float, float]
    band_rebound_m_s: tuple[float, float]
    samples_compression: int
    samples_rebound: int
    rms_residual_n: float


def low_speed_fit(
    v_m_s: npt.NDArray[np.float64],
    force_n: npt.NDArray[np.float64],
    x_rel_m: npt.NDArray[np.float64],
    band_compression_m_s: tuple[float, float],
    band_rebound_m_s: tuple[float, float],
    fit_stiffness: bool,
) -> LowSpeedFit | None:
    """Fit the low-speed region of a CVP (see :class:`LowSpeedFit`); ``x_rel_m`` is x minus the
    segment's midstroke [m]; bands are (low, high) of |v| [m/s]. None with fewer than
    :data:`MIN_LOW_SPEED_SAMPLES` samples in
    a direction."""
    comp = (v_m_s > band_compression_m_s[0]) & (v_m_s < band_compression_m_s[1])
    reb = (v_m_s < -band_rebound_m_s[0]) & (v_m_s > -band_rebound_m_s[1])
    n_c, n_r = int(comp.sum()), int(reb.sum())
    if n_c < MIN_LOW_SPEED_SAMPLES or n_r < MIN_LOW_SPEED_SAMPLES:
        return None
    use = comp | reb
    v, f, x, is_c = v_m_s[use], force_n[use], x_rel_m[use], comp[use]
    columns = [is_c.astype(float), v * is_c, (~is_c).astype(float), v * ~is_c]
    # x spread at low speed is the stroke ends; without it (or when asked) no stiffness column.
    stiffness_ok = fit_stiffness and float(np.ptp(x)) > 0
    if stiffness_ok:
        columns.append(x)
    design = np.stack(columns, axis=1)
    solution, *_ = np.linalg.lstsq(design, f, rcond=None)
    residual = f - design @ solution
    return LowSpeedFit(
        intercept_compression_n=float(solution[0]),
        intercept_rebound_n=float(solution[2]),
        slope_compression_n_s_m=float(solution[1]),
        slope_rebound_n_s_m=float(solution[3]),
        stiffness_n_m=float(solution[4]) if stiffness_ok else None,
        band_compression_m_s=(float(band_compression_m_s[0]), float(band_compression_m_s[1])),
        band_rebound_m_s=(float(band_rebound_m_s[0]), float(band_rebound_m_s[1])),
        samples_compression=n_c,
        samples_rebound=n_r,
        rms_residual_n=float(np.sqrt(np.mean(residual * residual))),
    )


def decimation_stride(samples: int, max_points: int | None) -> int:
    """Take every ``stride``-th sample so that at most ``max_points`` remain (1 keeps all)."""
    if max_points is None or samples <= max_points:
        return 1
    return -(-samples // max_points)
