"""Figures of one correlation (measured against model), as PNG or SVG bytes.

Input is the dict of :meth:`app.dyno.correlate.Correlation.to_dict` (as stored with the job), so a
figure can be drawn again from the database without solving. Sign convention as in the thesis:
velocity and force are positive in compression, negative in rebound.

Figures (``FIGURES``):

- ``cvp``: continuous-velocity diagram, force [N] against velocity [m/s] (thesis section 2.3),
  measured and model, with the model's knee velocities marked;
- ``pvp``: peak-velocity diagram built from the continuous record (:func:`peak_velocity_points`);
- ``variance``: error, measured - model [N], against velocity [m/s] (thesis figures 6.4, 6.12);
- ``work``: force [N] against displacement [m] (work diagram), measured and model.

Only matplotlib's object API is used (``Figure`` with an explicit Agg or SVG canvas), never pyplot,
so nothing global is touched and figures can be drawn from several threads of a web server at once.
"""

from __future__ import annotations

import io
import math
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import numpy.typing as npt
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.backends.backend_svg import FigureCanvasSVG
from matplotlib.figure import Figure

FIGURES = ("cvp", "pvp", "variance", "work")
FORMATS = ("png", "svg")
TITLES = {
    "cvp": "Force against velocity (CVP)",
    "pvp": "Peak-velocity diagram (PVP)",
    "variance": "Error against velocity (variance)",
    "work": "Force against displacement (work diagram)",
}
"""Short titles of the figures, also used as alt text by the report."""

PVP_BINS = 12
"""Speed bins per direction of the peak-velocity diagram [-]."""

FIGSIZE_IN = (8.0, 5.0)
DPI = 110
MEASURED_COLOUR = "#1f77b4"
MODEL_COLOUR = "#d62728"
KNEE_COLOUR = "#555555"


@dataclass(frozen=True)
class PeakVelocityPoints:
    """One direction of a peak-velocity diagram: bin-centre speed [m/s] and the largest |force| of
    the bin [N], signed by the direction (compression positive, rebound negative)."""

    speed_m_s: npt.NDArray[np.float64]
    measured_force_n: npt.NDArray[np.float64]
    model_force_n: npt.NDArray[np.float64]


def peak_velocity_points(
    v_m_s: npt.NDArray[np.float64],
    measured_force_n: npt.NDArray[np.float64],
    model_force_n: npt.NDArray[np.float64],
    bins: int = PVP_BINS,
) -> dict[str, PeakVelocityPoints]:
    """A peak-velocity diagram from a continuous record.

    The samples of each direction (compression: v > 0, rebound: v < 0) are binned by speed |v| into
    ``bins`` equal bins from 0 up to the largest speed of either direction; in each non-empty bin
    the largest |force| is kept, measured and model separately, and given the direction's sign.
    Returns ``{"compression": ..., "rebound": ...}``.
    """
    v = np.asarray(v_m_s, dtype=float)
    measured = np.asarray(measured_force_n, dtype=float)
    model = np.asarray(model_force_n, dtype=float)
    top = float(np.max(np.abs(v))) if v.size else 0.0
    edges = np.linspace(0.0, top if top > 0 else 1.0, bins + 1)
    centres = 0.5 * (edges[:-1] + edges[1:])
    out = {}
    for direction, sign in (("compression", 1.0), ("rebound", -1.0)):
        mask = sign * v > 0
        speed = np.abs(v[mask])
        index = np.clip(np.searchsorted(edges, speed, side="right") - 1, 0, bins - 1)
        keep, peak_measured, peak_model = [], [], []
        for b in range(bins):
            in_bin = index == b
            if np.any(in_bin):
                keep.append(b)
                peak_measured.append(sign * float(np.max(np.abs(measured[mask][in_bin]))))
                peak_model.append(sign * float(np.max(np.abs(model[mask][in_bin]))))
        out[direction] = PeakVelocityPoints(centres[keep], np.array(peak_measured), np.array(peak_model))
    return out


def _series(correlation: dict[str, Any]) -> dict[str, npt.NDArray[np.float64]]:
    try:
        series = correlation["series"]
        return {
            key: np.asarray(series[key], dtype=float)
            for key in ("x_m", "v_m_s", "measured_force_n", "model_force_n", "error_n")
        }
    except (KeyError, TypeError) as exc:
        raise ValueError(f"correlation has no complete 'series' (missing {exc})") from None


