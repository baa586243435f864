"""Velocity bands taken from the measured log, and the error an engineer reads in each of them.

Bands are the damper engineer's standard speeds in m/s, doubling from 25 mm/s: 0 to 0.025, 0.025 to
0.05, 0.05 to 0.1, 0.1 to 0.2, 0.2 to 0.4, 0.4 to 0.8, ..., cut off per direction after the band that
holds the log's largest speed in that direction. The edges depend on the measured velocity only,
never on the model (the former bands were fractions of the model's knee velocity, so two dampers
correlated on one log were cut differently and could not be compared band by band). Fixed edges in
m/s rather than fractions of the log's peak speed also make two logs comparable, and the narrow
low-speed bands resolve the bleed and knee region where dampers differ most; doubling widths give
equal steps on a logarithmic speed axis.

In every band: the samples n, RMSE, mean error (bias, measured - model) and largest |error| [N], and
the same figures in % of the band's mean measured |force| and in % of the direction's peak measured
|force|. No R^2 per band: inside a narrow band the measured force hardly varies, so R^2 says more
about the band's width than about the model.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

DIRECTIONS = (("compression", 1.0), ("rebound", -1.0))
"""Direction names and the sign of their velocity (thesis: compression positive)."""
FIRST_EDGE_M_S = 0.025
"""Upper edge of the slowest band [m/s]; every further edge doubles it."""
MAX_BANDS = 40
"""Most bands per direction [-]: 0.025 m/s doubled 39 times is beyond any speed a log can hold, so
this only bounds the loop."""


def band_edges(peak_speed_m_s: float) -> list[float]:
    """Edges of the standard bands up to the first edge above ``peak_speed_m_s``.

    Parameters
    ----------
    peak_speed_m_s : float
        The log's largest speed in one direction [m/s], not negative.

    Returns
    -------
    list of float
        Band edges [m/s] from 0; empty when the direction has no motion.

    Examples
    --------
    >>> band_edges(0.3)
    [0.0, 0.025, 0.05, 0.1, 0.2, 0.4]
    >>> band_edges(0.1), band_edges(0.0)
    ([0.0, 0.025, 0.05, 0.1, 0.2], [])
    """
    if not np.isfinite(peak_speed_m_s) or peak_speed_m_s <= 0:
        return []
    edges = [0.0, FIRST_EDGE_M_S]
    while edges[-1] <= peak_speed_m_s and len(edges) <= MAX_BANDS:
        edges.append(2.0 * edges[-1])
    return edges


def band_key(direction: str, lower_m_s: float, upper_m_s: float) -> str:
    """The ``by_band`` key of one band, e.g. ``compression.0.025-0.05_m_s``."""
    return f"{direction}.{lower_m_s:g}-{upper_m_s:g}_m_s"


@dataclass(frozen=True)
class BandMetrics:
    """Error of the model in one velocity band of one direction (error = measured - model).

    Speeds [m/s], forces [N], percentages [%]; ``*_pct`` are of the band's mean measured |force|
    (None when that is 0), ``*_pct_of_peak`` of the direction's largest measured |force|."""

    n: int
    lower_m_s: float
    upper_m_s: float
    mean_abs_measured_n: float
    rmse_n: float
    bias_n: float
    max_error_n: float
    rmse_pct: float | None
    bias_pct: float | None
    max_error_pct: float | None
    rmse_pct_of_peak: float | None
    max_error_pct_of_peak: float | None

    def to_dict(self) -> dict[str, Any]:
        return dict(self.__dict__)


def _pct(value_n: float, reference_n: float) -> float | None:
    return 100.0 * value_n / reference_n if reference_n > 0 else None


