"""Dotted override paths and batched sweeps (one compiled solve for every configuration)."""

from __future__ import annotations

import csv
import io
import itertools

import numpy as np
import pytest

from app.physics import AdjusterSettings, DamperInputError, Effects, SineMotion, preset_data, simulate
from app.physics.paths import (
    apply_overrides,
    leaf_paths,
    parse_value,
    set_path,
    split_overrides,
)
from app.physics.sweep import SweepSpec, expand, parse_sweep_spec, run_sweep

TWIN_TUBE = "cane-creek-double-barrel"
MOTION = SineMotion(amplitude_m=0.013, frequency_hz=3.2, steps_per_cycle=200)


@pytest.fixture
def twin_tube_data() -> dict:
    return preset_data(TWIN_TUBE)


def sweep(data: dict, vary: dict, mode: str = "grid", **kwargs):
    return run_sweep(data, AdjusterSettings(), Effects(), MOTION, SweepSpec(vary=vary, mode=mode), **kwargs)


# ---------------------------------------------------------------- paths


def test_set_path_replaces_one_leaf_of_a_copy(twin_tube_data):
    updated = set_path(twin_tube_data, "valves.compression.orifice_area_m2", 5e-6)
    assert updated["valves"]["compression"]["orifice_area_m2"] == 5e-6
    assert twin_tube_data["valves"]["compression"]["orifice_area_m2"] != 5e-6  # input untouched
    assert updated["valves"]["rebound"] == twin_tube_data["valves"]["rebound"]


def test_set_path_indexes_list_items(twin_tube_data):
    twin_tube_data["valves"]["compression"]["low_speed_adjuster"] = {
        "kind": "table",
        "areas_m2": [1e-7, 2e-7, 3e-7, 4e-7],
    }
    updated = set_path(twin_tube_data, "valves.compression.low_speed_adjuster.areas_m2.3", 9e-7)
    assert updated["valves"]["compression"]["low_speed_adjuster"]["areas_m2"] == [1e-7, 2e-7, 3e-7, 9e-7]


def test_set_path_reaches_keys_that_contain_dots(twin_tube_data):
    updated = set_path(twin_tube_data, "provenance.passage.model", "measured")
    assert updated["provenance"]["passage.model"] == "measured"


def test_set_path_refuses_unknown_paths_with_the_closest(twin_tube_data):
    with pytest.raises(DamperInputError) as error:
        set_path(twin_tube_data, "gas.charge_presure_pa_gauge", 5e5)
    assert error.value.field == "gas.charge_presure_pa_gauge"
    assert error.value.value == 5e5
    assert error.value.constraint == "unknown parameter path; did you mean 'gas.charge_pressure_pa_gauge'?"


def test_set_path_refuses_new_keys_and_groups(twin_tube_data):
    with pytest.raises(DamperInputError, match="unknown parameter path"):
        set_path(twin_tube_data, "gas.colour", "red")
    with pytest.raises(DamperInputError, match="is a group"):
        set_path(twin_tube_data, "gas", {})


def test_leaf_paths_list_every_leaf_once(twin_tube_data):
    paths = leaf_paths(twin_tube_data)
    assert "valves.compression.orifice_area_m2" in paths
    assert "gas.length_m" in paths or "gas.volume_m3" in paths
    assert "valves" not in paths and "valves.compression" not in paths
    assert len(paths) == len(set(paths))


def test_leaf_paths_of_a_small_document():
    assert leaf_paths({"a": 1, "b": {"c": [2, {"d": None}]}}) == ["a", "b.c.0", "b.c.1.d"]


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("40000", 40000),
        ("1.5e-6", 1.5e-6),
        ("-1", -1),
        ("true", True),
        ("false", False),
        ("null", None),
        ("annulus", "annulus"),
        ("twin_tube", "twin_tube"),
        ("NaN", "NaN"),
        ("", ""),
    ],
)
def test_parse_value_reads_json_literals_else_text(text, value):
    assert parse_value(text) == value
    assert type(parse_value(text)) is type(value)


def test_split_overrides_by_prefix():
    damper, settings, effects = split_overrides(
        {"passage.model": "annulus", "settings.hs_rebound_turns": 1.5, "effects.inertia": False}
    )
    assert damper == {"passage.model": "annulus"}
    assert settings == {"hs_rebound_turns": 1.5}
    assert effects == {"inertia": False}


def test_split_overrides_refuses_unknown_settings_with_the_closest():
    with pytest.raises(DamperInputError, match=r"did you mean 'settings.hs_rebound_turns'") as error:
        split_overrides({"settings.hs_rebound_turn": 1.0})
    assert error.value.field == "settings.hs_rebound_turn"


