"""Property test over the whole valid box of DamperParameters (issue 13, item 7).

Every field is drawn within its validation bounds, wide but realistic (log-uniform over the decades
a real damper could take), with both layouts, both circuit topologies, both kinds of each adjuster
and settings anywhere in the adjusters' ranges. Such a damper is either refused at validation
naming one field, or it simulates a slow and a fast sine to the end: never a ConvergenceError.

The sampler is written against a small drawing interface so that ``bench/valid_box.py`` draws
10,000 dampers from the same box with numpy.
"""

from __future__ import annotations

import math
from typing import Any, Protocol

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from app.physics import (
    AdjusterSettings,
    ConvergenceError,
    DamperInputError,
    Effects,
    SineMotion,
    parse_damper,
    simulate,
)

REFUSED_FIELDS = {
    # The damper-level checks of DamperParameters._check_physical.
    "rod_diameter_m",
    "gas.volume_m3",
    "gas.length_m",
    "gas.charge_position_m",
    "piston_leakage_gap_m",
    "compression_chamber_length_m",
    "rebound_chamber_length_m",
    # The needle whose cone would run past the area's peak (or whose closed lift already does).
    *(
        f"valves.{d}.low_speed_adjuster.{f}"
        for d in ("compression", "rebound")
        for f in ("click_range", "closed_lift_m")
    ),
}
"""Every field a damper drawn from the box may be refused by (a table adjuster's index is checked
by its prefix, see :func:`refusal_is_named`)."""


def refusal_is_named(field: str) -> bool:
    """True for a field the box may be refused by: the damper checks, a needle geometry, or the
    index of a falling bleed table (``valves.rebound.low_speed_adjuster.areas_m2.3``)."""
    if field in REFUSED_FIELDS:
        return True
    head, _, index = field.rpartition(".")
    return head in {f"valves.{d}.low_speed_adjuster.areas_m2" for d in ("compression", "rebound")} and index.isdigit()


class Draw(Protocol):
    """How the sampler draws: hypothesis in the test, numpy in the bench."""

    def uniform(self, lo: float, hi: float) -> float: ...
    def log(self, lo: float, hi: float) -> float: ...
    def integer(self, lo: int, hi: int) -> int: ...
    def choice(self, options: list[Any]) -> Any: ...


class NumpyDraw:
    """:class:`Draw` from a numpy generator (log draws uniform in log10)."""

    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng

    def uniform(self, lo: float, hi: float) -> float:
        return float(self.rng.uniform(lo, hi))

    def log(self, lo: float, hi: float) -> float:
        return float(10.0 ** self.rng.uniform(math.log10(lo), math.log10(hi)))

    def integer(self, lo: int, hi: int) -> int:
        return int(self.rng.integers(lo, hi + 1))

    def choice(self, options: list[Any]) -> Any:
        return options[int(self.rng.integers(len(options)))]


class HypothesisDraw:
    """:class:`Draw` from hypothesis's ``data.draw`` (log draws as an exponent, so that shrinking
    moves towards the low end of each range)."""

    def __init__(self, draw: Any) -> None:
        self.draw = draw

    def uniform(self, lo: float, hi: float) -> float:
        return float(self.draw(st.floats(lo, hi)))

    def log(self, lo: float, hi: float) -> float:
        value = 10.0 ** self.draw(st.floats(math.log10(lo), math.log10(hi)))
        return float(min(max(value, lo), hi))

    def integer(self, lo: int, hi: int) -> int:
        return int(self.draw(st.integers(lo, hi)))

    def choice(self, options: list[Any]) -> Any:
        return self.draw(st.sampled_from(options))


