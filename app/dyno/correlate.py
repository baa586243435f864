"""Model against measurement on the same time base (thesis section 5.3), with the error in numbers.

The thesis's figures of merit are the within-sample sum of squares and mean square (eqs 5.7, 5.8).
Deviation: eq 5.7 as printed sums the differences F_exp - F_model without squaring them, which would
let errors of both signs cancel; the text calls it "the sum of the square", so the squares are
summed here. Both forces have their static (gas) force removed first, as the thesis does.

Per velocity band the error is read in bands taken from the measured log (:mod:`app.dyno.bands`),
so two dampers correlated on one log are cut alike; the former bands around the model's knee
velocity are kept under ``by_knee_band``. The log's peak-velocity points, one per run and
direction, come from :mod:`app.dyno.run_pvp`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from app.dyno.bands import BandMetrics, log_bands
from app.dyno.run_pvp import run_peak_velocity_points
from app.physics import AdjusterSettings, DamperParameters, Effects, MotionArrays, SolverOptions, simulate
from app.physics.solver import Monitor

BANDS = ("below_knee", "knee", "above_knee")
"""The bands of ``by_knee_band``, around the model's knee velocity."""
KNEE_BAND = (0.8, 1.2)
"""The knee band spans these fractions of the model's knee velocity [-]."""


@dataclass(frozen=True)
class Metrics:
    """Error of the model against the measurement [N unless stated]; n is the sample count [-]."""

    n: int
    ssw_n2: float
    s_w2_n2: float
    rmse_n: float
    mae_n: float
    max_error_n: float
    r2: float | None
    bias_n: float

    def to_dict(self) -> dict[str, Any]:
        return dict(self.__dict__)


def error_metrics(measured_n: npt.NDArray[np.float64], model_n: npt.NDArray[np.float64]) -> Metrics | None:
    """SSW (eq 5.7, squared), s_w^2 (eq 5.8), RMSE, MAE, maximum |error|, R^2 and mean error
    (measured - model) of two force series; None for fewer than two samples.

    Parameters
    ----------
    measured_n : ndarray
        Measured force at each sample [N].
    model_n : ndarray
        Model force at the same samples [N].

    Returns
    -------
    Metrics or None
        The figures of merit [N, N^2 for the sums of squares; R^2 and n without unit]; R^2 is None
        for a measurement without spread; None for fewer than two samples.

    Examples
    --------
    Errors 1, -1, 2, 0 [N]: SSW = 6 N^2, s_w^2 = 6 / 3, RMSE = sqrt(6 / 4), bias 0.5 N.

    >>> import numpy as np
    >>> m = error_metrics(np.array([1.0, 2.0, 3.0, 4.0]), np.array([0.0, 3.0, 1.0, 4.0]))
    >>> m.ssw_n2, m.s_w2_n2, round(m.rmse_n, 4), m.bias_n, round(m.r2, 3)
    (6.0, 2.0, 1.2247, 0.5, -0.2)
    """
    n = int(measured_n.size)
    if n < 2:
        return None
    error = measured_n - model_n
    ssw = float(np.sum(error**2))
    spread = float(np.sum((measured_n - measured_n.mean()) ** 2))
    return Metrics(
        n=n,
        ssw_n2=ssw,
        s_w2_n2=ssw / (n - 1),
        rmse_n=float(np.sqrt(ssw / n)),
        mae_n=float(np.mean(np.abs(error))),
        max_error_n=float(np.max(np.abs(error))),
        r2=1.0 - ssw / spread if spread > 0 else None,
        bias_n=float(np.mean(error)),
    )


def band_masks(
    v_m_s: npt.NDArray[np.float64], knee_compression_m_s: float, knee_rebound_m_s: float
) -> dict[str, npt.NDArray[np.bool_]]:
    """Sample masks per direction and velocity band (below the knee, the knee band, above it).

    Parameters
    ----------
    v_m_s : ndarray
        Damper velocity at each sample [m/s], positive in compression.
    knee_compression_m_s, knee_rebound_m_s : float
        The model's knee velocity in each direction [m/s], both positive.

    Returns
    -------
    dict of str to ndarray of bool
        ``compression`` and ``rebound`` (samples moving that way), and ``{direction}.{band}`` for
        each of :data:`BANDS`; the knee band spans :data:`KNEE_BAND` of the knee velocity.

    Examples
    --------
    >>> import numpy as np
    >>> masks = band_masks(np.array([-0.3, -0.045, -0.01, 0.0, 0.02, 0.04, 0.2]), 0.04, 0.05)
    >>> np.flatnonzero(masks["compression.knee"]).tolist(), np.flatnonzero(masks["rebound"]).tolist()
    ([5], [0, 1, 2])
    """
    masks: dict[str, npt.NDArray[np.bool_]] = {}
    for direction, sign, knee in (("compression", 1.0, knee_compression_m_s), ("rebound", -1.0, knee_rebound_m_s)):
        speed = sign * v_m_s
        lo, hi = KNEE_BAND[0] * knee, KNEE_BAND[1] * knee
        masks[f"{direction}.below_knee"] = (speed > 0) & (speed < lo)
        masks[f"{direction}.knee"] = (speed >= lo) & (speed <= hi)
        masks[f"{direction}.above_knee"] = speed > hi
        masks[direction] = speed > 0
    return masks


