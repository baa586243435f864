"""The Adams/Car damper property file (`app.exports.adams`), read back by the tests' own TeimOrbit
reader (`tests/exports/teimorbit.py`) and compared with the physics solved here, not with what
the writer meant to write."""

from __future__ import annotations

import io
import math

import numpy as np
import pytest

from app.exports import (
    ExportError,
    ExportLimitExceeded,
    ExportLimits,
    characteristic_from_diagrams,
    solve_characteristic,
)
from app.exports import characteristic as characteristic_module
from app.exports.adams import SIGNIFICANT_DIGITS, write_dpr
from app.physics import AdjusterSettings, DamperInputError, Effects, PeakVelocitySeries, SineMotion, simulate
from app.physics.diagrams import peak_velocity_diagram

from .teimorbit import TeimOrbitSyntaxError, parse, si_factors

VELOCITIES_M_S = [0.3, 0.025, 0.1, 0.05, 1.0]  # out of order on purpose: the file is sorted
SETTINGS = [AdjusterSettings(), AdjusterSettings(ls_compression_clicks=4, hs_rebound_turns=3.5)]
AMPLITUDE_M = 0.013


@pytest.fixture(scope="module")
def characteristic(twin_tube):
    return solve_characteristic(
        twin_tube,
        SETTINGS,
        VELOCITIES_M_S,
        damper_source="preset cane-creek-double-barrel",
        model_version="test-version",
        amplitude_m=AMPLITUDE_M,
        steps_per_cycle=200,
    )


@pytest.fixture(scope="module")
def diagrams(twin_tube):
    """The physics' own peak-velocity diagrams of the same tests, in increasing velocity."""
    v = np.sort(VELOCITIES_M_S)
    series = PeakVelocitySeries(
        amplitudes_m=[AMPLITUDE_M] * v.size, frequencies_hz=list(v / (2 * math.pi * AMPLITUDE_M)), steps_per_cycle=200
    )
    return [peak_velocity_diagram(twin_tube, settings, series, Effects()) for settings in SETTINGS]


def dpr(characteristic, **units) -> str:
    buffer = io.StringIO()
    write_dpr(characteristic, buffer, **units)
    return buffer.getvalue()


def physics_sign(parsed) -> int:
    """+1 where the file's velocity is the physics' (compression positive), -1 where it is the
    damper's rate of change of length (extension positive), read from the file itself."""
    return {"compression": 1, "extension": -1}[parsed.block("MODEL").parameters["POSITIVE_VELOCITY"]]


def half_last_digit(value: float) -> float:
    """Half a unit in the last of SIGNIFICANT_DIGITS significant digits of ``value``: the most an
    honest rounding to that precision can move it."""
    if value == 0:
        return 0.0
    return 0.5 * 10.0 ** (math.floor(math.log10(abs(value))) - (SIGNIFICANT_DIGITS - 1))


def assert_printed(file_values, expected_si, per_file_unit: float) -> None:
    """The file's numbers are the SI values in the file's unit, to the precision printed."""
    for got, want in zip(file_values, expected_si, strict=True):
        want_in_file = want / per_file_unit
        assert abs(got - want_in_file) <= half_last_digit(want_in_file) * (1 + 1e-9), (got, want_in_file)


@pytest.mark.parametrize(
    "units",
    [
        {},
        {"length_unit": "meter", "force_unit": "pound_force"},
        {"length_unit": "inch", "force_unit": "kg_force", "positive_velocity": "compression"},
    ],
)
def test_every_curve_reads_back_as_the_physics_diagram_through_the_declared_units(characteristic, diagrams, units):
    parsed = parse(dpr(characteristic, **units))
    per_velocity, per_force = si_factors(parsed.block("UNITS"))
    curves = parsed.all("CURVE")
    assert len(curves) == len(SETTINGS)
    for curve, pvp in zip(curves, diagrams, strict=True):
        table = curve.table()
        assert table.labels == ["vel", "force"]
        v, force = np.array(table.column("vel")), np.array(table.column("force"))
        expected_v = np.concatenate([-pvp.peak_velocity_m_s[::-1], [0.0], pvp.peak_velocity_m_s])
        expected_f = np.concatenate([pvp.rebound_force_n[::-1], [0.0], pvp.compression_force_n])
        if physics_sign(parsed) < 0:  # rebound first in the physics' order is the file's last row
            expected_v, expected_f = -expected_v[::-1], -expected_f[::-1]
        assert_printed(v, expected_v, per_velocity)
        assert_printed(force, expected_f, per_force)


def test_the_default_file_is_in_millimetres_newtons_and_seconds(characteristic, diagrams):
    parsed = parse(dpr(characteristic))
    units = parsed.block("UNITS").parameters
    assert {k: units[k] for k in ("LENGTH", "FORCE", "TIME")} == {"LENGTH": "mm", "FORCE": "newton", "TIME": "second"}
    assert {"ANGLE", "MASS"} <= set(units)
    fastest = parsed.all("CURVE")[0].table().rows[-1]
    assert fastest[0] == pytest.approx(1000.0 * diagrams[0].peak_velocity_m_s[-1], rel=1e-7)  # mm/s