def _needle(u: Draw) -> dict[str, Any]:
    needle = {
        "kind": "needle",
        "orifice_diameter_m": u.log(0.3e-3, 6e-3),
        "needle_half_angle_deg": u.uniform(0.5, 89.5),
        "thread_pitch_m": u.log(0.2e-3, 2e-3),
        "clicks_per_turn": u.integer(1, 40),
    }
    if u.choice(["independent", "scaled"]) == "independent":
        # Every field on its own: a wide needle often runs past its area's peak and is refused.
        return {**needle, "click_range": u.integer(1, 60), "closed_lift_m": u.log(1e-6, 3e-3)}
    # The travel drawn as a share of the lift where the area stops rising (the documented
    # d_o (1 + sqrt(1 - cos phi)) / sin(2 phi)), mostly within it, sometimes a little past.
    phi = math.radians(needle["needle_half_angle_deg"])
    falling = needle["orifice_diameter_m"] * (1 + math.sqrt(1 - math.cos(phi))) / math.sin(2 * phi)
    closed = falling * u.log(1e-3, 0.5)
    travel = (falling - closed) * u.uniform(0.02, 1.1)
    clicks = max(1, min(200, round(travel * needle["clicks_per_turn"] / needle["thread_pitch_m"])))
    return {**needle, "click_range": clicks, "closed_lift_m": closed}


def _low_speed(u: Draw) -> dict[str, Any]:
    if u.choice(["needle", "table"]) == "needle":
        return _needle(u)
    n = u.integer(1, 40)
    areas = [u.log(1e-9, 2e-5) for _ in range(n)]
    # Mostly a measured, rising table; sometimes one as drawn, which must be refused if it falls.
    return {"kind": "table", "areas_m2": areas if u.choice([False] * 7 + [True]) else sorted(areas)}


def _high_speed(u: Draw) -> dict[str, Any]:
    if u.choice(["thread", "table"]) == "thread":
        return {
            "kind": "thread",
            "base_preload_n": u.choice([0.0, u.log(0.1, 1000.0)]),
            "thread_pitch_m": u.log(0.2e-3, 2e-3),
            "max_turns": u.log(0.25, 10.0),
        }
    n = u.integer(2, 6)
    turns = sorted({round(u.uniform(0.0, 8.0), 3) for _ in range(n)} | {0.0})
    if len(turns) < 2:
        turns.append(turns[-1] + 1.0)
    return {"kind": "table", "turns": turns, "preloads_n": [u.choice([0.0, u.log(0.1, 1000.0)]) for _ in turns]}


def _circuit(u: Draw) -> dict[str, Any]:
    return {
        "topology": u.choice(["series", "parallel"]),
        "bleed_discharge_coefficient": u.uniform(0.2, 1.0),
        "low_speed_adjuster": _low_speed(u),
        "orifice_area_m2": u.log(1e-7, 2e-4),
        "orifice_discharge_coefficient": u.uniform(0.2, 1.0),
        "valve_diameter_m": u.log(2e-3, 40e-3),
        "flow_correction_alpha": u.uniform(0.05, 1.0),
        "valve_discharge_coefficient": u.uniform(0.2, 1.0),
        "pressure_area_m2": u.log(1e-6, 1e-3),
        "spring_stiffness_n_m": u.log(1e2, 1e7),
        "high_speed_adjuster": _high_speed(u),
        "momentum_coefficient": u.choice([0.0, u.uniform(0.0, 2.0)]),
        "max_lift_m": u.log(0.01e-3, 10e-3),
    }


