"""Constant-velocity runs: plateaus of rod speed in a dyno log (issue 12, item 4).

A materials test machine pushes the rod at a fixed rate: a ramp of position at constant speed, a
stop or a ramp back, often several rates in one log (1, 5, 10, 50, 100 mm/s each way). Each
plateau of constant speed is one force-velocity point; nothing in such a log is a cycle.

``find_plateaus(t_s, x_m, force_n, dt_s, settings)`` finds them:

1. Resolution. The position's quantisation step and white-noise sigma (as for cycles,
   :mod:`app.dyno.cycles`) give its resolution sigma r = sqrt(sigma^2 + step^2 / 12) [m]
   (a quantised reading of a noisy position carries both).
2. Strokes. A coarse Savitzky-Golay velocity (window ``stroke_window_s``) against a floor of four
   times what r passes into it cuts the log into strokes: maximal runs of samples moving one way.
   Samples under the floor are rests, and so are runs shorter than a plateau (the filter ringing
   at a stop). The moving samples are counted less half a window for each end of a stroke at a
   rest, by which the coarse filter spreads the stroke into it.
3. Velocity per stroke. Each stroke gets its own Savitzky-Golay window (order ``polyorder``): the
   shortest whose noise gain puts r at most a quarter of the speed tolerance of the stroke's mean
   speed (its travel over its duration), at most a fifth of the stroke's duration. A 1 mm/s run
   needs a long window, a 100 mm/s run a short one; one window for the log would fit neither.
4. Plateaus. Within a stroke, the longest run of samples whose velocity is within the tolerance of
   the stroke's median velocity (``speed_tolerance`` of it, or four noise sigmas of the velocity,
   whichever is larger) is a candidate; the parts left on either side are searched the same way,
   so a stroke that changes rate without stopping gives one plateau per rate (a gap shorter than
   half the shortest plateau does not split one, unless a sample in it is three bands off). Half
   a window is trimmed off each end, where the filter still sees the acceleration. A candidate is
   a plateau when what is left lasts ``min_duration_s``, covers ``min_stroke_m`` and ten
   resolutions, and a quadratic fitted to its velocity spans at most ``speed_tolerance`` of its
   speed: no trend or curve is left in it, which a stretch of a sine or of a speed ramp, cut
   from the band, always has.
5. Per plateau: mean speed [m/s] (slope of a straight line through x(t), which a quantised reading
   does not bias) and the spread of the filtered velocity, mean force and spread [N], mean
   position and stroke covered [m], and the line F = F_mid + k (x - x_mean) [N, N/m]: k is the gas
   spring (the force rises as the rod goes in), and the point's force is the line at midstroke.

Classification (used by :func:`app.dyno.characterise.characterise`): a log is constant-velocity
when its plateaus, before trimming, cover at least ``min_coverage`` of its moving samples. A sine
or crank motion is within a few percent of one speed for a tenth of each half cycle at most (about
a fifth of the time in all) and the curve test takes even those out, random excitation is less;
a materials test machine's log spends all but its accelerations on plateaus. On the test logs
(tests/dyno/cycle_samples.py, ramp_samples.py) periodic and random logs cover at most 0.07, ramp
logs at least 0.79 (1 kHz, 10 mm strokes, up to 100 mm/s: half of such a stroke accelerates),
0.94 to 0.98 with 20 mm strokes. A triangle wave (a constant-velocity dyno test that
repeats) is constant-velocity by this rule too, which is what it is.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import numpy.typing as npt
from scipy.signal import oaconvolve, savgol_coeffs, savgol_filter

from app.physics.tables import json_ready

from . import signals
from .cycles import quantisation_step

RunDirection = Literal["compression", "rebound"]


@dataclass(frozen=True)
class PlateauSettings:
    """Tolerances of :func:`find_plateaus` (module docstring)."""

    polyorder: int = 3  # Savitzky-Golay order [-]
    stroke_window_s: float = 0.1  # coarse velocity window that cuts strokes [s]
    speed_tolerance: float = 0.03  # relative deviation of a plateau's velocity from its median [-]
    min_duration_s: float = 0.02  # shortest plateau after trimming [s]
    min_stroke_m: float = 5e-4  # least travel of a plateau after trimming [m]
    min_coverage: float = 0.5  # least fraction of moving samples on plateaus of a constant-velocity log [-]


@dataclass(frozen=True)
class RunSeries:
    """Every sample of one plateau: time [s], position [m], velocity [m/s], acceleration [m/s^2]
    (the stroke's Savitzky-Golay derivatives) and force as measured [N]."""

    t_s: npt.NDArray[np.float64]
    x_m: npt.NDArray[np.float64]
    v_m_s: npt.NDArray[np.float64]
    a_m_s2: npt.NDArray[np.float64]
    force_n: npt.NDArray[np.float64]


@dataclass(frozen=True)
class Plateau:
    """One run at constant speed: one force-velocity point. Indices are grid indices (the caller
    maps them to the log as given), ``end_index`` exclusive. ``velocity_m_s`` is signed (positive
    in compression), ``speed_m_s`` its magnitude; ``force_at_midstroke_n`` is the force line at the
    log's midstroke along ``gas_slope_n_m``, the slope of the force over the position within it."""

    index: int
    direction: RunDirection
    start_index: int
    end_index: int
    start_s: float
    end_s: float
    speed_m_s: float
    speed_std_m_s: float
    velocity_m_s: float
    force_n: float
    force_std_n: float
    position_m: float
    stroke_m: float
    gas_slope_n_m: float
    force_at_midstroke_n: float
    savgol_window_samples: int
    series: RunSeries


@dataclass(frozen=True)
class PlateauSearch:
    """What :func:`find_plateaus` found and the figures its rule used: position step and
    resolution sigma [m], the stroke-cutting velocity floor [m/s], moving samples [-] and the
    fraction of them on plateaus before trimming [-]."""

    plateaus: tuple[Plateau, ...]
    position_step_m: float
    resolution_m: float
    velocity_floor_m_s: float
    moving_samples: int
    coverage: float
    midstroke_m: float

    def is_constant_velocity(self, settings: PlateauSettings) -> bool:
        return bool(self.plateaus) and self.coverage >= settings.min_coverage


@functools.lru_cache(maxsize=256)
def _taps(window: int, polyorder: int, deriv: int, dt_s: float) -> npt.NDArray[np.float64]:
    """Savitzky-Golay convolution taps (read only: shared by every stroke with this window)."""
    taps = np.asarray(savgol_coeffs(window, polyorder, deriv=deriv, delta=dt_s, use="conv"), dtype=float)
    taps.flags.writeable = False
    return taps


def _gain(window: int, polyorder: int, dt_s: float) -> float:
    """How much white position noise of unit sigma the derivative filter passes [1/s]."""
    return float(np.linalg.norm(_taps(window, polyorder, 1, dt_s)))


def _runs(mask: npt.NDArray[np.bool_]) -> list[tuple[int, int]]:
    """Half-open ranges of consecutive True samples."""
    edges = np.flatnonzero(np.diff(np.concatenate(([0], mask.astype(np.int8), [0]))))
    return [(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2], strict=True)]


