"""Time plots of a quarter-car run (thesis figures 2.4-2.7, 6.40-6.43), with matplotlib's
thread-safe Figure API: sprung displacement, sprung acceleration, damper force, tyre load."""

from __future__ import annotations

import io
from typing import Literal

import numpy as np
import numpy.typing as npt
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.backends.backend_svg import FigureCanvasSVG
from matplotlib.figure import Figure

PLOTS = {
    "displacement": ("z_sprung_m", 1e3, "sprung mass displacement [mm]"),
    "acceleration": ("a_sprung_m_s2", 1.0, "sprung mass acceleration [m/s²]"),
    "damper_force": ("damper_force_n", 1.0, "damper force [N]"),
    "tyre_load": ("tyre_load_variation_n", 1.0, "tyre load variation [N]"),
}


def render_vehicle_figure(series: dict[str, npt.NDArray[np.float64]], name: str, fmt: Literal["png", "svg"]) -> bytes:
    if name not in PLOTS:
        raise ValueError(f"unknown figure {name!r}; allowed: {', '.join(PLOTS)}")
    if fmt not in ("png", "svg"):
        raise ValueError(f"unknown format {fmt!r}; allowed: png, svg")
    column, scale, label = PLOTS[name]
    figure = Figure(figsize=(7, 3.5), dpi=100)
    axes = figure.add_subplot()
    axes.plot(series["t_s"], np.asarray(series[column]) * scale, lw=1.2)
    axes.set_xlabel("time [s]")
    axes.set_ylabel(label)
    axes.grid(alpha=0.3)
    figure.tight_layout()
    buffer = io.BytesIO()
    (FigureCanvasAgg if fmt == "png" else FigureCanvasSVG)(figure).print_figure(buffer, format=fmt)
    return buffer.getvalue()