@dataclass(frozen=True)
class Correlation:
    """One dyno log against the model: metrics overall; per direction and per velocity band of the
    log (``by_band``, edges in ``band_edges_m_s``) and per band around the model's knee
    (``by_knee_band``); the peak-velocity points of each run; and the series behind the figures
    (thesis figures 6.4, 6.12)."""

    overall: Metrics | None
    by_band: dict[str, BandMetrics | None]
    band_edges_m_s: dict[str, list[float]]
    by_knee_band: dict[str, Metrics | None]
    peak_velocity_points: dict[str, list[dict[str, Any]]]
    t_s: npt.NDArray[np.float64]
    x_m: npt.NDArray[np.float64]
    v_m_s: npt.NDArray[np.float64]
    measured_force_n: npt.NDArray[np.float64]
    model_force_n: npt.NDArray[np.float64]
    knee_velocity_compression_m_s: float
    knee_velocity_rebound_m_s: float
    model_summary: Mapping[str, Any]

    @property
    def error_n(self) -> npt.NDArray[np.float64]:
        """Measured minus model force at each sample [N] (the thesis's "variance")."""
        return self.measured_force_n - self.model_force_n

    def to_dict(self, max_points: int = 4000) -> dict[str, Any]:
        step = max(1, self.t_s.size // max_points)
        return {
            "overall": self.overall.to_dict() if self.overall else None,
            "by_band": {k: (m.to_dict() if m else None) for k, m in self.by_band.items()},
            "band_edges_m_s": self.band_edges_m_s,
            "by_knee_band": {k: (m.to_dict() if m else None) for k, m in self.by_knee_band.items()},
            "peak_velocity_points": self.peak_velocity_points,
            "knee_velocity_compression_m_s": self.knee_velocity_compression_m_s,
            "knee_velocity_rebound_m_s": self.knee_velocity_rebound_m_s,
            "series": {
                "t_s": self.t_s[::step].tolist(),
                "x_m": self.x_m[::step].tolist(),
                "v_m_s": self.v_m_s[::step].tolist(),
                "measured_force_n": self.measured_force_n[::step].tolist(),
                "model_force_n": self.model_force_n[::step].tolist(),
                "error_n": self.error_n[::step].tolist(),
            },
            "model_summary": self.model_summary,
        }


def correlate(
    damper: DamperParameters,
    settings: AdjusterSettings,
    motion: MotionArrays,
    measured_net_force_n: npt.NDArray[np.float64],
    effects: Effects | None = None,
    options: SolverOptions | None = None,
    *,
    monitor: Monitor | None = None,
    segment_of_sample: npt.NDArray[np.int64] | None = None,
) -> Correlation:
    """Simulate the measured motion (same samples, thesis 5.3) and compare force without the
    static force: the model's force_net against ``measured_net_force_n`` (the measured force less
    its measured static force).

    Parameters
    ----------
    damper : DamperParameters
        The damper to simulate.
    settings : AdjusterSettings
        The adjuster settings the log was run at.
    motion : MotionArrays
        The measured motion: t_s [s], x_m [m], v_m_s [m/s], a_m_s2 [m/s^2].
    measured_net_force_n : ndarray
        The measured force less its static force at each sample of ``motion`` [N].
    effects : Effects, optional
        Which physical effects the model includes; all of them by default.
    options : SolverOptions, optional
        Tolerances and iteration limits of the solve.
    monitor : callable, optional
        Handed to the solve (:func:`app.physics.simulate`): called with the fraction of the
        measured samples solved [-]; whatever it raises propagates.
    segment_of_sample : ndarray of int, optional
        The run (segment index) of each sample, for one peak-velocity point per run; the whole
        motion is one run when None.

    Returns
    -------
    Correlation
        Metrics overall [N], per direction and per velocity band of the log [N, %] and per band
        around the model's knee [N]; the peak-velocity points per run and direction [m/s, N, %];
        the knee velocities of the model [m/s], both force series [N] and the model's summary.

    Raises
    ------
    DamperInputError
        Inputs the model cannot take (a motion beyond the damper's travel, a setting beyond an
        adjuster), naming the field.
    ConvergenceError
        A solve step that did not converge, with its step, residual and tolerance.

    Examples
    --------
    The model against itself with 10 N added to the "measurement": every error is 10 N.

    >>> from app.physics import AdjusterSettings, MotionArrays, SineMotion, load_preset, simulate
    >>> damper = load_preset("cane-creek-double-barrel")
    >>> sine = SineMotion(amplitude_m=0.013, frequency_hz=1.6, steps_per_cycle=500).sample()
    >>> motion = MotionArrays(sine.t_s, sine.x_m, sine.v_m_s, sine.a_m_s2, False, 1.0)
    >>> measured_n = simulate(damper, AdjusterSettings(), motion).force_net_n + 10.0
    >>> c = correlate(damper, AdjusterSettings(), motion, measured_n)
    >>> c.overall.n, round(c.overall.rmse_n, 6), round(c.overall.bias_n, 6)
    (500, 10.0, 10.0)
    >>> round(c.knee_velocity_compression_m_s, 4)
    0.0421
    """
    if segment_of_sample is not None and np.shape(segment_of_sample) != np.shape(motion.v_m_s):
        raise ValueError(
            f"segment_of_sample has {np.size(segment_of_sample)} entries; the motion has {motion.v_m_s.size} samples"
        )
    result = simulate(damper, settings, motion, effects or Effects(), options, monitor=monitor)
    model = result.force_net_n
    knee_c = float(result.summary["knee_velocity_compression_m_s"])
    knee_r = float(result.summary["knee_velocity_rebound_m_s"])
    masks = band_masks(motion.v_m_s, knee_c, knee_r)
    bands = log_bands(motion.v_m_s, measured_net_force_n, model)
    return Correlation(
        overall=error_metrics(measured_net_force_n, model),
        by_band=bands.by_band,
        band_edges_m_s=bands.edges_m_s,
        by_knee_band={name: error_metrics(measured_net_force_n[m], model[m]) for name, m in masks.items()},
        peak_velocity_points=run_peak_velocity_points(motion.v_m_s, measured_net_force_n, model, segment_of_sample),
        t_s=motion.t_s,
        x_m=motion.x_m,
        v_m_s=motion.v_m_s,
        measured_force_n=measured_net_force_n,
        model_force_n=model,
        knee_velocity_compression_m_s=knee_c,
        knee_velocity_rebound_m_s=knee_r,
        model_summary=result.summary,
    )


def plateau_means(correlation: Correlation, plateaus: list[tuple[int, int, int]]) -> list[dict[str, Any]]:
    """Measured and model mean net force per plateau of a constant-velocity run [N].

    Parameters
    ----------
    correlation : Correlation
        The correlation of the run's samples.
    plateaus : list of (int, int, int)
        (plateau index, first sample, end sample exclusive) into the correlation's series.

    Returns
    -------
    list of dict
        Per plateau: ``plateau``, mean ``velocity_m_s`` [m/s], ``measured_force_n`` and
        ``model_force_n`` [N] (static force removed), their difference ``error_n`` [N] and
        ``error_fraction`` of the measured force [-] (None at zero measured force).

    Examples
    --------
    >>> import numpy as np
    >>> c = Correlation(None, {}, {}, {}, {}, np.arange(4.0), np.zeros(4), np.full(4, 0.1),
    ...                 np.array([10.0, 10, 20, 20]), np.array([9.0, 9, 21, 21]), 0.04, 0.05, {})
    >>> [(m["plateau"], m["measured_force_n"], m["error_n"]) for m in plateau_means(c, [(0, 0, 2), (1, 2, 4)])]
    [(0, 10.0, 1.0), (1, 20.0, -1.0)]
    """
    out: list[dict[str, Any]] = []
    for index, first, end in plateaus:
        measured = float(np.mean(correlation.measured_force_n[first:end]))
        model = float(np.mean(correlation.model_force_n[first:end]))
        out.append(
            {
                "plateau": index,
                "velocity_m_s": float(np.mean(correlation.v_m_s[first:end])),
                "measured_force_n": measured,
                "model_force_n": model,
                "error_n": measured - model,
                "error_fraction": (measured - model) / abs(measured) if measured != 0 else None,
            }
        )
    return out
