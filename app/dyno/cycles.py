"""Cycles of a dyno motion: midstroke crossings with hysteresis, runs of steady cycles, and
sub-sample peaks (stroke ends, peak velocities) by local quadratic fits.

A cycle runs from one upward crossing of the centre line by the displacement (the rod passing
midstroke going into compression) to the next. Neither the crossing detection nor the peak fits
assume a sine: crank and slider-crank motions (x = r cos wt + sqrt(l^2 - r^2 sin^2 wt) - l) are
periodic with one upward crossing a cycle, which is all that is used.

Indices are fractional sample indices of a uniform grid; loops run per cycle, never per sample.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt


def upward_crossings(x: npt.NDArray[np.float64], centre: float, hysteresis: float) -> npt.NDArray[np.float64]:
    """Fractional indices where ``x`` rises through ``centre`` [same unit as x].

    A Schmitt trigger: a crossing counts only once x has been below ``centre - hysteresis`` and
    then rises above ``centre + hysteresis``, so noise around the centre line never adds a cycle.
    The crossing itself is placed, by linear interpolation, at the last rise through ``centre``
    between those two events.
    """
    high = x > centre + hysteresis
    low = x < centre - hysteresis
    armed = np.flatnonzero(high | low)
    if armed.size < 2:
        return np.empty(0)
    state = high[armed]
    rises = np.flatnonzero(~state[:-1] & state[1:])
    out = np.empty(rises.size)
    for n, r in enumerate(rises):
        a, b = armed[r], armed[r + 1]
        j = a + int(np.flatnonzero(x[a:b] < centre)[-1])
        out[n] = j + (centre - x[j]) / (x[j + 1] - x[j])
    return out


def cycle_strokes(
    x: npt.NDArray[np.float64], boundaries: npt.NDArray[np.float64], half_band: int
) -> npt.NDArray[np.float64]:
    """Peak-to-peak of ``x`` between consecutive fractional ``boundaries``, each end refined by
    :func:`quadratic_peaks` (so coarse sampling, 20 samples a cycle, does not make strokes of
    identical cycles differ by the 1 % a sample can miss the peak by)."""
    starts = np.floor(boundaries[:-1]).astype(np.int64)
    stops = np.ceil(boundaries[1:]).astype(np.int64) + 1
    high, _ = quadratic_peaks(x, window_extrema(x, starts, stops, maximum=True), half_band)
    low, _ = quadratic_peaks(x, window_extrema(x, starts, stops, maximum=False), half_band)
    return high - low


def quantisation_step(x: npt.NDArray[np.float64]) -> float:
    """The resolution of a quantised channel [same unit as x]: the smallest non-zero step between
    consecutive samples (an encoder's count, a logger's last digit), 0 for a continuous signal.

    A channel counts as quantised when that step is at least 1e-6 of its range and at least 10 %
    of the steps are whole multiples of it; noise or float rounding makes the smallest step far
    smaller than any real resolution, so a continuous channel fails the first test.
    """
    steps = np.abs(np.diff(x))
    span = float(np.ptp(x)) if x.size else 0.0
    moving = steps[steps > 1e-9 * span] if span > 0 else steps[:0]
    if moving.size == 0:
        return 0.0
    step = float(moving.min())
    if step < 1e-6 * span:
        return 0.0
    multiples = moving / step
    whole = np.abs(multiples - np.round(multiples)) < 0.01
    return step if float(np.mean(whole)) >= 0.1 else 0.0


def steady_runs(
    period_s: npt.NDArray[np.float64],
    stroke_m: npt.NDArray[np.float64],
    tolerance: float | npt.NDArray[np.float64],
    reference_cycles: int = 32,
    stroke_tolerance: float | npt.NDArray[np.float64] | None = None,
) -> list[tuple[int, int]]:
    """Split the cycle sequence into runs of steady cycles, half-open ranges of cycle indices.

    A run grows while the next cycle's period and stroke are both within their tolerance
    (relative; ``tolerance`` for the period, ``stroke_tolerance`` for the stroke, the same when
    None; either a number or one per cycle, so a cycle whose crossings are blurred by a coarse
    position reading may deviate more) of the run's medians (over its first ``reference_cycles``
    cycles, so a long run costs O(n) and cannot creep away with a slow drift); a cycle that is not
    starts a new run. Each run is then trimmed at both ends until every end cycle is within
    tolerance of the run's final medians, so the cycles of a start-up or stop ramp that joined the
    run fall off again. Every cycle belongs to at most one run; cycles trimmed off belong to none.
    """
    tol_p = np.broadcast_to(np.asarray(tolerance, dtype=float), period_s.shape)
    tol_s = tol_p if stroke_tolerance is None else np.broadcast_to(np.asarray(stroke_tolerance, float), period_s.shape)

    def off(k: int, p: float, s: float) -> bool:
        return bool(abs(period_s[k] / p - 1.0) > tol_p[k] or abs(stroke_m[k] / s - 1.0) > tol_s[k])

    runs: list[tuple[int, int]] = []
    n, start = period_s.size, 0
    while start < n:
        end = start + 1
        while end < n:
            if end - start <= reference_cycles:  # the reference is frozen after that many cycles
                p_ref, s_ref = float(np.median(period_s[start:end])), float(np.median(stroke_m[start:end]))
            if off(end, p_ref, s_ref):
                break
            end += 1
        lo, hi = start, end
        for _ in range(5):
            p, s = float(np.median(period_s[lo:hi])), float(np.median(stroke_m[lo:hi]))
            new_lo, new_hi = lo, hi
            while new_lo < new_hi and off(new_lo, p, s):
                new_lo += 1
            while new_hi > new_lo and off(new_hi - 1, p, s):
                new_hi -= 1
            if (new_lo, new_hi) == (lo, hi) or new_lo == new_hi:
                lo, hi = new_lo, new_hi
                break
            lo, hi = new_lo, new_hi
        if hi > lo:
            runs.append((lo, hi))
        start = end
    return runs


def relative_drift(values: npt.NDArray[np.float64]) -> float:
    """Change over the sequence by its least-squares line, relative to its median [-]: slope *
    (n - 1) / median. A sweep (chirp) whose period shortens a little every cycle drifts by the
    sum of those steps although each cycle matches its neighbours; a steady run whose values only
    scatter drifts by about the scatter * sqrt(12 / n)."""
    n = values.size
    if n < 2:
        return 0.0
    k = np.arange(n, dtype=float) - 0.5 * (n - 1)
    slope = float(np.dot(k, values - values.mean()) / np.dot(k, k))
    return abs(slope) * (n - 1) / float(np.median(values))


def self_similarity(x: npt.NDArray[np.float64], first: float, last: float, period_samples: float) -> float:
    """Correlation [-] of ``x`` over fractional indices [first, last - period) with itself one
    ``period_samples`` later (linear interpolation at the fractional lag).

    1 for a motion that repeats itself every period (whatever its shape, crank or sine), near 0 for
    a random one; a coarse position reading lowers it by about (q / amplitude)^2 / 6, a drifting
    period or amplitude by the drift over one period.
    """
    # At most ~20,000 sample pairs: the correlation of a long log needs no more, and it stays cheap.
    stride = max(1, math.floor((last - period_samples - first) / 20_000))
    i = np.arange(math.ceil(first), math.floor(last - period_samples) + 1, stride, dtype=float)
    if i.size < 4:
        return 0.0
    a = x[i.astype(np.int64)]
    b = at_fraction(x, i + period_samples)
    a, b = a - a.mean(), b - b.mean()
    denominator = math.sqrt(float(np.dot(a, a)) * float(np.dot(b, b)))
    return float(np.dot(a, b) / denominator) if denominator > 0 else 0.0


def autocorrelation_peak(x: npt.NDArray[np.float64], min_lag: int, max_lag: int) -> tuple[float, int]:
    """Highest normalised autocorrelation [-] of ``x`` (mean removed, unbiased: each lag divided
    by its overlap) at lags ``min_lag`` .. ``max_lag`` [samples] past its first zero, and that lag.

    A periodic motion peaks near 1 at its period; white noise and a random road stay low (their
    autocorrelation decays within a correlation time and does not come back). One FFT, O(n log n).
    """
    y = x - x.mean()
    n = y.size
    size = 1 << (2 * n - 1).bit_length()
    spectrum = np.fft.rfft(y, size)
    acf = np.fft.irfft(spectrum * np.conj(spectrum), size)[:n]
    if not acf[0] > 0:
        return 0.0, 0
    acf = acf / (n - np.arange(n)) / (acf[0] / n)
    max_lag = min(max_lag, n - 1)
    below = np.flatnonzero(acf[: max_lag + 1] <= 0)
    start = max(min_lag, int(below[0]) if below.size else max_lag)
    if start >= max_lag:
        return 0.0, 0
    lag = start + int(np.argmax(acf[start : max_lag + 1]))
    return float(acf[lag]), lag


def window_extrema(
    y: npt.NDArray[np.float64],
    starts: npt.NDArray[np.int64] | npt.NDArray[np.float64],
    stops: npt.NDArray[np.int64] | npt.NDArray[np.float64],
    maximum: bool,
) -> npt.NDArray[np.int64]:
    """Index of the maximum (or minimum) of ``y`` in each window [start, stop) (whole numbers, as
    integers or floats; the indices returned are integers)."""
    out = np.empty(starts.size, dtype=np.int64)
    pick = np.argmax if maximum else np.argmin
    for n, (a, b) in enumerate(zip(starts, stops, strict=True)):
        a, b = max(int(a), 0), min(int(b), y.size)
        out[n] = a + int(pick(y[a:b]))
    return out


def _stencil(
    centres: npt.NDArray[np.int64], half_band: int, size: int
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.int64], npt.NDArray[np.float64]]:
    """Sample offsets -h..h, the index matrix (cycles x 2h+1, clipped into the array) and the
    pseudo-inverse of the quadratic Vandermonde matrix of the offsets."""
    u = np.arange(-half_band, half_band + 1, dtype=float)
    index = np.clip(centres[:, None] + np.arange(-half_band, half_band + 1)[None, :], 0, size - 1)
    vandermonde = np.stack([np.ones_like(u), u, u * u], axis=1)
    return u, index, np.linalg.pinv(vandermonde)


def quadratic_peaks(
    y: npt.NDArray[np.float64], centres: npt.NDArray[np.int64], half_band: int
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Sub-sample extremum near each integer index of ``centres``: a least-squares parabola through
    the 2 * half_band + 1 samples around it, evaluated at its vertex.

    Returns (value, offset [samples] of the vertex from the centre). Where the parabola has no vertex
    inside the band (flat or noisy data), the sample value at the centre is kept (offset 0). For a
    sine sampled at n points a cycle with a band of +-n/40 the fit's own error is below 3e-5 of the
    amplitude; the band averages the noise of about n/20 samples.
    """
    half_band = max(int(half_band), 1)
    _, index, pinv = _stencil(centres, half_band, y.size)
    c0, c1, c2 = (y[index] @ pinv.T).T
    with np.errstate(divide="ignore", invalid="ignore"):
        vertex = -c1 / (2.0 * c2)
    ok = np.isfinite(vertex) & (np.abs(vertex) <= half_band)
    vertex = np.where(ok, vertex, 0.0)
    value = np.where(ok, c0 + c1 * vertex + c2 * vertex * vertex, y[centres])
    return value, vertex


def quadratic_values(
    y: npt.NDArray[np.float64], centres: npt.NDArray[np.int64], half_band: int, offsets: npt.NDArray[np.float64]
) -> npt.NDArray[np.float64]:
    """Value of ``y`` at ``centres + offsets`` (fractional samples) from the same local parabola
    as :func:`quadratic_peaks` (used for the force at the time of peak velocity)."""
    half_band = max(int(half_band), 1)
    _, index, pinv = _stencil(centres, half_band, y.size)
    c0, c1, c2 = (y[index] @ pinv.T).T
    value: npt.NDArray[np.float64] = c0 + c1 * offsets + c2 * offsets * offsets
    return value


def at_fraction(values: npt.NDArray[np.float64], index: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """Linear interpolation of ``values`` (per sample) at fractional sample ``index``."""
    i = np.clip(np.floor(index).astype(np.int64), 0, values.size - 2)
    w = index - i
    return values[i] * (1.0 - w) + values[i + 1] * w


def half_band_samples(period_samples: float, fraction: float) -> int:
    """Half-width of the peak fit band [samples] for ``fraction`` of a period either side."""
    return max(1, math.floor(fraction * period_samples + 0.5))