def test_apply_overrides_validates_all_three(twin_tube_data):
    damper, settings, effects = apply_overrides(
        twin_tube_data,
        AdjusterSettings(),
        Effects(),
        {"gas.charge_pressure_pa_gauge": 3e5, "settings.ls_rebound_clicks": 4, "effects.viscous": False},
    )
    assert damper.gas.charge_pressure_pa_gauge == 3e5
    assert settings == AdjusterSettings(ls_rebound_clicks=4)
    assert effects == Effects(viscous=False, inertia=True)


@pytest.mark.parametrize(
    ("overrides", "field"),
    [
        ({"passage.model": "pipe"}, "passage.model"),
        ({"settings.hs_compression_turns": -1}, "settings.hs_compression_turns"),
        ({"effects.inertia": "sometimes"}, "effects.inertia"),
    ],
)
def test_apply_overrides_names_the_rejected_field(twin_tube_data, overrides, field):
    with pytest.raises(DamperInputError) as error:
        apply_overrides(twin_tube_data, AdjusterSettings(), Effects(), overrides)
    assert error.value.field == field


# ---------------------------------------------------------------- expansion


def test_grid_is_the_cartesian_product_in_the_order_given():
    spec = SweepSpec(vary={"a": [1, 2], "b": ["x", "y", "z"]})
    assert expand(spec) == [
        {"a": 1, "b": "x"},
        {"a": 1, "b": "y"},
        {"a": 1, "b": "z"},
        {"a": 2, "b": "x"},
        {"a": 2, "b": "y"},
        {"a": 2, "b": "z"},
    ]


def test_one_at_a_time_varies_each_path_alone():
    spec = SweepSpec(vary={"a": [1, 2], "b": ["x", "y", "z"]}, mode="one-at-a-time")
    assert expand(spec) == [{"a": 1}, {"a": 2}, {"b": "x"}, {"b": "y"}, {"b": "z"}]


def test_sweep_spec_refuses_empty_value_lists():
    with pytest.raises(DamperInputError) as error:
        parse_sweep_spec({"vary": {"a": []}})
    assert error.value.field == "sweep.vary.a"


# ---------------------------------------------------------------- run_sweep


def test_grid_sweep_gives_one_summary_per_configuration(twin_tube_data):
    result = sweep(twin_tube_data, {"passage.model": ["thesis", "annulus"], "settings.hs_compression_turns": [0, 2, 4]})
    assert result.paths == ["passage.model", "settings.hs_compression_turns"]
    assert len(result.summaries) == 6
    rows = result.rows()
    assert list(rows[0])[:3] == ["passage.model", "settings.hs_compression_turns", "peak_compression_force_n"]
    assert rows[4]["passage.model"] == "annulus" and rows[4]["settings.hs_compression_turns"] == 2


def test_one_at_a_time_rows_leave_unvaried_paths_empty(twin_tube_data):
    result = sweep(
        twin_tube_data,
        {"effects.inertia": [True, False], "valves.rebound.max_lift_m": [1e-3, 2e-3, 3e-3]},
        mode="one-at-a-time",
    )
    rows = result.rows()
    assert len(rows) == 5
    assert [row["effects.inertia"] for row in rows] == [True, False, None, None, None]
    assert [row["valves.rebound.max_lift_m"] for row in rows] == [None, None, 1e-3, 2e-3, 3e-3]


def test_batched_sweep_equals_single_solves(twin_tube_data):
    """Twin tube and monotube, with and without inertia, in one batch: each row as its own solve."""
    vary = {
        "architecture": ["twin_tube", "monotube"],
        "effects.inertia": [True, False],
        "settings.ls_compression_clicks": [4, 20],
    }
    result = sweep(twin_tube_data, vary)
    assert len(result.summaries) == 8
    for overrides, summary in zip(result.configurations, result.summaries, strict=True):
        damper, settings, effects = apply_overrides(twin_tube_data, AdjusterSettings(), Effects(), overrides)
        single = simulate(damper, settings, MOTION, effects).summary
        for key in (
            "peak_compression_force_n",
            "peak_rebound_force_n",
            "energy_per_cycle_j",
            "knee_velocity_compression_m_s",
        ):
            assert summary[key] == pytest.approx(single[key], rel=1e-9), (overrides, key)


