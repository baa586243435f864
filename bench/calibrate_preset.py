"""Calibrate the estimated values of the Cane Creek preset against the chapter 6 figures.

Run by hand: `python bench/calibrate_preset.py [--fit]`. Without --fit it prints the thesis figure
beside this model's value for the preset as committed; with --fit it runs a least-squares fit of
the estimated parameters (log-scaled) and prints the fitted values to copy into presets.py.
The fit weighs each figure by its relative error; upper-bound figures (kind at_most) only count
when exceeded.
"""

from __future__ import annotations

import argparse
import copy
import math
import sys
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from app.physics.chapter6 import THESIS_FIGURES, model_figures, orifice_study
from app.physics.presets import preset_data

# (dotted path(s) sharing one value, lower bound, upper bound)
FITTED = {
    "fluid.dynamic_viscosity_pa_s": (("fluid.dynamic_viscosity_pa_s",), 0.005, 0.5),
    "pressure_area_m2": (("valves.compression.pressure_area_m2", "valves.rebound.pressure_area_m2"), 3e-5, 6e-4),
    "valve_discharge_coefficient": (
        ("valves.compression.valve_discharge_coefficient", "valves.rebound.valve_discharge_coefficient"),
        0.3,
        1.0,
    ),
    "piston_length_m": (("piston_length_m",), 1e-4, 2e-2),
    "closed_lift_m": (
        ("valves.compression.low_speed_adjuster.closed_lift_m", "valves.rebound.low_speed_adjuster.closed_lift_m"),
        2e-5,
        2e-3,
    ),
    "gas.volume_m3": (("gas.volume_m3",), 3e-6, 5e-5),
    "passage.length_m": (("passage.length_m",), 0.03, 0.2),
    "orifice_area_m2": (("valves.compression.orifice_area_m2", "valves.rebound.orifice_area_m2"), 3.1e-6, 2e-5),
}
SKIP = {"static_force_n", "gas_swing_10bar_bar", "leak_010_compression_open_fraction"}


def _get(data, path):
    for key in path.split("."):
        data = data[key]
    return data


def _set(data, path, value):
    *parents, leaf = path.split(".")
    for key in parents:
        data = data[key]
    data[leaf] = value


def _apply(base: dict, log_values: np.ndarray) -> dict:
    data = copy.deepcopy(base)
    for (paths, _, _), lv in zip(FITTED.values(), log_values, strict=True):
        for path in paths:
            _set(data, path, float(math.exp(lv)))
    return data


def _residuals(log_values, base):
    figures = model_figures(_apply(base, log_values))
    res = []
    for fig in THESIS_FIGURES:
        if fig.name in SKIP:
            continue
        got = figures[fig.name]
        err = (got - fig.thesis) / abs(fig.thesis)
        if fig.kind == "at_most":
            err = max(err, 0.0) * 0.3
        res.append(err)
    return np.asarray(res)


def report(data: dict) -> None:
    figures = model_figures(data)
    print(f"{'figure':45s} {'section':32s} {'thesis':>10s} {'model':>10s}  unit")
    for fig in THESIS_FIGURES:
        bound = "<=" if fig.kind == "at_most" else "  "
        print(f"{fig.name:45s} {fig.section:32s} {bound}{fig.thesis:8.4g} {figures[fig.name]:10.4g}  {fig.unit}")
    print("\norifice study (6.4.2), compression at maximum velocity:")
    for row in orifice_study(data):
        print(
            f"  d = {row['orifice_diameter_m'] * 1e3:.1f} mm: F = {row['force_at_max_velocity_n']:7.1f} N, "
            f"knee = {row['knee_velocity_compression_m_s']:.4f} m/s, lift = {row['max_lift_compression_m'] * 1e3:.3f} mm"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--fit", action="store_true", help="fit the estimated parameters")
    args = parser.parse_args()
    base = preset_data("cane-creek-double-barrel")
    if args.fit:
        x0 = np.log([_get(base, paths[0]) for paths, _, _ in FITTED.values()])
        lo = np.log([b[1] for b in FITTED.values()])
        hi = np.log([b[2] for b in FITTED.values()])
        fit = least_squares(_residuals, np.clip(x0, lo, hi), bounds=(lo, hi), args=(base,), diff_step=1e-3)
        print(f"fit: cost {fit.cost:.4g}, {fit.nfev} evaluations, {fit.message}")
        for name, lv in zip(FITTED, fit.x, strict=True):
            print(f"  {name} = {math.exp(lv):.6g}")
        base = _apply(base, fit.x)
    report(base)


if __name__ == "__main__":
    main()
