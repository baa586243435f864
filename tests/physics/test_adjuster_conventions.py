"""Adjusters as makers count them (issue 14, item 2): ``counts_from``, the click-table high-speed
adjuster, and settings checked against each adjuster's range and end.

A damper described counting from the other end is the same damper: click c from closed is click
N - c from open, turn t from soft is turn T - t from stiff, and a measured table counted from the
other end is the same table read backwards. Those mirrors are exact in floating point for whole
clicks and for turns that are sums of powers of two, so the forces are compared bit for bit.
"""

from __future__ import annotations

import copy
from typing import Any

import numpy as np
import pytest

from app.physics import AdjusterSettings, DamperInputError, Effects, SineMotion, load_preset, parse_damper, simulate
from app.physics.packing import model_positions, pack, preload_n
from app.physics.parameters import check_settings
from app.physics.paths import apply_overrides
from app.physics.presets import preset_data

PRESET = "cane-creek-double-barrel"
DIRECTIONS = ("compression", "rebound")
CLICKS = 24  # the preset's needle range (thesis 5.2)
TURNS = 4.0  # the preset's thread range (thesis 5.2)
# 0.26 m/s peak in 160 steps: through the bleed, over the knee and onto the valve each way.
MOTION = SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=1, steps_per_cycle=160)


def _data() -> dict[str, Any]:
    return copy.deepcopy(preset_data(PRESET))


def _counting(low: str, high: str) -> dict[str, Any]:
    data = _data()
    for direction in DIRECTIONS:
        data["valves"][direction]["low_speed_adjuster"]["counts_from"] = low
        data["valves"][direction]["high_speed_adjuster"]["counts_from"] = high
    return data


def _with_adjusters(low: dict[str, Any] | None = None, high: dict[str, Any] | None = None) -> dict[str, Any]:
    data = _data()
    for direction in DIRECTIONS:
        if low is not None:
            data["valves"][direction]["low_speed_adjuster"] = copy.deepcopy(low)
        if high is not None:
            data["valves"][direction]["high_speed_adjuster"] = copy.deepcopy(high)
    return data


def _forces(damper, settings: AdjusterSettings) -> np.ndarray:
    return simulate(damper, settings, MOTION, Effects()).arrays["force_n"]


# --- the default convention is today's -------------------------------------------------------


def test_the_preset_states_the_thesis_convention_and_says_where_it_comes_from():
    damper = load_preset(PRESET)
    for direction in DIRECTIONS:
        circuit = getattr(damper.valves, direction)
        assert circuit.low_speed_adjuster.counts_from == "closed"
        assert circuit.high_speed_adjuster.counts_from == "soft"
        assert "full stiff" in damper.provenance[f"valves.{direction}.low_speed_adjuster.counts_from"]
        assert "least preload" in damper.provenance[f"valves.{direction}.high_speed_adjuster.counts_from"]
    shown = damper.model_dump(mode="json")  # what `damper show` prints
    assert shown["valves"]["compression"]["low_speed_adjuster"]["counts_from"] == "closed"
    assert shown["valves"]["rebound"]["high_speed_adjuster"]["counts_from"] == "soft"


def test_a_damper_saved_before_counts_from_existed_is_the_same_damper_bit_for_bit():
    """Guards the rule that every existing damper and result stays as it was: a damper JSON
    without ``counts_from`` (every saved one) reads as closed / soft and packs and solves to the
    very same bits as the preset stating them."""
    old = _data()
    for direction in DIRECTIONS:
        del old["valves"][direction]["low_speed_adjuster"]["counts_from"]
        del old["valves"][direction]["high_speed_adjuster"]["counts_from"]
    old_damper, preset = parse_damper(old), load_preset(PRESET)
    assert old_damper == preset
    settings = AdjusterSettings(ls_compression_clicks=5, hs_compression_turns=1.3, ls_rebound_clicks=19)
    assert np.array_equal(pack(old_damper, settings, Effects()), pack(preset, settings, Effects()))
    assert np.array_equal(_forces(old_damper, settings), _forces(preset, settings))


def test_the_thesis_convention_converts_nothing():
    damper = load_preset(PRESET)
    settings = AdjusterSettings(ls_compression_clicks=7, hs_compression_turns=2.7, ls_rebound_clicks=0)
    assert model_positions(damper, settings, "compression") == (7, 2.7)
    assert model_positions(damper, settings, "rebound") == (0, 2.0)


