"""Plumbing shared by the fits over dotted parameter paths (dyno calibration, valving design):
checking the bounds, the start values, and standard errors from the least-squares Jacobian."""

from __future__ import annotations

import math

import numpy as np

from .errors import DamperInputError
from .paths import leaf_paths


def numeric_value(data: dict, path: str, prefix: str) -> float:
    node: object = data
    for key in path.split("."):
        node = node[int(key)] if isinstance(node, list) else node[key]
    if not isinstance(node, (int, float)) or isinstance(node, bool):
        raise DamperInputError(f"{prefix}.{path}", node, "must be a numeric parameter to be fitted")
    return float(node)


def bounded_start(data: dict, bounds: dict[str, tuple[float, float]], prefix: str):
    """(paths, lower, upper, initial, start): the parameters to fit, checked against the damper's
    paths (errors name ``prefix.path``), and their current values clipped into the bounds."""
    known = set(leaf_paths(data))
    for path, (lower, upper) in bounds.items():
        if path not in known:
            raise DamperInputError(f"{prefix}.{path}", path, "unknown parameter path")
        if not lower < upper:
            raise DamperInputError(f"{prefix}.{path}", (lower, upper), "lower bound must be below upper bound")
    paths = list(bounds)
    lower = np.array([bounds[p][0] for p in paths])
    upper = np.array([bounds[p][1] for p in paths])
    initial = np.array([numeric_value(data, p, prefix) for p in paths])
    return paths, lower, upper, initial, np.clip(initial, lower, upper)


def standard_errors(fit) -> list[float | None]:
    """One-sigma errors of a scipy least_squares result: cov = s^2 (J^T J)^-1, s^2 = 2 cost / (m - n)."""
    m, n = fit.fun.size, fit.x.size
    if m <= n:
        return [None] * n
    try:
        cov = 2.0 * fit.cost / (m - n) * np.linalg.inv(fit.jac.T @ fit.jac)
    except np.linalg.LinAlgError:
        return [None] * n
    return [float(math.sqrt(c)) if c >= 0 else None for c in np.diag(cov)]
