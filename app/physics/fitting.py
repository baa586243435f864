"""Plumbing shared by the fits over dotted parameter paths (dyno calibration, valving design):
checking the bounds, the start values, and standard errors from the least-squares Jacobian."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from .arrays import FloatArray
from .errors import DamperInputError
from .paths import leaf_paths

if TYPE_CHECKING:
    from scipy.optimize import OptimizeResult


def numeric_value(data: Mapping[str, Any], path: str, prefix: str) -> float:
    """The number at a dotted path of a damper's JSON form (list items by index); a leaf that is
    no number raises :class:`DamperInputError` naming ``prefix.path``."""
    node: Any = data  # walks dicts and lists, as the path says
    for key in path.split("."):
        node = node[int(key)] if isinstance(node, list) else node[key]
    if not isinstance(node, (int, float)) or isinstance(node, bool):
        raise DamperInputError(f"{prefix}.{path}", node, "must be a numeric parameter to be fitted")
    return float(node)


def bounded_start(
    data: Mapping[str, Any], bounds: Mapping[str, tuple[float, float]], prefix: str
) -> tuple[list[str], FloatArray, FloatArray, FloatArray, FloatArray]:
    """(paths, lower, upper, initial, start): the parameters to fit, checked against the damper's
    paths (errors name ``prefix.path``), and their current values clipped into the bounds."""
    known = set(leaf_paths(data))
    for path, (low, high) in bounds.items():
        if path not in known:
            raise DamperInputError(f"{prefix}.{path}", path, "unknown parameter path")
        if not low < high:
            raise DamperInputError(f"{prefix}.{path}", (low, high), "lower bound must be below upper bound")
    paths = list(bounds)
    lower = np.array([bounds[p][0] for p in paths])
    upper = np.array([bounds[p][1] for p in paths])
    initial = np.array([numeric_value(data, p, prefix) for p in paths])
    return paths, lower, upper, initial, np.clip(initial, lower, upper)


def standard_errors(fit: OptimizeResult) -> list[float | None]:
    """One-sigma errors of a scipy least_squares result: cov = s^2 (J^T J)^-1, s^2 = 2 cost / (m - n)."""
    m, n = fit.fun.size, fit.x.size
    if m <= n:
        return [None] * n
    try:
        cov = 2.0 * fit.cost / (m - n) * np.linalg.inv(fit.jac.T @ fit.jac)
    except np.linalg.LinAlgError:
        return [None] * n
    return [float(math.sqrt(c)) if c >= 0 else None for c in np.diag(cov)]