def _close_gaps(mask: npt.NDArray[np.bool_], shortest: int) -> npt.NDArray[np.bool_]:
    """``mask`` with every run of False shorter than ``shortest`` between two True runs set True."""
    out = mask.copy()
    for a, b in _runs(~mask):
        if a > 0 and b < mask.size and b - a < shortest:
            out[a:b] = True
    return out


def _stroke_window(
    speed_m_s: float, duration_samples: int, resolution_m: float, dt_s: float, p: int, tol: float
) -> int:
    widest = signals.odd_window(max(duration_samples // 5, 1), p)
    target = 0.25 * tol * speed_m_s
    window = signals.odd_window(p + 2, p)
    while window < widest and resolution_m * _gain(window, p, dt_s) > target:
        window = signals.odd_window(max(window + 2, round(1.25 * window)), p)
    return min(window, widest)


def _candidates(
    v: npt.NDArray[np.float64], lo: int, hi: int, floor: float, tol: float, least: int
) -> list[tuple[int, int]]:
    """Runs within tolerance of the median of v[lo:hi], searched again on either side."""
    if hi - lo < least:
        return []
    piece = v[lo:hi]
    median = float(np.median(piece))
    band = max(tol * abs(median), floor)
    # A noise spike out of the band must not split a plateau: gaps shorter than half the shortest
    # plateau close, unless a sample there is three bands off (a real change of speed).
    off = np.abs(piece - median)
    inside = _close_gaps(off <= band, least // 2) & (off <= 3.0 * band)
    runs = _runs(inside)
    if not runs:
        return []
    a, b = max(runs, key=lambda r: r[1] - r[0])
    if b - a < least:
        return []
    return [
        *_candidates(v, lo, lo + a, floor, tol, least),
        (lo + a, lo + b),
        *_candidates(v, lo + b, hi, floor, tol, least),
    ]


def _derivative(y: npt.NDArray[np.float64], window: int, p: int, deriv: int, dt_s: float) -> npt.NDArray[np.float64]:
    """Savitzky-Golay derivative without the polynomial edge fits of :func:`app.dyno.signals.savgol`:
    every sample used lies half a window or more inside the slice (the slice is padded by a window,
    or starts at the log's end, where the trim keeps half a window off), so the edges never count,
    and a random log's thousand short strokes would pay for them. Long windows convolve by FFT (a
    sine's half cycles at 10 kHz take windows of a thousand taps)."""
    window = min(window, y.size if y.size % 2 == 1 else y.size - 1)
    if window <= p:
        return np.zeros(y.size)
    if window <= 64:
        return np.asarray(savgol_filter(y, window, p, deriv=deriv, delta=dt_s, mode="nearest"), dtype=float)
    return np.asarray(oaconvolve(y, _taps(window, p, deriv, dt_s), mode="same"), dtype=float)


def _acceleration(
    x_m: npt.NDArray[np.float64], i0: int, i1: int, window: int, p: int, dt_s: float
) -> npt.NDArray[np.float64]:
    """The stroke's Savitzky-Golay second derivative over samples i0:i1 [m/s^2]."""
    lo, hi = max(0, i0 - window), min(x_m.size, i1 + window)
    return _derivative(x_m[lo:hi], window, p, 2, dt_s)[i0 - lo : i1 - lo]


def _smooth_range(t_s: npt.NDArray[np.float64], v_m_s: npt.NDArray[np.float64]) -> float:
    """Range [m/s] of a quadratic fitted to v(t): what is left of the velocity's trend and curve once
    the noise is averaged out. A plateau's is near zero; a piece of a sine or of a speed ramp
    spans most of the tolerance band it was cut from."""
    half = 0.5 * float(t_s[-1] - t_s[0])
    tau = (t_s - t_s[0]) / half - 1.0 if half > 0 else np.zeros(t_s.size)  # [-1, 1]: well conditioned
    fitted = np.polyval(np.polyfit(tau, v_m_s, 2), tau)
    return float(np.ptp(fitted))


def find_plateaus(
    t_s: npt.NDArray[np.float64],
    x_m: npt.NDArray[np.float64],
    force_n: npt.NDArray[np.float64],
    dt_s: float,
    settings: PlateauSettings,
) -> PlateauSearch:
    """The constant-speed plateaus of a log on a uniform grid (module docstring).

    Parameters
    ----------
    t_s, x_m, force_n : ndarray
        Time [s], position [m] (x > 0 rod inserted) and force [N] (> 0 in compression).
    dt_s : float
        The grid's step [s].
    settings : PlateauSettings
        Windows and tolerances.

    Returns
    -------
    PlateauSearch
        The plateaus in time order and the figures the classification uses.
    """
    p = settings.polyorder
    n = x_m.size
    step = quantisation_step(x_m)
    resolution = math.hypot(signals.noise_std(x_m), step / math.sqrt(12.0))
    low, high = np.percentile(x_m, [0.5, 99.5])
    midstroke = float(0.5 * (low + high))
    coarse = signals.odd_window(round(settings.stroke_window_s / dt_s), p)
    v0 = signals.savgol(x_m, coarse, p, 1, dt_s)
    floor = 4.0 * max(resolution, 1e-12) * _gain(coarse, p, dt_s)
    moving = np.abs(v0) > floor
    least_samples = max(p + 2, math.ceil(settings.min_duration_s / dt_s))
    # Runs shorter than a plateau are the filter ringing at a stop, or noise: rest, not strokes.
    strokes = [r for r in _runs(moving & (v0 > 0)) + _runs(moving & (v0 < 0)) if r[1] - r[0] >= least_samples]
    strokes.sort()
    moving = np.zeros(n, dtype=bool)
    for a, b in strokes:
        moving[a:b] = True
    plateaus: list[Plateau] = []
    covered = 0
    least_stroke = max(settings.min_stroke_m, 10.0 * resolution)
    for a, b in strokes:
        travel = abs(float(x_m[b - 1] - x_m[a]))
        if travel < least_stroke:
            continue  # a plateau inside it could not travel far enough
        speed = travel / ((b - a) * dt_s)
        window = _stroke_window(speed, b - a, resolution, dt_s, p, settings.speed_tolerance)
        lo, hi = max(0, a - window), min(n, b + window)
        v = _derivative(x_m[lo:hi], window, p, 1, dt_s)
        v_floor = 4.0 * resolution * _gain(window, p, dt_s)
        trim = window // 2
        for c0, c1 in _candidates(v, a - lo, b - lo, v_floor, settings.speed_tolerance, least_samples):
            i0, i1 = lo + c0 + trim, lo + c1 - trim
            if i1 - i0 < least_samples or abs(float(x_m[i1 - 1] - x_m[i0])) < least_stroke:
                continue
            t, x, f = t_s[i0:i1], x_m[i0:i1], force_n[i0:i1]
            vp = v[c0 + trim : c1 - trim]
            slope = float(np.polyfit(t - t[0], x, 1)[0])
            if _smooth_range(t - t[0], vp) > settings.speed_tolerance * abs(slope):
                continue  # a stretch of a sine or a ramp of speed, not a plateau
            covered += c1 - c0
            x_mean = float(np.mean(x))
            k, f_mid = np.polyfit(x - x_mean, f, 1)
            plateaus.append(
                Plateau(
                    index=0,
                    direction="compression" if slope > 0 else "rebound",
                    start_index=i0,
                    end_index=i1,
                    start_s=float(t[0]),
                    end_s=float(t[-1]),
                    speed_m_s=abs(slope),
                    speed_std_m_s=float(np.std(vp)),
                    velocity_m_s=slope,
                    force_n=float(np.mean(f)),
                    force_std_n=float(np.std(f)),
                    position_m=x_mean,
                    stroke_m=abs(float(x[-1] - x[0])),
                    gas_slope_n_m=float(k),
                    force_at_midstroke_n=float(f_mid + k * (midstroke - x_mean)),
                    savgol_window_samples=window,
                    series=RunSeries(
                        t.copy(), x.copy(), np.array(vp), _acceleration(x_m, i0, i1, window, p, dt_s), f.copy()
                    ),
                )
            )
    # The coarse filter spreads a stroke by half its window into a rest next to it (a rest at
    # least that long; a reversal or noise crossing zero has none).
    half = coarse // 2
    rests = _runs(~moving)
    rest_ends = {a for a, b in rests if b - a >= half} | {b for a, b in rests if b - a >= half}
    moving_samples = sum(max(0, b - a - half * ((a in rest_ends) + (b in rest_ends))) for a, b in strokes)
    plateaus.sort(key=lambda pl: pl.start_index)
    plateaus = [dataclasses.replace(pl, index=k) for k, pl in enumerate(plateaus)]
    return PlateauSearch(
        plateaus=tuple(plateaus),
        position_step_m=step,
        resolution_m=resolution,
        velocity_floor_m_s=floor,
        moving_samples=moving_samples,
        coverage=min(1.0, covered / moving_samples) if moving_samples > 0 else 0.0,
        midstroke_m=midstroke,
    )


StaticMethod = Literal["rest", "symmetric_friction", "given"]


@dataclass(frozen=True)
class RunsStaticForce:
    """Static gas force at midstroke [N] of a constant-velocity log and, where pairs of plateaus
    give them, the friction per direction [N] (see :func:`static_force`). ``rest_samples`` counts
    the samples of the rest reading (0 when none was used); ``pairs`` the (compression, rebound)
    plateau indices whose intercepts were used."""

    method: StaticMethod
    static_force_n: float
    friction_compression_n: float | None
    friction_rebound_n: float | None
    rest_samples: int
    pairs: tuple[tuple[int, int], ...]


@dataclass(frozen=True)
class ConstantVelocity:
    """A constant-velocity log (``kind: "constant_velocity"``): its plateaus, how they were found,
    the runs (speed levels: one compression and one rebound plateau of equal speed, either None
    when the log has no partner), the gas stiffness pooled over the plateaus [N/m] (None without a
    plateau of enough travel) and the static force (None when neither a rest nor a pair gives it)."""

    search: PlateauSearch
    runs: tuple[tuple[int | None, int | None], ...]
    gas_stiffness_n_m: float | None
    static_force: RunsStaticForce | None

    @property
    def plateaus(self) -> tuple[Plateau, ...]:
        return self.search.plateaus

    def to_dict(self) -> dict[str, Any]:
        s = self.search
        return {
            "plateaus": [
                {f.name: json_ready(getattr(pl, f.name)) for f in dataclasses.fields(pl) if f.name != "series"}
                for pl in s.plateaus
            ],
            "runs": [list(r) for r in self.runs],
            "gas_stiffness_n_m": self.gas_stiffness_n_m,
            "static_force": None if self.static_force is None else json_ready(self.static_force),
            "detection": {
                "position_step_m": s.position_step_m,
                "resolution_m": s.resolution_m,
                "velocity_floor_m_s": s.velocity_floor_m_s,
                "moving_samples": s.moving_samples,
                "coverage": s.coverage,
                "midstroke_m": s.midstroke_m,
            },
        }


def pooled_gas_stiffness(plateaus: tuple[Plateau, ...]) -> float | None:
    """One slope dF/dx [N/m] shared by every plateau, each with its own mean: the gas spring seen
    over all of them, steadier than any one plateau's."""
    num = den = 0.0
    for pl in plateaus:
        dx = pl.series.x_m - pl.position_m
        num += float(dx @ (pl.series.force_n - pl.force_n))
        den += float(dx @ dx)
    return num / den if den > 0 else None


def pair_runs(plateaus: tuple[Plateau, ...], tolerance: float) -> tuple[tuple[int | None, int | None], ...]:
    """Speed levels, slowest first: each compression plateau with the rebound plateau nearest its
    speed within ``tolerance`` (relative) not yet taken; a plateau without partner stands alone."""
    compression = sorted((pl for pl in plateaus if pl.direction == "compression"), key=lambda pl: pl.speed_m_s)
    free = {pl.index: pl for pl in plateaus if pl.direction == "rebound"}
    runs: list[tuple[int | None, int | None]] = []
    for pl in compression:
        near = [r for r in free.values() if abs(r.speed_m_s - pl.speed_m_s) <= tolerance * pl.speed_m_s]
        partner = min(near, key=lambda r: abs(r.speed_m_s - pl.speed_m_s)) if near else None
        if partner is not None:
            del free[partner.index]
        runs.append((pl.index, None if partner is None else partner.index))
    runs += [(None, r.index) for r in free.values()]
    speed = {pl.index: pl.speed_m_s for pl in plateaus}

    def level(run: tuple[int | None, int | None]) -> float:
        return min(speed[i] for i in run if i is not None)

    return tuple(sorted(runs, key=level))


def _intercepts(plateaus: tuple[Plateau, ...], pairs: list[tuple[int, int]]) -> tuple[float, float]:
    """F at v -> 0+ and v -> 0- [N] at midstroke: the line through the two slowest pairs' forces
    in each direction, or the one pair's forces as they are."""
    by = {pl.index: pl for pl in plateaus}
    out = []
    for side in (0, 1):
        points = [(by[p[side]].speed_m_s, by[p[side]].force_at_midstroke_n) for p in pairs]
        if len(points) == 1:
            out.append(points[0][1])
        else:
            (s0, f0), (s1, f1) = points
            out.append(f0 - s0 * (f1 - f0) / (s1 - s0))
    return out[0], out[1]


def static_force(
    search: PlateauSearch,
    runs: tuple[tuple[int | None, int | None], ...],
    stiffness_n_m: float | None,
    rest: tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]] | None,
    given_n: float | None,
) -> tuple[RunsStaticForce | None, list[str]]:
    """The static force of a constant-velocity log and its warnings.

    ``given_n`` [N] is used when set. Else a rest reading (``rest``: the positions [m] and forces
    [N] of the samples where the rod rests), each sample moved to midstroke along the pooled gas
    stiffness, median of them. Else the pairs: with the two slowest (compression, rebound) pairs
    of equal speed, the line through each direction's forces gives F0c = F(v -> 0+) and F0r =
    F(v -> 0-) at midstroke, and static = (F0c + F0r) / 2: equal frictions assumed, as
    characterise's ``symmetric_friction`` (one test cannot tell a static offset from unequal
    frictions; with the thesis's 38 N / 30 N it returns static + 4 N and 34 N each). With one
    pair its forces stand for the intercepts, so half the difference of the two directions'
    damping at that speed goes into the static force too (warned). Frictions come from the pairs
    whatever gave the static force.
    """
    warnings: list[str] = []
    pairs = [(c, r) for c, r in runs if c is not None and r is not None][:2]
    intercepts = _intercepts(search.plateaus, pairs) if pairs else None
    if len(pairs) == 1:
        speed = search.plateaus[pairs[0][0]].speed_m_s
        warnings.append(
            f"only one pair of compression and rebound plateaus at equal speed ({speed:.4g} m/s): the "
            "intercepts are its forces, so half the difference of the two directions' damping at that "
            "speed is in the static force and friction"
        )
    method: StaticMethod
    rest_samples = 0
    if given_n is not None:
        method, static = "given", float(given_n)
    elif rest is not None and rest[0].size:
        x_rest, f_rest = rest
        rest_samples = int(x_rest.size)
        at_mid = f_rest - (stiffness_n_m or 0.0) * (x_rest - search.midstroke_m)
        method, static = "rest", float(np.median(at_mid))
    elif intercepts is not None:
        method, static = "symmetric_friction", 0.5 * (intercepts[0] + intercepts[1])
    else:
        warnings.append(
            "no static force: the log has no rest and no pair of compression and rebound plateaus at equal "
            "speed; net forces equal the measured ones"
        )
        return None, warnings
    friction_c = None if intercepts is None else intercepts[0] - static
    friction_r = None if intercepts is None else static - intercepts[1]
    return RunsStaticForce(method, static, friction_c, friction_r, rest_samples, tuple(pairs)), warnings