# --- the same damper counted from the other end ----------------------------------------------


@pytest.mark.parametrize("clicks", range(CLICKS + 1))
def test_needle_click_c_from_closed_packs_as_click_n_minus_c_from_open(clicks):
    closed, opened = load_preset(PRESET), parse_damper(_counting("open", "soft"))
    row = pack(closed, AdjusterSettings(ls_compression_clicks=clicks, ls_rebound_clicks=clicks), Effects())
    mirrored = AdjusterSettings(ls_compression_clicks=CLICKS - clicks, ls_rebound_clicks=CLICKS - clicks)
    assert np.array_equal(row, pack(opened, mirrored, Effects()))


@pytest.mark.parametrize(
    ("clicks", "turns"),
    [(0, 0.0), (3, 0.5), (12, 2.0), (20, 3.25), (24, 4.0)],
)
def test_the_same_damper_counted_from_the_other_ends_gives_identical_forces(clicks, turns):
    """Both adjusters of both directions mirrored at once; compression and rebound at different
    settings so that a swap of directions would show."""
    thesis = load_preset(PRESET)
    other = parse_damper(_counting("open", "stiff"))
    settings = AdjusterSettings(
        ls_compression_clicks=clicks,
        hs_compression_turns=turns,
        ls_rebound_clicks=CLICKS - clicks,
        hs_rebound_turns=1.5,
    )
    mirrored = AdjusterSettings(
        ls_compression_clicks=CLICKS - clicks,
        hs_compression_turns=TURNS - turns,
        ls_rebound_clicks=clicks,
        hs_rebound_turns=TURNS - 1.5,
    )
    assert np.array_equal(_forces(thesis, settings), _forces(other, mirrored))


def test_counting_from_open_makes_click_0_the_softest():
    """The maker's click 0 of an adjuster counting from open is the largest bleed, and forces fall
    as the needle's counted clicks fall; the thesis's click 0 is the smallest."""
    opened = parse_damper(_counting("open", "stiff"))
    soft = AdjusterSettings(ls_compression_clicks=0, hs_compression_turns=TURNS)
    stiff = AdjusterSettings(ls_compression_clicks=CLICKS, hs_compression_turns=0.0)
    comp = opened.valves.compression
    assert comp.low_speed_adjuster.area_m2(model_positions(opened, soft, "compression")[0]) == pytest.approx(
        load_preset(PRESET).valves.compression.low_speed_adjuster.area_m2(CLICKS), rel=0.0
    )
    assert preload_n(opened, stiff, "compression") == 18.0 + 20_000.0 * 0.75e-3 * TURNS  # thesis 6.1.3 numbers
    assert preload_n(opened, soft, "compression") == 18.0
    assert _forces(opened, soft).max() < _forces(opened, stiff).max()


def test_a_bleed_table_counted_from_open_is_the_same_table_read_backwards():
    areas = [1e-7, 2e-7, 2e-7, 5e-7, 9e-7]
    closed = parse_damper(_with_adjusters(low={"kind": "table", "areas_m2": areas}))
    opened = parse_damper(_with_adjusters(low={"kind": "table", "areas_m2": areas[::-1], "counts_from": "open"}))
    top = len(areas) - 1
    for clicks in range(top + 1):
        at = AdjusterSettings(ls_compression_clicks=clicks, ls_rebound_clicks=top - clicks)
        mirrored = AdjusterSettings(ls_compression_clicks=top - clicks, ls_rebound_clicks=clicks)
        assert np.array_equal(pack(closed, at, Effects()), pack(opened, mirrored, Effects()))


def test_a_turns_table_counted_from_stiff_is_the_same_table_mirrored():
    soft = {"kind": "table", "turns": [0.0, 1.0, 3.0], "preloads_n": [10.0, 30.0, 50.0]}
    stiff = {"kind": "table", "turns": [0.0, 2.0, 3.0], "preloads_n": [50.0, 30.0, 10.0], "counts_from": "stiff"}
    a, b = parse_damper(_with_adjusters(high=soft)), parse_damper(_with_adjusters(high=stiff))
    for turns in (0.0, 0.5, 1.0, 2.25, 3.0):
        at, mirrored = AdjusterSettings(hs_compression_turns=turns), AdjusterSettings(hs_compression_turns=3.0 - turns)
        assert preload_n(a, at, "compression") == preload_n(b, mirrored, "compression")
    assert preload_n(b, AdjusterSettings(hs_compression_turns=0.0), "compression") == 50.0