def test_more_high_speed_compression_turns_raise_the_knee_velocity(twin_tube_data):
    result = sweep(twin_tube_data, {"settings.hs_compression_turns": [0.0, 1.0, 2.0, 3.0, 4.0]})
    knees_m_s = [summary["knee_velocity_compression_m_s"] for summary in result.summaries]
    assert all(lower < higher for lower, higher in itertools.pairwise(knees_m_s))
    rebound_knees_m_s = {summary["knee_velocity_rebound_m_s"] for summary in result.summaries}
    assert len(rebound_knees_m_s) == 1  # the rebound adjuster was not touched


def test_sweep_csv_has_a_header_and_one_line_per_configuration(twin_tube_data):
    result = sweep(twin_tube_data, {"effects.viscous": [True, False]})
    buffer = io.StringIO()
    result.to_csv(buffer)
    table = list(csv.reader(io.StringIO(buffer.getvalue())))
    assert table[0] == list(result.rows()[0])
    assert [line[0] for line in table[1:]] == ["1", "0"]
    column = table[0].index("peak_compression_force_n")
    assert [float(line[column]) for line in table[1:]] == [s["peak_compression_force_n"] for s in result.summaries]


def test_invalid_configuration_is_named_with_its_field(twin_tube_data):
    with pytest.raises(DamperInputError) as error:
        sweep(twin_tube_data, {"valves.compression.orifice_area_m2": [1e-5, 2e-5, -1.0]})
    assert error.value.field == "configuration 2: valves.compression.orifice_area_m2"
    assert error.value.value == -1.0


def test_out_of_range_setting_is_named_with_its_configuration(twin_tube_data):
    with pytest.raises(DamperInputError) as error:
        sweep(twin_tube_data, {"settings.ls_rebound_clicks": [0, 30]})
    assert error.value.field == "configuration 1: settings.ls_rebound_clicks"


def test_travel_is_checked_against_each_configurations_stroke(twin_tube_data):
    with pytest.raises(DamperInputError) as error:
        sweep(twin_tube_data, {"stroke_m": [0.057, 0.024]})
    assert error.value.field == "configuration 1: motion.amplitude_m"


def test_unknown_vary_path_is_refused_before_solving(twin_tube_data):
    with pytest.raises(DamperInputError, match=r"did you mean 'valves.rebound.max_lift_m'") as error:
        sweep(twin_tube_data, {"valves.rebound.max_lift": [1e-3]})
    assert error.value.field == "valves.rebound.max_lift"


def test_too_many_configurations_are_refused(twin_tube_data):
    with pytest.raises(DamperInputError) as error:
        sweep(
            twin_tube_data, {"stroke_m": [0.05, 0.06], "valves.rebound.max_lift_m": [1e-3, 2e-3]}, max_configurations=3
        )
    assert (error.value.field, error.value.value) == ("sweep.vary", 4)


def test_packed_sweep_rows_equal_packing_each_configuration_alone():
    """The sweep packs the settings-independent part of a row once per damper and effects and
    copies it; the rows must be those of `pack` on each configuration by itself."""
    from app.physics.packing import pack
    from app.physics.paths import apply_overrides
    from app.physics.sweep import expand, pack_configurations, parse_sweep_spec

    spec = parse_sweep_spec(
        {
            "vary": {
                "settings.ls_compression_clicks": [0, 5, 24],
                "effects.inertia": [True, False],
                "valves.rebound.spring_stiffness_n_m": [30_000.0, 50_000.0],
            },
            "mode": "grid",
        }
    )
    configurations = expand(spec)
    data = preset_data("cane-creek-double-barrel")
    arrays = SineMotion(amplitude_m=0.01, frequency_hz=1.0, steps_per_cycle=50).sample()
    rows = pack_configurations(data, AdjusterSettings(), Effects(), configurations, arrays)
    alone = [pack(*apply_overrides(data, AdjusterSettings(), Effects(), c)) for c in configurations]
    assert len(configurations) == 12
    np.testing.assert_array_equal(rows, np.array(alone))


# ---------------------------------------------------------------- bit-identical whatever the split


def _without_time(summary: dict) -> dict:
    return {k: v for k, v in summary.items() if k != "solve_time_s"}


@pytest.fixture
def two_threads():
    """numba's thread count set back to what it was after the test."""
    import numba

    if numba.config.NUMBA_NUM_THREADS < 2:
        pytest.skip("numba has a single thread here")
    before = numba.get_num_threads()
    yield numba.set_num_threads
    numba.set_num_threads(before)


# 9,000 steps: three time blocks of a quasi-static row (solver.TIME_BLOCK_STEPS = 4096).
LONG_MOTION = SineMotion(amplitude_m=0.013, frequency_hz=3.2, steps_per_cycle=9000)
FEW = {"settings.hs_compression_turns": [0, 2], "settings.ls_rebound_clicks": [6]}