def sample_damper(u: Draw) -> dict[str, Any]:
    """A damper's JSON data from anywhere in the valid box (and a little past the checks that
    relate fields, so that those refusals are exercised too)."""
    piston = u.log(0.01, 0.1)
    rod = piston * u.uniform(0.05, 1.05)  # above 1: refused naming rod_diameter_m
    stroke = u.log(0.01, 0.3)
    swept = math.pi * rod**2 / 4 * stroke
    gas: dict[str, Any] = {
        "charge_pressure_pa_gauge": u.choice([0.0, u.log(1e3, 4e6)]),
        "charge_position_m": u.uniform(-0.55, 0.55) * stroke,  # beyond +-stroke/2: refused
        "floating_piston_diameter_m": u.log(0.01, 0.1),
        "polytropic_exponent": u.uniform(1.0, 1.67),
        "floating_piston_mass_kg": u.choice([0.0, u.log(1e-3, 0.5)]),
    }
    volume = swept * u.log(0.5, 100.0)  # below the swept volume: refused
    if u.choice(["volume", "length"]) == "volume":
        gas["volume_m3"] = volume
    else:
        gas["length_m"] = volume / (math.pi * gas["floating_piston_diameter_m"] ** 2 / 4)
    return {
        "architecture": u.choice(["monotube", "twin_tube"]),
        "piston_diameter_m": piston,
        "rod_diameter_m": rod,
        "piston_length_m": u.log(0.1e-3, 30e-3),
        "piston_leakage_gap_m": u.log(1e-6, 0.5e-3),
        "stroke_m": stroke,
        "rod_piston_mass_kg": u.choice([0.0, u.log(1e-3, 5.0)]),
        "friction_compression_n": u.choice([0.0, u.log(0.1, 300.0)]),
        "friction_rebound_n": u.choice([0.0, u.log(0.1, 300.0)]),
        "fluid": {
            "density_kg_m3": u.uniform(600.0, 1200.0),
            "dynamic_viscosity_pa_s": u.log(1e-3, 1.0),
            "vapour_pressure_pa_abs": u.choice([0.0, u.log(1.0, 5e4)]),
        },
        "gas": gas,
        "passage": {
            "model": u.choice(["none", "thesis", "annulus"]),
            "width_m": u.log(0.2e-3, 5e-3),
            "length_m": u.log(0.01, 0.5),
            "mean_diameter_m": u.log(0.01, 0.1),
        },
        "valves": {"compression": _circuit(u), "rebound": _circuit(u)},
    }


def _top_clicks(adjuster: dict[str, Any]) -> int:
    return int(adjuster["click_range"]) if adjuster["kind"] == "needle" else len(adjuster["areas_m2"]) - 1


def _top_turns(adjuster: dict[str, Any]) -> float:
    return float(adjuster["max_turns"]) if adjuster["kind"] == "thread" else float(adjuster["turns"][-1])


def sample_case(u: Draw) -> tuple[dict[str, Any], AdjusterSettings, Effects, list[SineMotion]]:
    """A damper, settings anywhere in its adjusters' ranges (ends included), effects, and a slow
    and a fast sine within half its stroke."""
    data = sample_damper(u)
    chosen: dict[str, float] = {}
    for direction in ("compression", "rebound"):
        circuit = data["valves"][direction]
        top = _top_clicks(circuit["low_speed_adjuster"])
        chosen[f"ls_{direction}_clicks"] = u.choice([0, top, u.integer(0, top)])
        top_turns = _top_turns(circuit["high_speed_adjuster"])
        chosen[f"hs_{direction}_turns"] = u.choice([0.0, top_turns, u.uniform(0.0, top_turns)])
    effects = Effects(viscous=u.choice([True, False]), inertia=u.choice([True, False]))
    half = data["stroke_m"] / 2
    slow = SineMotion(
        amplitude_m=half * u.uniform(0.02, 1.0), frequency_hz=u.log(0.05, 3.0), steps_per_cycle=u.integer(40, 400)
    )
    fast_amplitude = half * u.uniform(0.02, 1.0)
    # The fast sine reaches a peak velocity of 0.5-6 m/s, a hard hit on a real damper.
    fast_hz = min(u.log(0.5, 6.0) / (2 * math.pi * fast_amplitude), 200.0)
    fast = SineMotion(amplitude_m=fast_amplitude, frequency_hz=fast_hz, steps_per_cycle=u.integer(40, 400))
    return data, AdjusterSettings(**chosen), effects, [slow, fast]


def run_case(
    data: dict[str, Any], chosen: AdjusterSettings, effects: Effects, motions: list[SineMotion]
) -> DamperInputError | None:
    """Validate and simulate every motion: the refusal if validation refused the damper, else None.

    A ConvergenceError (or any other error) propagates.
    """
    try:
        damper = parse_damper(data)
    except DamperInputError as refusal:
        return refusal
    for motion in motions:
        result = simulate(damper, chosen, motion, effects, parallel=False)
        if not np.all(np.isfinite(result.force_n)):
            raise AssertionError(f"non-finite force over {motion}")
    return None