def test_header_names_the_file_type_and_the_damper(characteristic):
    parsed = parse(dpr(characteristic))
    header = parsed.block("MDI_HEADER")
    assert header.parameters == {"FILE_TYPE": "dpr", "FILE_VERSION": 4.0, "FILE_FORMAT": "ASCII"}
    comments = header.sub_block("COMMENTS").table().column("comment_string")
    assert any("Cane Creek Double Barrel" in line for line in comments)
    model = parsed.block("MODEL").parameters
    assert model["DAMPER_SOURCE"] == "preset cane-creek-double-barrel"
    assert model["MODEL_VERSION"] == "test-version" and model["METHOD"] == "peak_velocity_diagram"
    assert (model["CYCLES"], model["STEPS_PER_CYCLE"]) == (1, 200)


def test_settings_block_names_the_setting_of_each_curve_in_order(characteristic):
    parsed = parse(dpr(characteristic))
    table = parsed.block("SETTINGS").table()
    assert table.labels == ["setting", *AdjusterSettings.model_fields]
    for row, settings in zip(table.rows, SETTINGS, strict=True):
        assert (
            AdjusterSettings(
                **{k: (int(v) if k.endswith("clicks") else v) for k, v in zip(table.labels[1:], row[1:], strict=True)}
            )
            == settings
        )
    assert len(parsed.all("CURVE")) == len(table.rows)


def test_tests_block_holds_the_sine_tests_in_file_units(characteristic, diagrams):
    parsed = parse(dpr(characteristic, length_unit="cm"))
    table = parsed.block("TESTS").table()
    per_velocity, _ = si_factors(parsed.block("UNITS"))
    assert_printed(table.column("vel"), diagrams[0].peak_velocity_m_s, per_velocity)
    assert_printed(table.column("amplitude"), diagrams[0].amplitude_m, 0.01)
    assert_printed(table.column("frequency"), diagrams[0].frequency_hz, 1.0)


@pytest.mark.parametrize(("positive_velocity", "sign"), [(None, -1), ("extension", -1), ("compression", 1)])
def test_velocity_increases_and_each_direction_is_where_the_file_says(
    twin_tube, characteristic, positive_velocity, sign
):
    """The file's sign against the physics' own convention: a sine solved here starts at peak
    velocity with v > 0 (rod going in, docs/physics.md), and half a cycle later is at peak rebound
    velocity. By default (Adams/Car reads a damper's velocity as the rate of change of its length)
    the file puts the rebound force at +v, positive, and the compression force at -v, negative;
    with compression positive, the other way round."""
    options = {} if positive_velocity is None else {"positive_velocity": positive_velocity}
    parsed = parse(dpr(characteristic, **options))
    assert physics_sign(parsed) == sign
    per_velocity, per_force = si_factors(parsed.block("UNITS"))
    for curve, settings in zip(parsed.all("CURVE"), SETTINGS, strict=True):
        v = np.array(curve.table().column("vel")) * per_velocity
        force = np.array(curve.table().column("force")) * per_force
        assert np.all(np.diff(v) > 0)
        frequency = 0.1 / (2 * math.pi * AMPLITUDE_M)
        solved = simulate(
            twin_tube, settings, SineMotion(amplitude_m=AMPLITUDE_M, frequency_hz=frequency, steps_per_cycle=200)
        )
        compression_step, rebound_step = 0, 100
        assert solved.v_m_s[compression_step] > 0 > solved.v_m_s[rebound_step]
        for step in (compression_step, rebound_step):
            row = int(np.argmin(np.abs(v - sign * solved.v_m_s[step])))
            assert v[row] == pytest.approx(sign * solved.v_m_s[step], rel=1e-7)
            assert force[row] == pytest.approx(sign * solved.force_net_n[step], rel=1e-7)
            assert np.sign(force[row]) == np.sign(v[row])


def test_free_text_cannot_break_the_file(twin_tube, diagrams):
    """A damper's name is free text: a line break and a block header in it must not open a block,
    quotes must not end the string early, and the file stays ASCII."""
    name = "FL 'race'\n[CURVE]\n{ vel force }\n1 2\nDämpfer \"x\""
    damper = twin_tube.model_copy(update={"name": name})
    characteristic = solve_characteristic(
        damper, SETTINGS[:1], [0.1], damper_source="file a\nb.json", model_version="v", steps_per_cycle=200
    )
    text = dpr(characteristic)
    text.encode("ascii")
    parsed = parse(text)
    assert len(parsed.all("CURVE")) == 1 and len(parsed.all("CURVE")[0].table().rows) == 3
    assert parsed.block("MODEL").parameters["DAMPER_NAME"].startswith("FL `race`?[CURVE]?")