def _knee(correlation: dict[str, Any], key: str) -> float | None:
    value = correlation.get(key)
    if isinstance(value, (int, float)) and math.isfinite(value) and value > 0:
        return float(value)
    return None


def _axes_style(ax: Axes, xlabel: str, ylabel: str, title: str) -> None:
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, color="#dddddd", linewidth=0.6)
    ax.axhline(0.0, color="#999999", linewidth=0.6, zorder=0)
    ax.axvline(0.0, color="#999999", linewidth=0.6, zorder=0)


def _draw_cvp(ax: Axes, s: dict[str, npt.NDArray[np.float64]], correlation: dict[str, Any]) -> None:
    ax.plot(s["v_m_s"], s["measured_force_n"], ".", markersize=2.5, color=MEASURED_COLOUR, alpha=0.6, label="measured")
    ax.plot(s["v_m_s"], s["model_force_n"], "-", linewidth=1.2, color=MODEL_COLOUR, label="model")
    knee_c = _knee(correlation, "knee_velocity_compression_m_s")
    knee_r = _knee(correlation, "knee_velocity_rebound_m_s")
    if knee_c is not None:
        ax.axvline(
            knee_c, color=KNEE_COLOUR, linestyle="--", linewidth=1.0, label=f"knee, compression {knee_c:.3f} m/s"
        )
    if knee_r is not None:
        ax.axvline(-knee_r, color=KNEE_COLOUR, linestyle=":", linewidth=1.2, label=f"knee, rebound {-knee_r:.3f} m/s")
    _axes_style(ax, "Velocity [m/s] (compression +)", "Force [N] (compression +)", TITLES["cvp"])


def _draw_pvp(ax: Axes, s: dict[str, npt.NDArray[np.float64]], correlation: dict[str, Any]) -> None:
    points = peak_velocity_points(s["v_m_s"], s["measured_force_n"], s["model_force_n"])
    for direction, marker in (("compression", "o"), ("rebound", "s")):
        p = points[direction]
        ax.plot(
            p.speed_m_s,
            p.measured_force_n,
            marker,
            linestyle="none",
            color=MEASURED_COLOUR,
            markersize=5,
            label=f"measured, {direction}",
        )
        ax.plot(
            p.speed_m_s,
            p.model_force_n,
            "-",
            marker=marker,
            color=MODEL_COLOUR,
            markersize=3.5,
            markerfacecolor="none",
            linewidth=1.2,
            label=f"model, {direction}",
        )
    _axes_style(
        ax, f"Speed |v| [m/s] (bin centre, {PVP_BINS} bins)", "Peak force [N] (compression +, rebound -)", TITLES["pvp"]
    )


def _draw_variance(ax: Axes, s: dict[str, npt.NDArray[np.float64]], correlation: dict[str, Any]) -> None:
    ax.plot(
        s["v_m_s"], s["error_n"], ".", markersize=2.5, color=MEASURED_COLOUR, alpha=0.7, label="error, measured - model"
    )
    overall = correlation.get("overall") or {}
    bias = overall.get("bias_n")
    if isinstance(bias, (int, float)) and math.isfinite(bias):
        ax.axhline(bias, color=MODEL_COLOUR, linestyle="--", linewidth=1.0, label=f"bias (mean error) {bias:.2f} N")
    _axes_style(ax, "Velocity [m/s] (compression +)", "Error, measured - model [N]", TITLES["variance"])


def _draw_work(ax: Axes, s: dict[str, npt.NDArray[np.float64]], correlation: dict[str, Any]) -> None:
    ax.plot(s["x_m"], s["measured_force_n"], ".", markersize=2.5, color=MEASURED_COLOUR, alpha=0.6, label="measured")
    ax.plot(s["x_m"], s["model_force_n"], "-", linewidth=1.2, color=MODEL_COLOUR, label="model")
    _axes_style(ax, "Displacement [m]", "Force [N] (compression +)", TITLES["work"])


_DRAW = {"cvp": _draw_cvp, "pvp": _draw_pvp, "variance": _draw_variance, "work": _draw_work}