def assert_converges_or_is_refused_by_name(
    case: tuple[dict[str, Any], AdjusterSettings, Effects, list[SineMotion]], named_failure: str = ""
) -> None:
    """The case converges at every step, or validation refuses it naming a field of the box; with
    ``named_failure``, a compressible twin tube may instead fail with that reason
    (ConvergenceError.reason, docs/physics.md 12.8)."""
    try:
        refusal = run_case(*case)
    except ConvergenceError as error:
        if named_failure and case[0]["architecture"] == "twin_tube" and named_failure in error.reason:
            return
        raise AssertionError(f"a valid damper did not converge: {error}") from error
    if refusal is not None:
        assert refusal_is_named(refusal.field), f"refused by an unexpected field: {refusal}"


def with_seat_leakage(
    u: Draw, case: tuple[dict[str, Any], AdjusterSettings, Effects, list[SineMotion]]
) -> tuple[dict[str, Any], AdjusterSettings, Effects, list[SineMotion]]:
    """The case with effects.seat_leakage on and a seat gap and land drawn across their bounds
    (docs/physics.md 12.4); drawn after the case so that the case itself is the same draw."""
    data, chosen, effects, motions = case
    for direction in ("compression", "rebound"):
        data["valves"][direction]["seat_leakage_gap_m"] = u.log(1e-7, 5e-4)
        data["valves"][direction]["seat_land_length_m"] = u.log(1e-4, 0.02)
    return data, chosen, effects.model_copy(update={"seat_leakage": True}), motions


def with_preload_spread(
    u: Draw, case: tuple[dict[str, Any], AdjusterSettings, Effects, list[SineMotion]]
) -> tuple[dict[str, Any], AdjusterSettings, Effects, list[SineMotion]]:
    """The case with effects.preload_spread on and each circuit's spread w drawn over [0, 1]
    (docs/physics.md 12.11), and valve dynamics either way with the valve's mass and damping drawn
    across their bounds (docs/physics.md 12.10); drawn after the case, as the seat leak's."""
    data, chosen, effects, motions = case
    dynamics = u.choice([False, True])
    for direction in ("compression", "rebound"):
        data["valves"][direction]["preload_spread"] = u.uniform(0.0, 1.0)
        if dynamics:
            data["valves"][direction]["valve_mass_kg"] = u.log(1e-5, 0.5)
            data["valves"][direction]["valve_damping_n_s_m"] = u.choice([0.0, u.log(1e-3, 1e4)])
    return data, chosen, effects.model_copy(update={"preload_spread": True, "valve_dynamics": dynamics}), motions


def with_curtain_discharge(
    u: Draw, case: tuple[dict[str, Any], AdjusterSettings, Effects, list[SineMotion]]
) -> tuple[dict[str, Any], AdjusterSettings, Effects, list[SineMotion]]:
    """The case with effects.curtain_discharge 'reynolds' (docs/physics.md 12.3.1) and each circuit's
    seat land drawn across its bounds, with the bleeds and orifices constant or Reynolds, their laminar
    coefficients then drawn across theirs (12.3); drawn after the case, as the seat leak's."""
    data, chosen, effects, motions = case
    discharge = u.choice(["constant", "reynolds"])
    for direction in ("compression", "rebound"):
        data["valves"][direction]["seat_land_length_m"] = u.log(1e-4, 0.02)
        if discharge == "reynolds":
            for field in ("bleed_laminar_flow_coefficient", "orifice_laminar_flow_coefficient"):
                data["valves"][direction][field] = u.log(1e-3, 1e6)
    return data, chosen, effects.model_copy(update={"curtain_discharge": "reynolds", "discharge": discharge}), motions


