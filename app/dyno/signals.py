"""Signal conditioning of a measured dyno log: a uniform time base, Savitzky-Golay derivatives,
a robust noise level, rest (stationary) detection and the linear drift of a channel.

Everything is vectorised over samples (no Python loop per sample). SI units throughout.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt
from scipy.ndimage import maximum_filter1d, minimum_filter1d
from scipy.signal import oaconvolve, savgol_coeffs, savgol_filter

TimeBaseMethod = Literal["uniform", "median_dt", "resampled"]

# Above this many taps an overlap-add FFT convolution beats scipy's direct convolve1d.
_FFT_TAPS = 64


@dataclass(frozen=True)
class TimeBase:
    """How the log's time stamps were turned into the uniform step the derivatives need.

    - ``uniform``: every step equals the median step within ``uniform_tolerance`` (relative), or
      the stamps are a uniform grid written to a fixed number of decimals (a 256 Hz log stamped to
      the microsecond has steps of 3906 and 3907 us: that is the printing, not the rig).
    - ``median_dt``: the steps jitter by at most ``jitter_tolerance``; the median step is used as the
      derivative's ``delta`` and the samples are kept as they are.
    - ``resampled``: the steps vary more (gaps, irregular logging); every channel is linearly
      interpolated onto a uniform grid of the median step starting at the first time stamp.
    """

    method: TimeBaseMethod
    dt_s: float
    sample_rate_hz: float
    max_step_deviation: float  # max |dt_i - median dt| / median dt [-] of the original stamps
    samples_in: int
    samples_used: int


def time_base(
    t_s: npt.NDArray[np.float64], uniform_tolerance: float = 1e-6, jitter_tolerance: float = 0.01
) -> TimeBase:
    """Classify the time stamps ``t_s`` [s] (strictly increasing) into a :class:`TimeBase`."""
    dt = np.diff(t_s)
    dt_median = float(np.median(dt))
    deviation = float(np.max(np.abs(dt - dt_median)) / dt_median) if dt.size else 0.0
    if deviation <= uniform_tolerance or _rounded_grid(t_s):
        method: TimeBaseMethod = "uniform"
        samples_used = t_s.size
    elif deviation <= jitter_tolerance:
        method, samples_used = "median_dt", t_s.size
    else:
        method = "resampled"
        samples_used = math.floor((t_s[-1] - t_s[0]) / dt_median + 1e-9) + 1
    return TimeBase(method, dt_median, 1.0 / dt_median, deviation, int(t_s.size), samples_used)


def _rounded_grid(t_s: npt.NDArray[np.float64], max_decimals: int = 9) -> bool:
    """Whether ``t_s`` is a uniform grid rounded to the fewest decimals that write every stamp
    exactly: that digit at most 10 % of the step, every step within one digit of the median step, and
    every stamp within one digit of the least-squares line through the stamps (rounding leaves half
    a digit; a jitter smaller than the printed digit cannot be told from it anyway)."""
    if t_s.size < 3:
        return False
    span = float(np.max(np.abs(t_s)))
    for decimals in range(max_decimals + 1):
        unit = 10.0**-decimals
        noise = 1e-9 * unit + 4 * np.finfo(float).eps * span
        if np.all(np.abs(t_s / unit - np.round(t_s / unit)) * unit <= noise):
            break
    else:
        return False
    steps = np.diff(t_s)
    step = float(np.median(steps))
    if unit > 0.1 * step or float(np.max(np.abs(steps - step))) > unit + noise:
        return False  # a step that differs by more than the printed digit is a gap or jitter
    k = np.arange(t_s.size, dtype=float)
    slope, intercept = np.polyfit(k, t_s, 1)
    return bool(np.max(np.abs(t_s - (intercept + slope * k))) <= unit + noise)


def resample(t_s: npt.NDArray[np.float64], base: TimeBase, channel: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """Linear interpolation of ``channel`` (sampled at ``t_s``) onto the uniform grid of ``base``."""
    grid: npt.NDArray[np.float64] = t_s[0] + base.dt_s * np.arange(base.samples_used, dtype=float)
    return np.interp(grid, t_s, channel)


def savgol_window_samples(period_s: float, dt_s: float, fraction_of_period: float, polyorder: int) -> int:
    """Odd Savitzky-Golay window of about ``fraction_of_period`` of a period [samples], at least
    ``polyorder + 2`` (odd) so the fit is a smoothing one."""
    window = round(fraction_of_period * period_s / dt_s)
    return odd_window(window, polyorder)


def odd_window(window: int, polyorder: int) -> int:
    """``window`` rounded up to odd and to at least polyorder + 2 (odd)."""
    window = max(window, polyorder + 2)
    return window if window % 2 == 1 else window + 1


def savgol(y: npt.NDArray[np.float64], window: int, polyorder: int, deriv: int, dt_s: float) -> npt.NDArray[np.float64]:
    """Savitzky-Golay smoothing (deriv=0) or derivative (deriv >= 1) of ``y`` on a uniform step
    ``dt_s`` [s], identical to ``scipy.signal.savgol_filter(..., mode="interp")``.

    Long windows (> 64 taps) use an overlap-add FFT convolution for the interior and savgol_filter
    on the two edge blocks, where mode="interp" fits one polynomial to the first / last window.
    """
    n = y.size
    if window > n:
        window = odd_window(n if n % 2 == 1 else n - 1, polyorder)
        if window > n:
            raise ValueError(f"{n} samples are too few for a Savitzky-Golay fit of order {polyorder}")
    if window <= _FFT_TAPS:
        return savgol_filter(y, window, polyorder, deriv=deriv, delta=dt_s, mode="interp")
    coefficients = savgol_coeffs(window, polyorder, deriv=deriv, delta=dt_s, use="conv")
    out = oaconvolve(y, coefficients, mode="same")
    half = window // 2
    out[: half + 1] = savgol_filter(y[:window], window, polyorder, deriv=deriv, delta=dt_s, mode="interp")[: half + 1]
    out[n - half - 1 :] = savgol_filter(y[n - window :], window, polyorder, deriv=deriv, delta=dt_s, mode="interp")[
        half:
    ]
    return out


def noise_std(y: npt.NDArray[np.float64]) -> float:
    """Robust white-noise standard deviation of ``y`` from its second differences.

    For white noise of variance s^2 the second difference has variance 6 s^2; the median absolute
    deviation (times 1.4826) makes it blind to the smooth signal and to outliers. A finely sampled
    smooth signal contributes (w dt)^2 A, negligible at dyno sampling rates.
    """
    if y.size < 3:
        return 0.0
    d2 = y[2:] - 2.0 * y[1:-1] + y[:-2]
    return float(1.4826 * np.median(np.abs(d2 - np.median(d2))) / math.sqrt(6.0))


def rest_mask(x_m: npt.NDArray[np.float64], window_samples: int, tolerance_m: float) -> npt.NDArray[np.bool_]:
    """Samples whose centred window of ``window_samples`` moves by less than ``tolerance_m``
    (max - min of x) [m]: the rod is at rest there."""
    window = max(int(window_samples), 1)
    spread = maximum_filter1d(x_m, window, mode="nearest") - minimum_filter1d(x_m, window, mode="nearest")
    return spread < tolerance_m


@dataclass(frozen=True)
class ChannelDrift:
    """Drift of a channel over a time range: values at the start and end (median of the first and
    last 1 % of the samples, at least one), mean, end - start, and the least-squares slope."""

    start: float
    end: float
    mean: float
    change: float
    slope_per_s: float
    duration_s: float


def channel_drift(t_s: npt.NDArray[np.float64], y: npt.NDArray[np.float64]) -> ChannelDrift:
    """Start, end, mean and linear slope [unit / s] of ``y`` sampled at ``t_s`` [s]."""
    edge = max(1, y.size // 100)
    start, end = float(np.median(y[:edge])), float(np.median(y[-edge:]))
    tc = t_s - t_s.mean()
    denominator = float(np.dot(tc, tc))
    slope = float(np.dot(tc, y - y.mean()) / denominator) if denominator > 0 else 0.0
    return ChannelDrift(start, end, float(y.mean()), end - start, slope, float(t_s[-1] - t_s[0]))
