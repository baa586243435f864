"""The ``monitor`` hook of the long-running physics functions: called with a growing fraction done,
never changing a result, and whatever it raises reaching the caller untouched."""

from __future__ import annotations

import numpy as np
import pytest

from app.physics import AdjusterSettings, Effects, SineMotion, load_preset, preset_data, simulate, solver, sweep
from app.physics.sweep import SweepSpec, run_sweep

PRESET = "cane-creek-double-barrel"
LONG = SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=3, steps_per_cycle=3000)  # 9,000 steps


class Stop(Exception):
    """What a cancelling monitor raises."""


def assert_fractions(calls: list[float]) -> None:
    assert calls, "the monitor was never called"
    assert all(0.0 <= f <= 1.0 for f in calls), calls
    assert calls == sorted(calls), calls
    assert calls[-1] == 1.0


def assert_same_result(a, b) -> None:
    assert a.arrays.keys() == b.arrays.keys()
    for name in a.arrays:
        np.testing.assert_array_equal(a.arrays[name], b.arrays[name], err_msg=name)
    assert {k: v for k, v in a.summary.items() if k != "solve_time_s"} == {
        k: v for k, v in b.summary.items() if k != "solve_time_s"
    }


@pytest.mark.parametrize("inertia", [False, True])
@pytest.mark.parametrize("window_steps", [1, 7, 1000, 4096])
def test_simulate_with_a_monitor_gives_the_same_bits_in_any_windows(monkeypatch, inertia, window_steps):
    """A monitored solve is marched in windows of steps, each continuing the last one's state
    (passage flow, regime, unknown); any window length must give the unmonitored bits."""
    damper, effects = load_preset(PRESET), Effects(inertia=inertia)
    plain = simulate(damper, AdjusterSettings(), LONG, effects)
    monkeypatch.setattr(solver, "MONITOR_STEP_SOLVES", window_steps)
    monkeypatch.setattr(solver, "MIN_WINDOW_STEPS", 1)
    calls: list[float] = []
    watched = simulate(damper, AdjusterSettings(), LONG, effects, monitor=calls.append)
    assert_same_result(plain, watched)
    assert_fractions(calls)
    if inertia:  # one block, cut wherever the windows fall
        assert len(calls) == -(-LONG.steps // window_steps)
        assert calls[0] == pytest.approx(window_steps / LONG.steps)
    else:  # windows of whole 4096-step blocks, one block a thread at least: 9,000 steps in 2 or 3
        assert 2 <= len(calls) <= 3
        assert calls[0] * LONG.steps % solver.TIME_BLOCK_STEPS == 0


def test_simulate_monitor_default_windows_report_a_long_solve_more_than_once():
    """200,000 steps (MAX_STEPS_PER_SOLVE) must report as it goes, not only at the end."""
    long = SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=40, steps_per_cycle=5000)
    calls: list[float] = []
    simulate(load_preset(PRESET), AdjusterSettings(), long, Effects(), monitor=calls.append)
    assert_fractions(calls)
    assert len(calls) == -(-long.steps // solver.MONITOR_STEP_SOLVES) == 2


def test_what_the_simulate_monitor_raises_propagates_and_stops_the_solve(monkeypatch):
    monkeypatch.setattr(solver, "MONITOR_STEP_SOLVES", 1000)
    calls: list[float] = []
    stop = Stop("cancelled")

    def cancel_at_second_window(fraction: float) -> None:
        calls.append(fraction)
        if len(calls) == 2:
            raise stop

    with pytest.raises(Stop) as raised:
        simulate(load_preset(PRESET), AdjusterSettings(), LONG, Effects(), monitor=cancel_at_second_window)
    assert raised.value is stop
    assert len(calls) == 2  # nothing ran after the raise


def test_run_sweep_with_a_monitor_gives_the_same_bits_in_any_chunks(monkeypatch):
    """Chunks of one configuration, several chunks, and one chunk: the same summaries."""
    data = preset_data(PRESET)
    spec = SweepSpec(vary={"settings.hs_compression_turns": [0, 2, 4], "effects.inertia": [False, True]})
    motion = SineMotion(amplitude_m=0.013, frequency_hz=3.2, steps_per_cycle=300)
    plain = run_sweep(data, AdjusterSettings(), Effects(), motion, spec)
    for chunk_step_solves in (1, 700, 10**9):
        monkeypatch.setattr(sweep, "SWEEP_CHUNK_STEP_SOLVES", chunk_step_solves)
        calls: list[float] = []
        watched = run_sweep(data, AdjusterSettings(), Effects(), motion, spec, monitor=calls.append)
        assert_fractions(calls)
        chunks = -(-6 // max(1, chunk_step_solves // motion.steps))
        assert len(calls) == 1 + chunks  # packing done, then each chunk solved
        for a, b in zip(plain.summaries, watched.summaries, strict=True):
            assert {k: v for k, v in a.items() if k != "solve_time_s"} == {
                k: v for k, v in b.items() if k != "solve_time_s"
            }


def test_run_sweep_monitor_reports_while_packing_many_configurations(monkeypatch):
    monkeypatch.setattr(sweep, "PACK_MONITOR_CONFIGURATIONS", 4)
    spec = SweepSpec(vary={"settings.ls_compression_clicks": list(range(10))})
    calls: list[float] = []
    run_sweep(
        preset_data(PRESET),
        AdjusterSettings(),
        Effects(),
        SineMotion(amplitude_m=0.013, frequency_hz=3.2, steps_per_cycle=100),
        spec,
        monitor=calls.append,
    )
    # 10 configurations packed at 100 step-solves each, then 10 x 100 step-solves in one chunk:
    # packing is half the work, reported after 4, 8 and all 10 configurations.
    assert sweep.PACKING_COST_STEP_SOLVES == 100
    assert calls == [pytest.approx(0.2), pytest.approx(0.4), pytest.approx(0.5), 1.0]


def test_what_the_sweep_monitor_raises_propagates(monkeypatch):
    monkeypatch.setattr(sweep, "SWEEP_CHUNK_STEP_SOLVES", 1)
    stop = Stop("cancelled")
    calls: list[float] = []

    def cancel_after_packing(fraction: float) -> None:
        calls.append(fraction)
        if len(calls) == 2:
            raise stop

    with pytest.raises(Stop) as raised:
        run_sweep(
            preset_data(PRESET),
            AdjusterSettings(),
            Effects(),
            SineMotion(amplitude_m=0.013, frequency_hz=3.2),
            SweepSpec(vary={"settings.hs_compression_turns": [0, 1, 2, 3]}),
            monitor=cancel_after_packing,
        )
    assert raised.value is stop
    assert len(calls) == 2


def test_physics_imports_no_web_sql_or_queue_code():
    """The monitor is a plain callable: the physics package must not reach for the service."""
    import ast
    from pathlib import Path

    banned = ("fastapi", "starlette", "sqlalchemy", "redis", "rq", "app.storage", "app.api", "worker", "app.jobs.queue")
    for path in Path(solver.__file__).parent.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            names = (
                [a.name for a in node.names]
                if isinstance(node, ast.Import)
                else [node.module or ""]
                if isinstance(node, ast.ImportFrom)
                else []
            )
            for name in names:
                assert not any(name == b or name.startswith(b + ".") for b in banned), (path.name, name)


def test_a_monitored_batch_names_the_same_failure_as_an_unmonitored_one(monkeypatch):
    """Guards against the windows changing which failure is reported: row 1 fails at step 5, row 0
    at step 900; without a monitor the first row's failure is named, so with one it must be too."""
    from app.physics import ConvergenceError, MotionArrays, SolverOptions
    from app.physics.packing import pack

    row = pack(load_preset(PRESET), AdjusterSettings(), Effects())
    n = 1000
    t = np.tile(np.arange(n) * 1e-4, (2, 1))
    v = np.full((2, n), 0.1)
    v[0, 900] = np.nan
    v[1, 5] = np.nan
    motion = MotionArrays(t_s=t, x_m=np.zeros((2, n)), v_m_s=v, a_m_s2=np.zeros((2, n)), periodic=False, cycles=1.0)
    rows = np.stack([row, row])
    options = SolverOptions(max_iterations=20)
    with pytest.raises(ConvergenceError) as plain:
        solver.solve_rows(rows, motion, options=options)
    monkeypatch.setattr(solver, "MONITOR_STEP_SOLVES", 200)
    monkeypatch.setattr(solver, "MIN_WINDOW_STEPS", 1)
    calls: list[float] = []
    with pytest.raises(ConvergenceError) as watched:
        solver.solve_rows(rows, motion, options=options, monitor=calls.append)
    assert (plain.value.configuration, plain.value.step) == (0, 900)
    assert str(watched.value) == str(plain.value)
    assert calls == []  # the first window failed (row 1), and nothing was reported after


def test_peak_velocity_diagram_with_a_monitor_gives_the_same_forces(monkeypatch):
    from app.physics import PeakVelocitySeries
    from app.physics.diagrams import peak_velocity_diagram

    damper = load_preset(PRESET)
    series = PeakVelocitySeries(amplitudes_m=[0.013, 0.026], frequencies_hz=[1.6, 3.2], steps_per_cycle=400)
    plain = peak_velocity_diagram(damper, AdjusterSettings(), series, Effects())
    monkeypatch.setattr(solver, "MONITOR_STEP_SOLVES", 300)
    monkeypatch.setattr(solver, "MIN_WINDOW_STEPS", 1)
    calls: list[float] = []
    watched = peak_velocity_diagram(damper, AdjusterSettings(), series, Effects(), monitor=calls.append)
    np.testing.assert_array_equal(plain.compression_force_n, watched.compression_force_n)
    np.testing.assert_array_equal(plain.rebound_force_n, watched.rebound_force_n)
    assert_fractions(calls)
    assert len(calls) == -(-series.tests()[0].steps // 150)  # windows of 300 // 2 rows steps
