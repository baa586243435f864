"""Damper force laws for the quarter car: a linear coefficient, or a characteristic from the damper model.

Sign convention (thesis section 2.3, PHYSICS.md): damper velocity > 0 = compression, force > 0 in
compression, so rebound forces are negative. Both laws give F(0) = 0 and F v >= 0 (they dissipate).

The characteristic follows thesis sections 2.1 and 6.5: a look-up table of force against damper
velocity, interpolated, asymmetric, without hysteresis ("the damper force is assumed to be the same
regardless of the direction of the acceleration"). Here the table is piecewise linear through
(0, 0) and the points of each direction, extrapolated with the slope of its last segment (held
flat instead if that segment falls). Note that a table from a solved peak-velocity diagram carries
the seal friction (38 N / 30 N on the Cane Creek preset): its first segment, from (0, 0) to the
slowest test, is steep, and that slope is the "low-speed coefficient" of the damping ratio.
"""

from __future__ import annotations

import bisect
import itertools
from functools import cached_property
from typing import Annotated, Literal, Protocol

import numpy as np
import numpy.typing as npt
from pydantic import Field, NonNegativeFloat, PositiveFloat, model_validator

from ._strict import Strict


class PeakVelocityPoints(Protocol):
    """What :meth:`CharacteristicDamper.from_peak_velocity_diagram` reads (``app.physics.diagrams.PeakVelocityDiagram``)."""

    # read-only: a frozen dataclass's fields satisfy them
    @property
    def peak_velocity_m_s(self) -> npt.NDArray[np.float64]: ...
    @property
    def compression_force_n(self) -> npt.NDArray[np.float64]: ...
    @property
    def rebound_force_n(self) -> npt.NDArray[np.float64]: ...


class LinearDamper(Strict):
    """F = c v (thesis section 2.1: 660, 1530 and 2630 N s/m)."""

    kind: Literal["linear"] = "linear"
    coefficient_n_s_m: NonNegativeFloat = Field(description="Damping coefficient at the damper, c [N s/m].")

    def force_n(self, velocity_m_s: npt.NDArray[np.float64] | float) -> npt.NDArray[np.float64]:
        """Damper force [N] at damper velocity [m/s] (compression positive)."""
        return self.coefficient_n_s_m * np.asarray(velocity_m_s, dtype=float)

    def force_and_slope(self, velocity_m_s: float) -> tuple[float, float]:
        """Scalar force [N] and slope dF/dv [N s/m] at one damper velocity [m/s] (the integrator's fast path)."""
        return self.coefficient_n_s_m * velocity_m_s, self.coefficient_n_s_m

    def low_speed_coefficients_n_s_m(self) -> tuple[float, float]:
        """Slope at zero velocity in compression and in rebound [N s/m]."""
        return self.coefficient_n_s_m, self.coefficient_n_s_m

    def steepest_slope_n_s_m(self) -> float:
        """Largest dF/dv anywhere [N s/m] (the fastest real root of the car it damps)."""
        return self.coefficient_n_s_m

    def knee_velocities_m_s(self) -> tuple[float | None, float | None]:
        """A linear damper has no knee."""
        return None, None


