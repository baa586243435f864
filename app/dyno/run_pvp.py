"""The peak-velocity diagram of a correlated log: one point per constant-frequency run and direction.

A PVP (thesis section 2.3) is the force at a test's peak velocity, one point per test. In a log of
several runs (segments) each run is such a test: for every stroke of a run (a stretch of samples
moving one way) the sample of largest speed is its peak instant; the run's point is the mean over
its strokes of the measured velocity, the measured force and the model's force at those same
instants. The model was simulated on the measured motion, so no sine is assumed: on a coarse log the
point is the sampled peak, for model and measurement alike.

Strokes cut by the run's start or end are left out when the run has whole ones: the characterisation
starts steady cycles at a rise through midstroke, which is the compression peak, so the first and
last compression strokes of a run are halves whose sampled peak is its end sample, up to a sample
off the peak. Strokes whose peak speed is below half the run's largest speed in that direction are
left out too: they are the flickers of a noisy velocity around rest, not strokes.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from app.dyno.bands import DIRECTIONS

STROKE_FRACTION = 0.5
"""Least peak speed of a stroke as a fraction of its run's largest speed [-]."""


def _strokes(moving: npt.NDArray[np.bool_]) -> list[tuple[int, int]]:
    """(start, stop) of each run of True in ``moving``."""
    padded = np.concatenate(([False], moving, [False])).astype(np.int8)
    change = np.flatnonzero(np.diff(padded))
    return list(zip(change[0::2].tolist(), change[1::2].tolist(), strict=True))


def run_peak_velocity_points(
    v_m_s: npt.NDArray[np.float64],
    measured_force_n: npt.NDArray[np.float64],
    model_force_n: npt.NDArray[np.float64],
    segment_of_sample: npt.NDArray[np.int64] | None = None,
) -> dict[str, list[dict[str, Any]]]:
    """Per direction, one PVP point per run of the log, in the order of the runs.

    Parameters
    ----------
    v_m_s : ndarray
        Measured velocity at each sample [m/s], positive in compression.
    measured_force_n, model_force_n : ndarray
        Measured and model force at the same samples [N], without the static force.
    segment_of_sample : ndarray of int, optional
        The run (segment index) each sample belongs to; the whole log is one run when None.

    Returns
    -------
    dict
        ``{"compression": [...], "rebound": [...]}``; each point: ``segment``, ``strokes`` [-],
        ``velocity_m_s`` (peak speed, positive) [m/s], ``measured_force_n`` and ``model_force_n``
        (signed, compression positive) [N], ``error_n`` (measured - model) [N] and ``error_pct``
        (of the measured |force|; None when that is 0) [%].

    Examples
    --------
    Two strokes each way at 0.5 m/s peak, model 10 % under the measurement:

    >>> import numpy as np
    >>> v = 0.5 * np.sin(np.linspace(0.0, 4 * np.pi, 81))
    >>> points = run_peak_velocity_points(v, 1000.0 * v, 900.0 * v)
    >>> p = points["compression"][0]
    >>> p["strokes"], round(p["velocity_m_s"], 3), round(p["measured_force_n"], 1), round(p["error_pct"], 1)
    (2, 0.5, 500.0, 10.0)
    >>> round(points["rebound"][0]["model_force_n"], 1)
    -450.0
    """
    v = np.asarray(v_m_s, dtype=float)
    measured = np.asarray(measured_force_n, dtype=float)
    model = np.asarray(model_force_n, dtype=float)
    segments = np.zeros(v.size, dtype=np.int64) if segment_of_sample is None else np.asarray(segment_of_sample)
    out: dict[str, list[dict[str, Any]]] = {}
    for direction, sign in DIRECTIONS:
        points = []
        for segment in dict.fromkeys(segments.tolist()):  # runs in the order they appear
            where = np.flatnonzero(segments == segment)
            speed = sign * v[where]
            strokes = _strokes(speed > 0)
            whole = [(a, b) for a, b in strokes if a > 0 and b < speed.size]
            peaks = [a + int(np.argmax(speed[a:b])) for a, b in (whole or strokes)]
            if not peaks:
                continue
            top = max(float(speed[i]) for i in peaks)
            peaks = [i for i in peaks if speed[i] >= STROKE_FRACTION * top]
            at = where[peaks]
            f_measured = float(np.mean(measured[at]))
            f_model = float(np.mean(model[at]))
            error = f_measured - f_model
            points.append(
                {
                    "segment": int(segment),
                    "strokes": len(peaks),
                    "velocity_m_s": float(np.mean(np.abs(v[at]))),
                    "measured_force_n": f_measured,
                    "model_force_n": f_model,
                    "error_n": error,
                    "error_pct": 100.0 * error / abs(f_measured) if f_measured != 0 else None,
                }
            )
        out[direction] = points
    return out
