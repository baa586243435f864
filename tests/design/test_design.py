"""Target-curve design recovers a known setting from that setting's own curve, and valving."""

from __future__ import annotations

import numpy as np
import pytest

from app.design.evaluate import peak_forces_n
from app.design.search import best, grid_size, grid_slice, optimise_valving, score_configurations, settings_grid
from app.design.target import Target, TargetPoint
from app.physics import AdjusterSettings, Effects, PeakVelocitySeries, load_preset, preset_data
from app.physics.diagrams import peak_velocity_diagram
from app.physics.packing import pack

SPEEDS = [0.02, 0.05, 0.1, 0.2, 0.3]


def target_of(damper, settings: AdjusterSettings) -> Target:
    series = PeakVelocitySeries(
        amplitudes_m=[0.013] * len(SPEEDS),
        frequencies_hz=[v / (2 * np.pi * 0.013) for v in SPEEDS],
        steps_per_cycle=400,
    )
    pvp = peak_velocity_diagram(damper, settings, series, Effects(inertia=False))
    return Target(
        compression=[
            TargetPoint(velocity_m_s=v, force_n=f) for v, f in zip(SPEEDS, pvp.compression_force_n, strict=True)
        ],
        rebound=[TargetPoint(velocity_m_s=v, force_n=f) for v, f in zip(SPEEDS, pvp.rebound_force_n, strict=True)],
    )


def test_point_solve_equals_the_peak_of_a_whole_dyno_cycle():
    """The force at (x = 0, v = v_peak, a = 0) is the sine test's force at its peak velocity."""
    damper = load_preset("cane-creek-double-barrel")
    target = target_of(damper, AdjusterSettings())
    row = pack(damper, AdjusterSettings(), Effects(inertia=False))
    forces = peak_forces_n(row[None, :], target.velocities_m_s())[0]
    np.testing.assert_allclose(forces, target.forces_n(), rtol=1e-9)


def test_the_full_grid_finds_the_setting_that_made_the_curve():
    data = preset_data("cane-creek-double-barrel")
    damper = load_preset("cane-creek-double-barrel")
    known = AdjusterSettings(ls_compression_clicks=7, hs_compression_turns=3, ls_rebound_clicks=15, hs_rebound_turns=1)
    target = target_of(damper, known)
    grid = settings_grid(data)
    assert grid_size(grid) == 25 * 5 * 25 * 5
    scored = score_configurations(data, AdjusterSettings(), Effects(), target, grid_slice(grid, 0, grid_size(grid)))
    winner = best(scored, 3)[0]
    assert winner.overrides == {
        "settings.ls_compression_clicks": 7,
        "settings.hs_compression_turns": 3.0,
        "settings.ls_rebound_clicks": 15,
        "settings.hs_rebound_turns": 1.0,
    }
    assert winner.rms_error_n < 1e-6
    assert best(scored, 3)[1].rms_error_n > 0.1  # the next-best combination is clearly worse


def test_valving_optimisation_recovers_known_parameters():
    data = preset_data("cane-creek-double-barrel")
    truth = {"valves.compression.pressure_area_m2": 1.25e-4, "valves.compression.orifice_discharge_coefficient": 0.6}
    from app.physics import parse_damper
    from app.physics.paths import set_paths

    target = target_of(parse_damper(set_paths(data, truth)), AdjusterSettings())
    fit = optimise_valving(
        data,
        AdjusterSettings(),
        Effects(),
        target,
        {
            "valves.compression.pressure_area_m2": (5e-5, 3e-4),
            "valves.compression.orifice_discharge_coefficient": (0.4, 0.95),
        },
    )
    for path, value in truth.items():
        assert fit.values[path] == pytest.approx(value, rel=1e-4)
    assert fit.rms_error_n < 1e-3


class Stop(Exception):
    """What a cancelling monitor raises."""


def test_scoring_in_batches_reports_each_and_gives_the_same_scores(monkeypatch):
    """Batches of 7 configurations against one batch: the same forces and errors to the bit, and
    the monitor told after every batch."""
    from app.design import search

    data = preset_data("cane-creek-double-barrel")
    target = target_of(load_preset("cane-creek-double-barrel"), AdjusterSettings(ls_compression_clicks=3))
    configurations = grid_slice(settings_grid(data), 100, 130)
    whole = score_configurations(data, AdjusterSettings(), Effects(), target, configurations, 100)
    monkeypatch.setattr(search, "DESIGN_CHUNK_CONFIGURATIONS", 7)
    calls: list[float] = []
    batched = score_configurations(
        data, AdjusterSettings(), Effects(), target, configurations, 100, monitor=calls.append
    )
    assert batched == whole
    assert [s.index for s in batched] == list(range(100, 130))
    assert calls == [pytest.approx(n / 30) for n in (7, 14, 21, 28)] + [1.0]


def test_what_the_scoring_monitor_raises_propagates(monkeypatch):
    from app.design import search

    data = preset_data("cane-creek-double-barrel")
    target = target_of(load_preset("cane-creek-double-barrel"), AdjusterSettings())
    monkeypatch.setattr(search, "DESIGN_CHUNK_CONFIGURATIONS", 5)
    stop = Stop("cancelled")

    def cancel(fraction: float) -> None:
        raise stop

    with pytest.raises(Stop) as raised:
        score_configurations(
            data, AdjusterSettings(), Effects(), target, grid_slice(settings_grid(data), 0, 20), monitor=cancel
        )
    assert raised.value is stop


def test_valving_fit_reports_each_evaluation_and_is_unchanged_by_it():
    data = preset_data("cane-creek-double-barrel")
    target = target_of(load_preset("cane-creek-double-barrel"), AdjusterSettings(hs_compression_turns=1))
    bounds = {"valves.compression.pressure_area_m2": (5e-5, 3e-4)}
    plain = optimise_valving(data, AdjusterSettings(), Effects(), target, bounds)
    calls: list[float] = []
    watched = optimise_valving(data, AdjusterSettings(), Effects(), target, bounds, monitor=calls.append)
    assert watched == plain
    assert calls[-1] == 1.0 and calls[:-1] == sorted(calls[:-1]) and all(0 < f <= 1 for f in calls)
    # every residual and Jacobian evaluation, plus the final forces, plus the closing 1.0
    assert len(calls) >= plain.evaluations + 2


def test_what_the_valving_monitor_raises_propagates():
    data = preset_data("cane-creek-double-barrel")
    target = target_of(load_preset("cane-creek-double-barrel"), AdjusterSettings())
    stop = Stop("cancelled")
    calls: list[float] = []

    def cancel_at_third(fraction: float) -> None:
        calls.append(fraction)
        if len(calls) == 3:
            raise stop

    with pytest.raises(Stop) as raised:
        optimise_valving(
            data,
            AdjusterSettings(),
            Effects(),
            target,
            {"valves.compression.pressure_area_m2": (5e-5, 3e-4)},
            monitor=cancel_at_third,
        )
    assert raised.value is stop
    assert len(calls) == 3
