"""ISO 8608 road roughness: class PSD levels and a sum-of-sinusoids profile.

ISO 8608 gives the one-sided displacement PSD of a road as

    G_d(n) = G_d(n0) (n / n0)^(-w),   n0 = 0.1 cycles/m, waviness w = 2,

with G_d(n0) per class A..H; this module uses the geometric mean of each class band (A: 16e-6 m^3,
each class 4x the previous). The profile is the sum of sinusoids (Shinozuka's spectral
representation) over a band n_min..n_max split into N equal bins of width dn:

    z(x) = sum_i sqrt(2 G_d(n_i) dn) [cos(2 pi n_i x + phi_i) - cos(phi_i)],   n_i = bin centres,

phi_i uniform on [0, 2 pi) from a seeded numpy Generator. The constant ``- cos(phi_i)`` puts the
road at z = 0 where the run starts (x = 0); it changes nothing but the mean. The variance of the
profile is the integral of G_d over the band, and its periodogram has G_d's level bin by bin; the
profile repeats after 1 / dn metres.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal, overload

import numpy as np
import numpy.typing as npt

RoadClass = Literal["A", "B", "C", "D", "E", "F", "G", "H"]

REFERENCE_SPATIAL_FREQUENCY_CYCLES_M = 0.1
"""n0 of ISO 8608 [cycles/m]."""

CLASS_PSD_AT_N0_M3: dict[str, float] = {c: 16e-6 * 4.0**i for i, c in enumerate("ABCDEFGH")}
"""Geometric mean of G_d(n0) of each ISO 8608 class [m^3] (A 16e-6 ... H 262,144e-6)."""


def road_psd_m3(
    road_class: str, spatial_frequency_cycles_m: npt.NDArray[np.float64] | float, waviness: float = 2.0
) -> npt.NDArray[np.float64]:
    """One-sided displacement PSD G_d(n) of an ISO 8608 class [m^3] at spatial frequency n [cycles/m]."""
    n = np.asarray(spatial_frequency_cycles_m, dtype=float)
    return CLASS_PSD_AT_N0_M3[road_class] * (n / REFERENCE_SPATIAL_FREQUENCY_CYCLES_M) ** (-waviness)


@dataclass(frozen=True, eq=False)
class SinusoidProfile:
    """A road profile as a sum of sinusoids in distance x [m].

    Attributes
    ----------
    spatial_frequency_cycles_m : ndarray
        n_i [cycles/m].
    amplitude_m : ndarray
        sqrt(2 G_d(n_i) dn) [m].
    phase_rad : ndarray
        phi_i [rad].
    """

    spatial_frequency_cycles_m: npt.NDArray[np.float64]
    amplitude_m: npt.NDArray[np.float64]
    phase_rad: npt.NDArray[np.float64]

    _wavenumber_rad_m: npt.NDArray[np.float64] = field(init=False, repr=False, compare=False)
    _slope_amplitude: npt.NDArray[np.float64] = field(init=False, repr=False, compare=False)
    _offset_m: float = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        k = 2.0 * np.pi * np.asarray(self.spatial_frequency_cycles_m, dtype=float)
        object.__setattr__(self, "_wavenumber_rad_m", k)
        object.__setattr__(self, "_slope_amplitude", self.amplitude_m * k)
        object.__setattr__(self, "_offset_m", float(np.sum(self.amplitude_m * np.cos(self.phase_rad))))

    @property
    def variance_m2(self) -> float:
        """Variance of the profile, sum a_i^2 / 2 [m^2]."""
        return float(np.sum(self.amplitude_m**2) / 2.0)

    @overload
    def height_m(self, distance_m: float, chunk: int = 4096) -> float: ...
    @overload
    def height_m(self, distance_m: npt.NDArray[np.float64], chunk: int = 4096) -> npt.NDArray[np.float64]: ...
    def height_m(
        self, distance_m: npt.NDArray[np.float64] | float, chunk: int = 4096
    ) -> npt.NDArray[np.float64] | float:
        """Road height z(x) [m] at distance x [m] (vectorised, in chunks to bound memory)."""
        return self.height_and_slope(distance_m, chunk)[0]

    @overload
    def height_and_slope(self, distance_m: float, chunk: int = 4096) -> tuple[float, float]: ...
    @overload
    def height_and_slope(
        self, distance_m: npt.NDArray[np.float64], chunk: int = 4096
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    @overload
    def height_and_slope(
        self, distance_m: npt.NDArray[np.float64] | float, chunk: int = 4096
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]] | tuple[float, float]: ...
    def height_and_slope(
        self, distance_m: npt.NDArray[np.float64] | float, chunk: int = 4096
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]] | tuple[float, float]:
        """Road height z(x) [m] and slope dz/dx [-] at distance x [m] (a float gives floats)."""
        k, phase = self._wavenumber_rad_m, self.phase_rad
        if isinstance(distance_m, float | int):  # the integrator's path: one point, no chunking
            arg = k * distance_m + phase
            return float(np.cos(arg) @ self.amplitude_m) - self._offset_m, -float(np.sin(arg) @ self._slope_amplitude)
        x = np.asarray(distance_m, dtype=float)
        flat = x.ravel()
        z = np.empty_like(flat)
        dz = np.empty_like(flat)
        for start in range(0, flat.size, chunk):
            arg = np.outer(flat[start : start + chunk], k) + phase
            z[start : start + chunk] = np.cos(arg) @ self.amplitude_m - self._offset_m
            dz[start : start + chunk] = -np.sin(arg) @ self._slope_amplitude
        return z.reshape(x.shape), dz.reshape(x.shape)


def sinusoid_profile(
    road_class: str,
    *,
    seed: int,
    min_spatial_frequency_cycles_m: float,
    max_spatial_frequency_cycles_m: float,
    components: int,
    waviness: float = 2.0,
) -> SinusoidProfile:
    """The sum-of-sinusoids profile of an ISO 8608 class over [n_min, n_max] with ``components`` equal bins."""
    dn = (max_spatial_frequency_cycles_m - min_spatial_frequency_cycles_m) / components
    n = min_spatial_frequency_cycles_m + (np.arange(components, dtype=np.float64) + 0.5) * dn
    amplitude = np.sqrt(2.0 * road_psd_m3(road_class, n, waviness) * dn)
    phase = np.random.default_rng(seed).uniform(0.0, 2.0 * np.pi, components)
    return SinusoidProfile(spatial_frequency_cycles_m=n, amplitude_m=amplitude, phase_rad=phase)