def band_metrics(
    measured_n: npt.NDArray[np.float64],
    model_n: npt.NDArray[np.float64],
    lower_m_s: float,
    upper_m_s: float,
    peak_force_n: float,
) -> BandMetrics | None:
    """The figures of one band; None for fewer than two samples.

    Parameters
    ----------
    measured_n, model_n : ndarray
        Measured and model force at the band's samples [N].
    lower_m_s, upper_m_s : float
        The band's edges [m/s].
    peak_force_n : float
        The direction's largest measured |force| [N], the reference of ``*_pct_of_peak``.

    Examples
    --------
    Measured 100 and 300 N, model 90 and 310 N: errors 10 and -10 N on a mean |force| of 200 N.

    >>> import numpy as np
    >>> m = band_metrics(np.array([100.0, 300.0]), np.array([90.0, 310.0]), 0.1, 0.2, 500.0)
    >>> m.rmse_n, m.bias_n, m.max_error_n, m.rmse_pct, m.rmse_pct_of_peak
    (10.0, 0.0, 10.0, 5.0, 2.0)
    """
    n = int(measured_n.size)
    if n < 2:
        return None
    error = measured_n - model_n
    rmse = float(np.sqrt(np.mean(error**2)))
    bias = float(np.mean(error))
    largest = float(np.max(np.abs(error)))
    mean_abs = float(np.mean(np.abs(measured_n)))
    return BandMetrics(
        n=n,
        lower_m_s=float(lower_m_s),
        upper_m_s=float(upper_m_s),
        mean_abs_measured_n=mean_abs,
        rmse_n=rmse,
        bias_n=bias,
        max_error_n=largest,
        rmse_pct=_pct(rmse, mean_abs),
        bias_pct=_pct(bias, mean_abs),
        max_error_pct=_pct(largest, mean_abs),
        rmse_pct_of_peak=_pct(rmse, peak_force_n),
        max_error_pct_of_peak=_pct(largest, peak_force_n),
    )


@dataclass(frozen=True)
class LogBands:
    """Per direction the band edges [m/s], and per direction and band the metrics (None below two
    samples). ``by_band`` keys: ``compression``, ``rebound`` (every sample moving that way) and
    :func:`band_key` of each band."""

    edges_m_s: dict[str, list[float]]
    by_band: dict[str, BandMetrics | None]


def log_bands(
    v_m_s: npt.NDArray[np.float64], measured_n: npt.NDArray[np.float64], model_n: npt.NDArray[np.float64]
) -> LogBands:
    """Cut a log into the standard velocity bands of each direction and measure the error in each.

    Parameters
    ----------
    v_m_s : ndarray
        Measured velocity at each sample [m/s], positive in compression.
    measured_n, model_n : ndarray
        Measured and model force at the same samples [N], without the static force.

    Returns
    -------
    LogBands
        The edges per direction [m/s] and the metrics per band [N, %]. A sample belongs to the band
        with ``lower <= |v| < upper`` (the slowest band: ``0 < |v|``); samples at rest to none.

    Examples
    --------
    >>> import numpy as np
    >>> v = np.array([0.01, 0.02, 0.03, 0.04, -0.01, -0.02])
    >>> bands = log_bands(v, 1000.0 * v, 1000.0 * v + 1.0)
    >>> bands.edges_m_s
    {'compression': [0.0, 0.025, 0.05], 'rebound': [0.0, 0.025]}
    >>> bands.by_band["compression.0.025-0.05_m_s"].n, bands.by_band["rebound.0-0.025_m_s"].bias_n
    (2, -1.0)
    """
    edges_m_s: dict[str, list[float]] = {}
    by_band: dict[str, BandMetrics | None] = {}
    for direction, sign in DIRECTIONS:
        speed = sign * v_m_s
        moving = speed > 0
        peak_speed = float(np.max(speed[moving])) if np.any(moving) else 0.0
        peak_force = float(np.max(np.abs(measured_n[moving]))) if np.any(moving) else 0.0
        edges = band_edges(peak_speed)
        edges_m_s[direction] = edges
        by_band[direction] = band_metrics(
            measured_n[moving], model_n[moving], 0.0, edges[-1] if edges else 0.0, peak_force
        )
        for lower, upper in itertools.pairwise(edges):
            mask = moving & (speed >= lower) & (speed < upper)
            by_band[band_key(direction, lower, upper)] = band_metrics(
                measured_n[mask], model_n[mask], lower, upper, peak_force
            )
    return LogBands(edges_m_s, by_band)