def test_the_reader_refuses_a_broken_file():
    """The reader can fail: a row of the wrong width and a row outside a table, naming the line."""
    good = "[UNITS]\nLENGTH = 'mm'\n[CURVE]\n{ vel force }\n-1 -2\n0 0\n"
    assert parse(good).block("CURVE").table().rows == [[-1.0, -2.0], [0.0, 0.0]]
    with pytest.raises(TeimOrbitSyntaxError, match="line 7: 3 values"):
        parse(good + "1 2 3\n")
    with pytest.raises(TeimOrbitSyntaxError, match="line 8: a row outside"):
        parse(good + "$ a comment ends the table\n1 2\n")


def test_work_beyond_a_bound_is_refused_before_anything_is_solved(twin_tube, monkeypatch):
    def no_solve(*args, **kwargs):
        raise AssertionError("solved before the bounds were checked")

    monkeypatch.setattr(characteristic_module, "peak_velocity_diagram", no_solve)
    limits = ExportLimits(max_settings=3, max_velocities=10, max_tests=12, max_step_solves=4000)
    cases = [
        (SETTINGS * 2, [0.1], "ExportLimits.max_settings"),
        (SETTINGS[:1], np.linspace(0.01, 1, 11), "ExportLimits.max_velocities"),
        (SETTINGS + SETTINGS[:1], np.linspace(0.01, 1, 5), "ExportLimits.max_tests"),
        (SETTINGS, np.linspace(0.01, 1, 6), "ExportLimits.max_step_solves"),
    ]
    for settings, velocities, limit in cases:
        with pytest.raises(ExportLimitExceeded) as caught:
            solve_characteristic(
                twin_tube,
                settings,
                velocities,
                damper_source="x",
                model_version="v",
                steps_per_cycle=400,
                limits=limits,
            )
        assert caught.value.limit == limit and limit in str(caught.value)


@pytest.mark.parametrize(
    "velocities, match",
    [
        ([], "at least one"),
        ([0.1, 0.1], "distinct"),
        ([0.1, -0.2], "> 0"),
        ([0.1, math.nan], "> 0"),
        ([200.0], "at most 100"),
    ],
)
def test_bad_velocities_are_refused_naming_the_field(twin_tube, velocities, match):
    with pytest.raises(ExportError, match=match) as caught:
        solve_characteristic(twin_tube, SETTINGS, velocities, damper_source="x", model_version="v")
    assert caught.value.field == "velocities_m_s"


def test_bad_tests_and_settings_are_refused_before_solving(twin_tube):
    with pytest.raises(ExportError, match="even"):
        solve_characteristic(twin_tube, SETTINGS, [0.1], damper_source="x", model_version="v", steps_per_cycle=201)
    with pytest.raises(DamperInputError, match="half the stroke"):
        solve_characteristic(twin_tube, SETTINGS, [0.1], damper_source="x", model_version="v", amplitude_m=0.5)
    with pytest.raises(DamperInputError) as caught:
        solve_characteristic(
            twin_tube, [AdjusterSettings(ls_compression_clicks=99)], [0.1], damper_source="x", model_version="v"
        )
    assert caught.value.field == "settings.ls_compression_clicks"
    with pytest.raises(ExportError, match="length_unit"):
        dpr(
            solve_characteristic(twin_tube, SETTINGS[:1], [0.1], damper_source="x", model_version="v"),
            length_unit="furlong",
        )


def test_stored_diagrams_are_sorted_and_equal_velocities_refused(twin_tube, diagrams):
    """A stored series may list its tests in any order; the curve is sorted, and two tests of one
    peak velocity (different amplitude and frequency) cannot both be on it."""
    series = PeakVelocitySeries(amplitudes_m=[0.013, 0.02, 0.013], frequencies_hz=[3.0, 0.5, 1.0], steps_per_cycle=200)
    pvp = peak_velocity_diagram(twin_tube, AdjusterSettings(), series)
    made = characteristic_from_diagrams(
        [(AdjusterSettings(), pvp)], series, damper_name="d", damper_source="s", model_version="v", effects=Effects()
    )
    order = np.argsort(pvp.peak_velocity_m_s)
    np.testing.assert_array_equal(made.peak_velocity_m_s, pvp.peak_velocity_m_s[order])
    np.testing.assert_array_equal(made.curves[0].compression_force_n, pvp.compression_force_n[order])
    np.testing.assert_array_equal(made.amplitude_m, np.asarray(series.amplitudes_m)[order])
    same = PeakVelocitySeries(amplitudes_m=[0.01, 0.02], frequencies_hz=[2.0, 1.0], steps_per_cycle=200)
    with pytest.raises(ExportError, match="tests 0 and 1 have the same peak velocity"):
        characteristic_from_diagrams(
            [(AdjusterSettings(), peak_velocity_diagram(twin_tube, AdjusterSettings(), same))],
            same,
            damper_name="d",
            damper_source="s",
            model_version="v",
            effects=Effects(),
        )
