"""Inputs to the quarter car: forces on either mass and road profiles, each a pydantic model with a ``kind``.

Every input turns into :class:`ExcitationSignals`: the functions of time the integrator calls, the times
where they are discontinuous (the integration restarts there), road height jumps, the input's time
scale (which bounds the integrator's step) and, for step inputs, the final values.

Signs: forces on the masses positive up [N]; road height positive up [m]. A load transfer onto the
corner (the thesis's 200 N and 300 N "applied to the sprung mass") pushes the body down, i.e. is a
force of -200 N here; the response is the mirror image of +200 N.
Every signal is right-continuous: a step at ``at_s`` has its new value at t = at_s.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Annotated, Literal

import numpy as np
import numpy.typing as npt
from pydantic import Field, PositiveInt, model_validator

from ._strict import Strict
from .iso8608 import RoadClass, SinusoidProfile, sinusoid_profile

TimeS = npt.NDArray[np.float64] | float
"""Time [s]: the integrator asks at one instant (a float), the output at the whole grid (an array)."""
Signal = Callable[[TimeS], npt.NDArray[np.float64]]

MAX_FORCE_N = 1e5
"""Largest step force on either mass [N]: 10 t, about the static load of a loaded truck's corner
and several times a race car's with its aero load; beyond, the response leaves any suspension's travel."""
MAX_ROAD_HEIGHT_M = 1.0
"""Largest road step, bump, pothole or sine amplitude [m]."""
MAX_ROAD_RMS_M = 2.0
"""Largest RMS height of an ISO 8608 road [m]: class H over the standard band is 0.49 m."""
MAX_INPUT_TIME_S = 120.0
"""Latest start of an input and longest rise time [s]: the longest run the service takes."""
MIN_RISE_TIME_S = 1e-4
"""Shortest ramp of a road step [s]; 0 is the ideal step. Shorter ramps force millions of steps."""
MAX_SPEED_M_S = 150.0
"""Highest vehicle speed over a bump or a random road [m/s] (540 km/h)."""
RoadHeight = npt.NDArray[np.float64] | float
"""Road height [m] or its rate [m/s]: a float where the ISO 8608 road is asked at one instant."""
RoadSignal = Callable[[TimeS], tuple[RoadHeight, RoadHeight]]


def _zero(t: TimeS) -> npt.NDArray[np.float64]:
    return np.zeros_like(np.asarray(t, dtype=float))


def _flat_road(t: TimeS) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    z = np.zeros_like(np.asarray(t, dtype=float))
    return z, z


def _after(t: TimeS, at_s: float) -> npt.NDArray[np.float64]:
    """1 from ``at_s`` on, 0 before (right-continuous Heaviside)."""
    return np.where(np.asarray(t, dtype=float) >= at_s, 1.0, 0.0)


@dataclass(frozen=True)
class StepTarget:
    """Constant values a step input holds from ``at_s`` on (the final value of the response follows)."""

    at_s: float
    sprung_force_n: float = 0.0
    unsprung_force_n: float = 0.0
    road_m: float = 0.0


@dataclass(frozen=True)
class ExcitationSignals:
    """An input as functions of time t [s] (scalar or array).

    Attributes
    ----------
    sprung_force_n, unsprung_force_n : callable
        External force on each mass, positive up [N].
    road : callable
        (z_road [m], z_road' [m/s]).
    breakpoints_s : tuple of float
        Times where a signal or its derivative jumps [s].
    road_jumps_m : tuple of (float, float)
        (time [s], height jump [m]) of ideal road steps; with tyre damping C_t the road velocity is a
        Dirac impulse there, applied as a jump of the unsprung velocity by C_t dz / m_us.
    time_scale_s : float or None
        Shortest time scale of the input [s] (rise time, bump duration, period); None for ideal steps.
    step : StepTarget or None
        Set for step inputs (overshoot and settling time are defined for them).
    """

    sprung_force_n: Signal = _zero
    unsprung_force_n: Signal = _zero
    road: RoadSignal = _flat_road
    breakpoints_s: tuple[float, ...] = ()
    road_jumps_m: tuple[tuple[float, float], ...] = ()
    time_scale_s: float | None = None
    step: StepTarget | None = None


class StepForce(Strict):
    """A force step on the sprung mass (thesis section 2.1: 200 N; section 6.5: 300 N)."""

    kind: Literal["step_force"] = "step_force"
    force_n: float = Field(
        ge=-MAX_FORCE_N,
        le=MAX_FORCE_N,
        description="Force on the sprung mass from at_s on, positive up [N]; |F| <= 1e5 N.",
    )
    at_s: float = Field(0.0, ge=0.0, le=MAX_INPUT_TIME_S, description="Time of the step [s]; 0 to 120 s.")

    def signals(self) -> ExcitationSignals:
        f, at = self.force_n, self.at_s
        return ExcitationSignals(
            sprung_force_n=lambda t: f * _after(t, at), breakpoints_s=(at,), step=StepTarget(at_s=at, sprung_force_n=f)
        )


class UnsprungStepForce(Strict):
    """A force step on the unsprung mass (geometric load transfer through the links, section 2.1)."""

    kind: Literal["unsprung_step_force"] = "unsprung_step_force"
    force_n: float = Field(
        ge=-MAX_FORCE_N,
        le=MAX_FORCE_N,
        description="Force on the unsprung mass from at_s on, positive up [N]; |F| <= 1e5 N.",
    )
    at_s: float = Field(0.0, ge=0.0, le=MAX_INPUT_TIME_S, description="Time of the step [s]; 0 to 120 s.")

    def signals(self) -> ExcitationSignals:
        f, at = self.force_n, self.at_s
        return ExcitationSignals(
            unsprung_force_n=lambda t: f * _after(t, at),
            breakpoints_s=(at,),
            step=StepTarget(at_s=at, unsprung_force_n=f),
        )


class RoadStep(Strict):
    """A step in the road of ``height_m``; ideal (rise_time_s = 0) or a half-cosine ramp over rise_time_s."""

    kind: Literal["road_step"] = "road_step"
    height_m: float = Field(
        ge=-MAX_ROAD_HEIGHT_M, le=MAX_ROAD_HEIGHT_M, description="Step height, positive up [m]; |h| <= 1 m."
    )
    at_s: float = Field(0.0, ge=0.0, le=MAX_INPUT_TIME_S, description="Time the tyre reaches the step [s]; 0 to 120 s.")
    rise_time_s: float = Field(
        0.0,
        ge=0.0,
        le=MAX_INPUT_TIME_S,
        description="Duration of a half-cosine ramp [s]; 0 = ideal step (a C_t impulse if the tyre is damped), "
        "else 1e-4 to 120 s.",
    )

    @model_validator(mode="after")
    def _ramp(self) -> RoadStep:
        if 0.0 < self.rise_time_s < MIN_RISE_TIME_S:
            raise ValueError(f"rise_time_s must be 0 (an ideal step) or at least {MIN_RISE_TIME_S:g} s")
        return self

    def signals(self) -> ExcitationSignals:
        h, at, rise = self.height_m, self.at_s, self.rise_time_s
        target = StepTarget(at_s=at, road_m=h)
        if rise == 0.0:
            return ExcitationSignals(
                road=lambda t: (h * _after(t, at), _zero(t)), breakpoints_s=(at,), road_jumps_m=((at, h),), step=target
            )

        def road(t: TimeS) -> tuple[RoadHeight, RoadHeight]:
            tau = np.clip((np.asarray(t, dtype=float) - at) / rise, 0.0, 1.0)
            inside = (tau > 0.0) & (tau < 1.0)
            return 0.5 * h * (1.0 - np.cos(np.pi * tau)), np.where(
                inside, 0.5 * h * np.pi / rise * np.sin(np.pi * tau), 0.0
            )

        return ExcitationSignals(road=road, breakpoints_s=(at, at + rise), time_scale_s=rise, step=target)


class RoadBump(Strict):
    """A bump of ``height_m`` and ``length_m`` driven over at ``speed_m_s``.

    ``half_sine``: z = h sin(pi s / L) (slope jumps at both ends); ``cosine``: z = h (1 - cos(2 pi s / L)) / 2
    (smooth), s = distance travelled over the bump [m].
    """

    kind: Literal["road_bump"] = "road_bump"
    height_m: float = Field(
        ge=-MAX_ROAD_HEIGHT_M,
        le=MAX_ROAD_HEIGHT_M,
        description="Bump height, positive up (negative = pothole) [m]; |h| <= 1 m.",
    )
    length_m: float = Field(ge=0.01, le=1000.0, description="Bump length along the road [m]; 0.01 to 1000 m.")
    speed_m_s: float = Field(ge=0.1, le=MAX_SPEED_M_S, description="Vehicle speed [m/s]; 0.1 to 150 m/s.")
    at_s: float = Field(0.0, ge=0.0, le=MAX_INPUT_TIME_S, description="Time the tyre reaches the bump [s]; 0 to 120 s.")
    shape: Literal["half_sine", "cosine"] = Field("half_sine", description="Bump shape.")

    @property
    def duration_s(self) -> float:
        """Time over the bump, L / v [s]."""
        return self.length_m / self.speed_m_s

    def signals(self) -> ExcitationSignals:
        h, at, dur, half = self.height_m, self.at_s, self.duration_s, self.shape == "half_sine"

        def road(t: TimeS) -> tuple[RoadHeight, RoadHeight]:
            t = np.asarray(t, dtype=float)
            tau = np.clip((t - at) / dur, 0.0, 1.0)
            # On the bump from its start (right-continuous slope) to just before its end: flat road outside.
            on = (t >= at) & (tau < 1.0)
            if half:
                return np.where(on, h * np.sin(np.pi * tau), 0.0), np.where(
                    on, h * np.pi / dur * np.cos(np.pi * tau), 0.0
                )
            return (
                np.where(on, 0.5 * h * (1.0 - np.cos(2.0 * np.pi * tau)), 0.0),
                np.where(on, h * np.pi / dur * np.sin(2.0 * np.pi * tau), 0.0),
            )

        return ExcitationSignals(road=road, breakpoints_s=(at, at + dur), time_scale_s=dur)


class SineRoad(Strict):
    """A sinusoidal road in time, z = A sin(2 pi f t), from t = 0."""

    kind: Literal["sine_road"] = "sine_road"
    amplitude_m: float = Field(gt=0.0, le=MAX_ROAD_HEIGHT_M, description="Road amplitude A [m]; at most 1 m.")
    frequency_hz: float = Field(
        ge=1e-3, le=1000.0, description="Input frequency f [Hz] (vehicle speed / wavelength); 1e-3 to 1000 Hz."
    )

    def signals(self) -> ExcitationSignals:
        a, w = self.amplitude_m, 2.0 * math.pi * self.frequency_hz

        def road(t: TimeS) -> tuple[RoadHeight, RoadHeight]:
            t = np.asarray(t, dtype=float)
            return a * np.sin(w * t), a * w * np.cos(w * t)

        return ExcitationSignals(road=road, time_scale_s=1.0 / self.frequency_hz)


class Iso8608Road(Strict):
    """A random road of an ISO 8608 class driven at ``speed_m_s`` (sum of sinusoids, see ``iso8608``).

    The road is z(v t); its velocity is v dz/dx, differentiated analytically. The run starts at rest on
    the road at z = 0, so the first second or so is a start-up transient (see SimulationOptions.metrics_start_s).
    """

    kind: Literal["iso8608_road"] = "iso8608_road"
    road_class: RoadClass = Field(description="ISO 8608 class A (best) .. H (worst).")
    speed_m_s: float = Field(ge=0.1, le=MAX_SPEED_M_S, description="Vehicle speed [m/s]; 0.1 to 150 m/s.")
    # At most 2**53: the OpenAPI document writes the bound as a JSON number, and 2**63 - 1 became
    # 9.223372036854776e18 there, 2**63, so a seed the document allowed was refused (found by the fuzz).
    seed: int = Field(0, ge=0, le=2**53, description="Seed of the random phases (numpy default_rng) [-].")
    min_spatial_frequency_cycles_m: float = Field(
        0.011,
        ge=1e-3,
        le=100.0,
        description="Lowest spatial frequency of the band [cycles/m] (ISO 8608 range 0.011 .. 2.83); 1e-3 to 100.",
    )
    max_spatial_frequency_cycles_m: float = Field(
        2.83, ge=1e-3, le=100.0, description="Highest spatial frequency of the band [cycles/m]; at most 100 (1 cm)."
    )
    components: PositiveInt = Field(1000, le=20_000, description="Number of sinusoids (equal bins) [-].")
    waviness: float = Field(
        2.0, ge=1.0, le=4.0, description="Exponent w of G_d(n) = G_d(n0) (n/n0)^-w [-]; ISO 8608 takes 2; 1 to 4."
    )

    @model_validator(mode="after")
    def _band(self) -> Iso8608Road:
        if self.max_spatial_frequency_cycles_m <= self.min_spatial_frequency_cycles_m:
            raise ValueError("max_spatial_frequency_cycles_m must be above min_spatial_frequency_cycles_m")
        rms = float(np.sqrt(0.5 * np.sum(self.profile().amplitude_m ** 2)))
        if not rms <= MAX_ROAD_RMS_M:
            raise ValueError(
                f"the road's RMS height is {rms:.3g} m; at most {MAX_ROAD_RMS_M:g} m (a rougher class, "
                f"a lower min_spatial_frequency_cycles_m or a higher waviness than any road)"
            )
        return self

    def profile(self) -> SinusoidProfile:
        """The road as a :class:`~app.vehicle.iso8608.SinusoidProfile` in distance."""
        return sinusoid_profile(
            self.road_class,
            seed=self.seed,
            min_spatial_frequency_cycles_m=self.min_spatial_frequency_cycles_m,
            max_spatial_frequency_cycles_m=self.max_spatial_frequency_cycles_m,
            components=self.components,
            waviness=self.waviness,
        )

    def signals(self) -> ExcitationSignals:
        profile, speed = self.profile(), self.speed_m_s

        def road(t: TimeS) -> tuple[RoadHeight, RoadHeight]:
            x = speed * t if isinstance(t, float) else speed * np.asarray(t, dtype=float)
            z, slope = profile.height_and_slope(x)
            return z, speed * slope

        return ExcitationSignals(road=road, time_scale_s=1.0 / (self.max_spatial_frequency_cycles_m * speed))


Excitation = Annotated[
    StepForce | UnsprungStepForce | RoadStep | RoadBump | SineRoad | Iso8608Road, Field(discriminator="kind")
]
"""Any quarter-car input, told apart by ``kind``."""