@pytest.mark.parametrize("inertia", [False, True])
@pytest.mark.parametrize("motion", [MOTION, LONG_MOTION], ids=["200 steps", "9000 steps"])
def test_a_sweep_of_few_configurations_is_bit_identical_on_1_and_2_threads(
    twin_tube_data, two_threads, inertia, motion
):
    """Guards against the split of the work following the thread count: quasi-static rows of a
    small batch were cut into ceil(2 x threads / N) time chunks, each started cold and summed, so
    energy, mean power and mean iterations differed between 1 and 2 threads."""
    spec = SweepSpec(vary=FEW)
    results = []
    for threads in (1, 2):
        two_threads(threads)
        results.append(run_sweep(twin_tube_data, AdjusterSettings(), Effects(inertia=inertia), motion, spec))
    assert len(results[0].summaries) == 2
    for one, two in zip(*(r.summaries for r in results), strict=True):
        assert _without_time(one) == _without_time(two)


@pytest.mark.parametrize("inertia", [False, True])
def test_a_sweep_solved_in_chunks_equals_the_sweep_solved_whole(twin_tube_data, monkeypatch, inertia):
    """Guards against a configuration's result depending on the rows beside it in its batch."""
    from app.physics import sweep as sweep_module

    spec = SweepSpec(vary={"settings.hs_compression_turns": [0, 1, 2, 3, 4], "settings.ls_compression_clicks": [0, 12]})
    effects = Effects(inertia=inertia)
    whole = run_sweep(twin_tube_data, AdjusterSettings(), effects, LONG_MOTION, spec)
    monkeypatch.setattr(sweep_module, "SWEEP_CHUNK_STEP_SOLVES", 3 * LONG_MOTION.steps)  # chunks of 3 rows
    chunked = run_sweep(twin_tube_data, AdjusterSettings(), effects, LONG_MOTION, spec)
    parts = [
        run_sweep(twin_tube_data, AdjusterSettings(), effects, LONG_MOTION, spec, indices=slice(a, a + 4))
        for a in range(0, 10, 4)
    ]  # a worker's chunks
    from_parts = [summary for part in parts for summary in part.summaries]
    assert len(from_parts) == 10
    for a, b, c in zip(whole.summaries, chunked.summaries, from_parts, strict=True):
        assert _without_time(a) == _without_time(b) == _without_time(c)


@pytest.mark.parametrize("inertia", [False, True])
@pytest.mark.parametrize("motion", [MOTION, LONG_MOTION], ids=["200 steps", "9000 steps"])
def test_a_lone_simulate_equals_its_sweep_row_bit_for_bit(twin_tube_data, two_threads, inertia, motion):
    """Guards against a lone solve taking another code path than a sweep's row: the sweep-run
    arrays the API solves again must be the worker's, whatever either's thread count."""
    two_threads(2)
    result = run_sweep(twin_tube_data, AdjusterSettings(), Effects(inertia=inertia), motion, SweepSpec(vary=FEW))
    for threads, parallel in ((1, True), (2, True), (2, False)):
        two_threads(threads)
        for overrides, row in zip(result.configurations, result.summaries, strict=True):
            damper, settings, effects = apply_overrides(
                twin_tube_data, AdjusterSettings(), Effects(inertia=inertia), overrides
            )
            lone = simulate(damper, settings, motion, effects, parallel=parallel).summary
            assert _without_time(row) == {k: lone[k] for k in _without_time(row)}, (threads, parallel, overrides)


def test_time_blocks_depend_on_the_motion_alone(twin_tube_data, two_threads, monkeypatch):
    """Many short blocks (64 steps) shared over 1 or 2 threads, and solved serially: the same
    per-step arrays. Guards against a block's warm start or its fold into the summary following
    the thread that solved it."""
    from app.physics import load_preset, solver

    monkeypatch.setattr(solver, "TIME_BLOCK_STEPS", 64)
    damper = load_preset(TWIN_TUBE)
    results = []
    for threads, parallel in ((1, True), (2, True), (2, False)):
        two_threads(threads)
        results.append(simulate(damper, AdjusterSettings(), LONG_MOTION, Effects(inertia=False), parallel=parallel))
    for other in results[1:]:
        for name, values in results[0].arrays.items():
            np.testing.assert_array_equal(values, other.arrays[name], err_msg=name)
        assert _without_time(results[0].summary) == _without_time(other.summary)