# --- the click table ---------------------------------------------------------------------------


CLICK_TABLE = {"kind": "click_table", "preloads_n": [20.0, 35.0, 35.0, 60.0]}


def test_the_click_table_gives_its_measured_preloads_and_interpolates_between_them():
    damper = parse_damper(_with_adjusters(high=CLICK_TABLE))
    table = damper.valves.compression.high_speed_adjuster
    assert table.max_turns == 3.0
    expected = {0.0: 20.0, 1.0: 35.0, 1.5: 35.0, 2.0: 35.0, 2.5: 47.5, 3.0: 60.0, 0.25: 23.75}
    for position, preload in expected.items():
        assert preload_n(damper, AdjusterSettings(hs_compression_turns=position), "compression") == preload
    # A measured preload does not depend on the spring rate (which still sets the lift).
    assert table.preload_n(1.0, 1e9) == table.preload_n(1.0, 1.0) == 35.0


def test_the_click_table_counted_from_stiff_reads_backwards():
    soft = parse_damper(_with_adjusters(high=CLICK_TABLE))
    stiff = parse_damper(
        _with_adjusters(high={**CLICK_TABLE, "preloads_n": CLICK_TABLE["preloads_n"][::-1], "counts_from": "stiff"})
    )
    for position in (0.0, 0.5, 1.0, 2.5, 3.0):
        at, mirrored = AdjusterSettings(hs_rebound_turns=position), AdjusterSettings(hs_rebound_turns=3.0 - position)
        assert np.array_equal(pack(soft, at, Effects()), pack(stiff, mirrored, Effects()))


def test_a_click_table_drives_the_solve_as_its_preload_says():
    """A click table equal at every whole turn to the thread's preload is the thread adjuster."""
    thread = load_preset(PRESET)
    data = _data()
    for direction in DIRECTIONS:
        screw = data["valves"][direction]["high_speed_adjuster"]
        # thesis 6.1.3: the base preload and 20 N/mm over 0.75 mm, 15 N a turn
        table = [screw["base_preload_n"] + 20_000.0 * 0.75e-3 * t for t in range(5)]
        data["valves"][direction]["high_speed_adjuster"] = {"kind": "click_table", "preloads_n": table}
    clicked = parse_damper(data)
    for turns in (0.0, 1.0, 3.0):
        settings = AdjusterSettings(hs_compression_turns=turns, hs_rebound_turns=4.0 - turns)
        assert np.array_equal(_forces(thread, settings), _forces(clicked, settings))


@pytest.mark.parametrize(
    ("adjuster", "field", "value", "words"),
    [
        ({"kind": "click_table", "preloads_n": [20.0, 35.0, 30.0, 60.0]}, "preloads_n.2", 30.0, "fall"),
        (
            {"kind": "click_table", "preloads_n": [60.0, 35.0, 40.0, 20.0], "counts_from": "stiff"},
            "preloads_n.2",
            40.0,
            "rise with clicks from stiff",
        ),
        ({"kind": "click_table", "preloads_n": [20.0]}, "preloads_n", [20.0], "at least 2"),
        ({"kind": "click_table", "preloads_n": [20.0, -1.0]}, "preloads_n.1", -1.0, "greater than or equal to 0"),
        (
            {"kind": "thread", "base_preload_n": 1.0, "thread_pitch_m": 1e-3, "max_turns": 3.0, "counts_from": "hard"},
            "counts_from",
            "hard",
            "'soft' or 'stiff'",
        ),
    ],
)
def test_a_bad_high_speed_adjuster_is_refused_naming_the_index(adjuster, field, value, words):
    data = _data()
    data["valves"]["rebound"]["high_speed_adjuster"] = adjuster
    with pytest.raises(DamperInputError) as error:
        parse_damper(data)
    assert error.value.field == f"valves.rebound.high_speed_adjuster.{field}"
    assert error.value.value == value and words in error.value.constraint