class CharacteristicDamper(Strict):
    """Asymmetric force-velocity characteristic (sections 2.1, 6.5), piecewise linear through (0, 0).

    ``velocities_m_s`` are damper speeds (> 0, strictly increasing); ``compression_forces_n[i]`` is the
    force at +velocities_m_s[i] (>= 0) and ``rebound_forces_n[i]`` the force at -velocities_m_s[i]
    (<= 0, thesis sign). Beyond the last point each direction continues with the slope of its last
    segment, or flat if that segment falls (a falling extrapolation would reverse the force's sign and
    feed energy into the car).
    """

    kind: Literal["characteristic"] = "characteristic"
    velocities_m_s: list[PositiveFloat] = Field(
        min_length=1, description="Damper speeds of the table, strictly increasing [m/s]."
    )
    compression_forces_n: list[NonNegativeFloat] = Field(
        min_length=1, description="Force at each speed in compression, >= 0 [N]."
    )
    rebound_forces_n: list[Annotated[float, Field(le=0.0)]] = Field(
        min_length=1, description="Force at each speed in rebound, <= 0 (thesis sign) [N]."
    )
    knee_velocity_compression_m_s: PositiveFloat | None = Field(
        None, description="Knee velocity in compression [m/s], for the time-above-knee metric; optional."
    )
    knee_velocity_rebound_m_s: PositiveFloat | None = Field(
        None, description="Knee velocity (speed) in rebound [m/s], for the time-above-knee metric; optional."
    )

    @cached_property
    def _scalar_tables(
        self,
    ) -> tuple[tuple[float, ...], tuple[float, ...], tuple[float, ...], tuple[float, float]]:
        """(v, fc, fr, slopes beyond the table) as Python floats, built on first use (not a field)."""
        v, fc, fr = self._tables()
        return (
            tuple(v.tolist()),
            tuple(fc.tolist()),
            tuple(fr.tolist()),
            (_extrapolation_slope(v, fc), _extrapolation_slope(v, fr)),
        )

    @model_validator(mode="after")
    def _table(self) -> CharacteristicDamper:
        n = len(self.velocities_m_s)
        if len(self.compression_forces_n) != n or len(self.rebound_forces_n) != n:
            raise ValueError("velocities_m_s, compression_forces_n and rebound_forces_n must have the same length")
        if any(b <= a for a, b in itertools.pairwise(self.velocities_m_s)):
            raise ValueError("velocities_m_s must be strictly increasing")
        return self

    @classmethod
    def from_points(
        cls,
        velocities_m_s: npt.ArrayLike,
        compression_forces_n: npt.ArrayLike,
        rebound_forces_n: npt.ArrayLike,
        *,
        knee_velocity_compression_m_s: float | None = None,
        knee_velocity_rebound_m_s: float | None = None,
    ) -> CharacteristicDamper:
        """A characteristic from (speed [m/s], compression force [N], rebound force [N] <= 0) points in any order.

        Speeds must be distinct and > 0; the points are sorted by speed.
        """
        v = np.asarray(velocities_m_s, dtype=float).ravel()
        order = np.argsort(v, kind="stable")
        return cls(
            velocities_m_s=v[order].tolist(),
            compression_forces_n=np.asarray(compression_forces_n, dtype=float).ravel()[order].tolist(),
            rebound_forces_n=np.asarray(rebound_forces_n, dtype=float).ravel()[order].tolist(),
            knee_velocity_compression_m_s=knee_velocity_compression_m_s,
            knee_velocity_rebound_m_s=knee_velocity_rebound_m_s,
        )

    @classmethod
    def from_peak_velocity_diagram(
        cls,
        pvp: PeakVelocityPoints,
        *,
        knee_velocity_compression_m_s: float | None = None,
        knee_velocity_rebound_m_s: float | None = None,
    ) -> CharacteristicDamper:
        """The look-up table of section 6.5 from a solved peak-velocity diagram.

        ``pvp`` is what ``app.physics.diagrams.peak_velocity_diagram`` returns (peak_velocity_m_s,
        compression_force_n, rebound_force_n < 0; forces without the static gas force). Tests of equal
        peak velocity (same A f, different A) are averaged into one point: without hysteresis the
        table holds one force per speed.
        """
        v = np.asarray(pvp.peak_velocity_m_s, dtype=float).ravel()
        fc = np.asarray(pvp.compression_force_n, dtype=float).ravel()
        fr = np.asarray(pvp.rebound_force_n, dtype=float).ravel()
        order = np.argsort(v, kind="stable")
        v, fc, fr = v[order], fc[order], fr[order]
        groups = np.concatenate([[0], np.flatnonzero(np.diff(v) > 1e-9 * np.maximum(v[1:], 1e-300)) + 1])
        counts = np.diff(np.append(groups, v.size))

        def mean(a: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
            averaged: npt.NDArray[np.float64] = np.add.reduceat(a, groups) / counts
            return averaged

        return cls.from_points(
            mean(v),
            mean(fc),
            mean(fr),
            knee_velocity_compression_m_s=knee_velocity_compression_m_s,
            knee_velocity_rebound_m_s=knee_velocity_rebound_m_s,
        )

    # -- evaluation ---------------------------------------------------------------------------------
    def _tables(self) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        v = np.concatenate([[0.0], self.velocities_m_s])
        fc = np.concatenate([[0.0], self.compression_forces_n])
        fr = np.concatenate([[0.0], np.negative(self.rebound_forces_n)])
        return v, fc, fr

    def force_n(self, velocity_m_s: npt.NDArray[np.float64] | float) -> npt.NDArray[np.float64]:
        """Damper force [N] at damper velocity [m/s] (compression positive), vectorised."""
        vel = np.asarray(velocity_m_s, dtype=float)
        v, fc, fr = self._tables()
        speed = np.abs(vel)
        out = []
        for f in (fc, fr):
            beyond = f[-1] + _extrapolation_slope(v, f) * (speed - v[-1])
            out.append(np.where(speed > v[-1], beyond, np.interp(speed, v, f)))
        force: npt.NDArray[np.float64] = np.where(vel >= 0.0, out[0], -out[1])
        return force

    def force_and_slope(self, velocity_m_s: float) -> tuple[float, float]:
        """Scalar force [N] and slope dF/dv [N s/m] at one damper velocity [m/s] (the integrator's fast path).

        At a table point the slope is that of the segment above it.
        """
        v, fc, fr, beyond = self._scalar_tables
        speed = abs(velocity_m_s)
        f = fc if velocity_m_s >= 0.0 else fr
        if speed >= v[-1]:
            slope = beyond[0 if velocity_m_s >= 0.0 else 1]
            force = f[-1] + slope * (speed - v[-1])
        else:
            i = bisect.bisect_right(v, speed) - 1
            slope = (f[i + 1] - f[i]) / (v[i + 1] - v[i])
            force = f[i] + slope * (speed - v[i])
        return (force, slope) if velocity_m_s >= 0.0 else (-force, slope)

    def low_speed_coefficients_n_s_m(self) -> tuple[float, float]:
        """Slope of the first segment (0 to the first point) in compression and in rebound [N s/m]."""
        v0 = self.velocities_m_s[0]
        return self.compression_forces_n[0] / v0, -self.rebound_forces_n[0] / v0

    def steepest_slope_n_s_m(self) -> float:
        """Largest dF/dv of any segment, in either direction, extrapolation included [N s/m]."""
        v, fc, fr = self._tables()
        return float(max(np.max(np.diff(fc) / np.diff(v)), np.max(np.diff(fr) / np.diff(v)), 0.0))

    def knee_velocities_m_s(self) -> tuple[float | None, float | None]:
        """Knee velocity in compression and rebound [m/s], as given (None where not given)."""
        return self.knee_velocity_compression_m_s, self.knee_velocity_rebound_m_s


def _extrapolation_slope(v: npt.NDArray[np.float64], f: npt.NDArray[np.float64]) -> float:
    """Slope of the last table segment, floored at 0 so that the force never turns back through zero [N s/m]."""
    return float(max((f[-1] - f[-2]) / (v[-1] - v[-2]), 0.0))


VehicleDamper = Annotated[LinearDamper | CharacteristicDamper, Field(discriminator="kind")]
"""Either damper law, told apart by ``kind``."""