def with_compressibility(
    u: Draw, case: tuple[dict[str, Any], AdjusterSettings, Effects, list[SineMotion]]
) -> tuple[dict[str, Any], AdjusterSettings, Effects, list[SineMotion]]:
    """The case with effects.compressibility on (docs/physics.md 12.8), cavitation either way, and
    the oil, gas content, compliance and chamber lengths drawn across their bounds (a chamber
    length at or below half the stroke is refused naming it); a twin tube's refill check valves
    ideal or cracking, drawn across their range, and its passage inertia as the case drew it."""
    data, chosen, effects, motions = case
    if data["architecture"] == "twin_tube":
        for direction in ("compression", "rebound"):
            if u.choice([False, True]):
                data["valves"][direction]["refill_check_valve"] = {
                    "cracking_pressure_pa": u.choice([0.0, u.log(1e2, 2e5)]),
                    "flow_area_m2": u.log(1e-6, 1e-3),
                    "discharge_coefficient": u.uniform(0.3, 1.0),
                }
    data["fluid"]["bulk_modulus_pa"] = u.log(1e8, 1e13)
    data["fluid"]["entrained_gas_fraction"] = u.choice([0.0, u.log(1e-6, 0.2)])
    data["fluid"]["entrained_gas_polytropic_exponent"] = u.uniform(1.0, 1.4)
    data["chamber_compliance_m3_pa"] = u.choice([0.0, u.log(1e-18, 1e-12)])
    for name in ("compression_chamber_length_m", "rebound_chamber_length_m"):
        data[name] = data["stroke_m"] / 2 * u.log(0.98, 10.0)
    cavitation = u.choice(["flag", "vapour"])
    if any(data["valves"][direction].get("refill_check_valve") for direction in ("compression", "rebound")):
        cavitation = "flag"  # vapour is refused behind a cracking check valve (docs/physics.md 12.9)
    return data, chosen, effects.model_copy(update={"compressibility": True, "cavitation": cavitation}), motions


# 150 dampers with each setting of the seat leak: the 300 of the budget before the switch existed.
@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(data=st.data())
@pytest.mark.parametrize("seat_leakage", [False, True])
def test_every_damper_of_the_valid_box_converges_or_is_refused_naming_a_field(seat_leakage, data):
    u = HypothesisDraw(data.draw)
    case = sample_case(u)
    if seat_leakage:
        case = with_seat_leakage(u, case)
    assert_converges_or_is_refused_by_name(case)


# 100 dampers with the preload spread (and valve dynamics on for about half): the spread's slope is
# infinite where the first part of the seat cracks, which the bracketed Newton must take everywhere.
@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(data=st.data())
def test_every_damper_of_the_valid_box_with_a_preload_spread_converges_or_is_refused_naming_a_field(data):
    u = HypothesisDraw(data.draw)
    case = with_preload_spread(u, sample_case(u))
    assert_converges_or_is_refused_by_name(case)


# 100 dampers with the curtain's laminar law (the bleeds and orifices constant or Reynolds): its series
# stop solves the shared drop by Newton inside the circuit function, which must hold over the box too.
@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(data=st.data())
def test_every_damper_of_the_valid_box_with_the_curtain_law_converges_or_is_refused_naming_a_field(data):
    u = HypothesisDraw(data.draw)
    case = with_curtain_discharge(u, sample_case(u))
    assert_converges_or_is_refused_by_name(case)


def test_the_bench_sampler_draws_the_same_box():
    """The numpy drawing the bench uses gives cases that run the same way (a smoke check that the
    two drawings of the box do not drift apart)."""
    u = NumpyDraw(np.random.default_rng(7))
    outcomes = [run_case(*sample_case(u)) for _ in range(20)]
    assert any(outcome is None for outcome in outcomes)


# 100 dampers with compressibility (and cavitation 'flag' or 'vapour'): the chamber pressures are
# states, solved by their own bracketed scalar solves (docs/physics.md 12.8), which must hold over the box too.
@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(data=st.data())
def test_every_compressible_damper_of_the_valid_box_converges_or_is_refused_naming_a_field(data):
    """A compressible twin tube may have no coupled state at a step (about 0.7 % of those drawn by
    hand: docs/physics.md 12.8); the solver must then say so (ConvergenceError.reason). Any other
    failure is a bug."""
    u = HypothesisDraw(data.draw)
    case = with_compressibility(u, sample_case(u))
    assert_converges_or_is_refused_by_name(case, named_failure="no coupled state")