def test_a_bleed_table_counted_from_open_must_not_close_toward_open():
    data = _with_adjusters(low={"kind": "table", "areas_m2": [4e-7, 3e-7, 3.5e-7], "counts_from": "open"})
    with pytest.raises(DamperInputError) as error:
        parse_damper(data)
    assert error.value.field == "valves.compression.low_speed_adjuster.areas_m2.2" and error.value.value == 3.5e-7
    assert "rise with clicks from open" in error.value.constraint
    # The same numbers counted from closed are a falling table, refused at the same index.
    del data["valves"]["compression"]["low_speed_adjuster"]["counts_from"]
    data["valves"]["compression"]["low_speed_adjuster"]["areas_m2"] = [3e-7, 4e-7, 3.5e-7]
    with pytest.raises(DamperInputError) as error:
        parse_damper(data)
    assert error.value.field == "valves.compression.low_speed_adjuster.areas_m2.2"


def test_a_low_speed_end_other_than_closed_or_open_is_refused():
    data = _data()
    data["valves"]["compression"]["low_speed_adjuster"]["counts_from"] = "stiff"
    with pytest.raises(DamperInputError) as error:
        parse_damper(data)
    assert error.value.field == "valves.compression.low_speed_adjuster.counts_from"
    assert "'closed' or 'open'" in error.value.constraint


# --- settings out of range name the field, the range and the end ---------------------------------


@pytest.mark.parametrize(
    ("data", "settings", "field", "words"),
    [
        (
            _data(),
            {"ls_rebound_clicks": 25},
            "settings.ls_rebound_clicks",
            ["0 and 24 clicks", "from closed", "full stiff"],
        ),
        (
            _counting("open", "soft"),
            {"ls_compression_clicks": 30},
            "settings.ls_compression_clicks",
            ["0 and 24 clicks", "from open", "full soft"],
        ),
        (_data(), {"hs_compression_turns": 4.5}, "settings.hs_compression_turns", ["0 and 4 turns", "full soft"]),
        (
            _counting("closed", "stiff"),
            {"hs_rebound_turns": 4.25},
            "settings.hs_rebound_turns",
            ["0 and 4 turns", "from full stiff", "most preload"],
        ),
        (
            _with_adjusters(high=CLICK_TABLE),
            {"hs_compression_turns": 3.5},
            "settings.hs_compression_turns",
            ["0 and 3 clicks", "full soft"],
        ),
    ],
)
def test_a_setting_beyond_its_adjuster_names_the_field_range_and_end(data, settings, field, words):
    damper = parse_damper(data)
    with pytest.raises(DamperInputError) as error:
        pack(damper, AdjusterSettings(**settings), Effects())
    assert error.value.field == field
    assert all(word in error.value.constraint for word in words), error.value.constraint


def test_the_ends_of_the_range_are_accepted_either_way():
    for data in (_data(), _counting("open", "stiff")):
        damper = parse_damper(data)
        for clicks, turns in ((0, 0.0), (CLICKS, TURNS)):
            check_settings(damper, AdjusterSettings(ls_compression_clicks=clicks, hs_rebound_turns=turns))


# --- the dotted-path routes (sweeps, CLI --set, setup-sheet override columns) -----------------------


def test_counts_from_is_an_override_path_and_the_settings_follow_it():
    data = _data()
    overrides = {
        "valves.compression.low_speed_adjuster.counts_from": "open",
        "valves.compression.high_speed_adjuster.counts_from": "stiff",
        "settings.ls_compression_clicks": 20,
        "settings.hs_compression_turns": 3.0,
    }
    damper, settings, effects = apply_overrides(data, AdjusterSettings(), Effects(), overrides)
    assert model_positions(damper, settings, "compression") == (4, 1.0)
    thesis = AdjusterSettings(ls_compression_clicks=4, hs_compression_turns=1.0)
    assert np.array_equal(pack(damper, settings, effects), pack(load_preset(PRESET), thesis, Effects()))
    with pytest.raises(DamperInputError) as error:
        apply_overrides(data, AdjusterSettings(), Effects(), {"valves.compression.low_speed_adjuster.counts_from": 0})
    assert error.value.field == "valves.compression.low_speed_adjuster.counts_from"