def render_figure(correlation: dict[str, Any], name: str, fmt: Literal["png", "svg"]) -> bytes:
    """One figure of ``correlation`` (the dict of ``Correlation.to_dict()``) as PNG or SVG bytes.

    ``name`` is one of ``FIGURES``, ``fmt`` one of ``FORMATS``; anything else raises ``ValueError``
    naming the allowed values, as does a correlation without its series.
    """
    if name not in _DRAW:
        raise ValueError(f"unknown figure {name!r}; allowed: {', '.join(FIGURES)}")
    if fmt not in FORMATS:
        raise ValueError(f"unknown figure format {fmt!r}; allowed: {', '.join(FORMATS)}")
    series = _series(correlation)
    figure = Figure(figsize=FIGSIZE_IN, dpi=DPI, layout="constrained")
    canvas = FigureCanvasAgg(figure) if fmt == "png" else FigureCanvasSVG(figure)
    ax = figure.add_subplot()
    _DRAW[name](ax, series, correlation)
    ax.legend(loc="best", fontsize="small", framealpha=0.9)
    buffer = io.BytesIO()
    # No creation date in the metadata, so the same correlation gives the same bytes.
    metadata = {"Software": None} if fmt == "png" else {"Date": None, "Creator": None}
    if isinstance(canvas, FigureCanvasAgg):  # fmt == "png"
        canvas.print_png(buffer, metadata=metadata)  # type: ignore[no-untyped-call]  # matplotlib's backends carry no annotations
    else:
        canvas.print_svg(buffer, metadata=metadata)  # type: ignore[no-untyped-call]  # as print_png
    return buffer.getvalue()


# --- a test series' PVP (app.dyno.series): one point per run and direction -----------------------

SERIES_FIGURES = ("series_pvp",)
SERIES_TITLES = {"series_pvp": "Peak-velocity diagram of the series (one point per run)"}


def _series_points(correlation: dict[str, Any], direction: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(speed [m/s], measured, model force [N]) of one direction, by speed; ValueError when the
    correlation is not a points correlation (``kind: points``)."""
    if correlation.get("kind") != "points":
        raise ValueError("not a correlation of measured points (kind 'points')")
    rows = sorted((correlation.get("points") or {}).get(direction) or [], key=lambda p: p["velocity_m_s"])
    return (
        np.array([p["velocity_m_s"] for p in rows], dtype=float),
        np.array([p["measured_force_n"] for p in rows], dtype=float),
        np.array([p["model_force_n"] for p in rows], dtype=float),
    )


def render_series_figure(correlation: dict[str, Any], name: str, fmt: Literal["png", "svg"]) -> bytes:
    """The PVP of a points correlation (:meth:`app.dyno.pvp_points.PointsCorrelation.to_dict`):
    measured points and the model's line through its points at the same speeds, per direction,
    forces net of the static force, rebound drawn negative (thesis section 2.3).

    ``name`` is one of ``SERIES_FIGURES``, ``fmt`` one of ``FORMATS``; ValueError otherwise.
    """
    if name not in SERIES_FIGURES:
        raise ValueError(f"unknown figure {name!r}; allowed: {', '.join(SERIES_FIGURES)}")
    if fmt not in FORMATS:
        raise ValueError(f"unknown figure format {fmt!r}; allowed: {', '.join(FORMATS)}")
    figure = Figure(figsize=FIGSIZE_IN, dpi=DPI, layout="constrained")
    canvas = FigureCanvasAgg(figure) if fmt == "png" else FigureCanvasSVG(figure)
    ax = figure.add_subplot()
    for direction, marker in (("compression", "o"), ("rebound", "s")):
        speed, measured, model = _series_points(correlation, direction)
        ax.plot(
            speed,
            measured,
            marker,
            linestyle="none",
            color=MEASURED_COLOUR,
            markersize=6,
            label=f"measured, {direction}",
        )
        ax.plot(
            speed,
            model,
            "-",
            marker=marker,
            color=MODEL_COLOUR,
            markersize=3.5,
            markerfacecolor="none",
            linewidth=1.2,
            label=f"model, {direction}",
        )
    _axes_style(
        ax, "Peak speed |v| [m/s]", "Force at peak velocity, net [N] (compression +, rebound -)", SERIES_TITLES[name]
    )
    ax.legend(loc="best", fontsize="small", framealpha=0.9)
    buffer = io.BytesIO()
    metadata = {"Software": None} if fmt == "png" else {"Date": None, "Creator": None}
    if isinstance(canvas, FigureCanvasAgg):
        canvas.print_png(buffer, metadata=metadata)  # type: ignore[no-untyped-call]  # as render_figure
    else:
        canvas.print_svg(buffer, metadata=metadata)  # type: ignore[no-untyped-call]  # as render_figure
    return buffer.getvalue()
