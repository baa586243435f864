"""Force-velocity tables of every shape (app.dyno.peak_velocity, fv_tables): the model's exact
peak-velocity points written as a rig or vendor writes them (tests/dyno/table_samples.py) come
back from the parser within the rounding of the file, with the shape, settings, units and sign
convention the manifest states; the refused samples name their line, column and the option."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from app.dyno.fv_tables import describe
from app.dyno.model import DynoFormatError, ParseHints
from app.dyno.parse import parse_dyno_file
from app.dyno.report import render_report
from app.dyno.table_correlate import check_request, choose_setting, correlate_table, measured_points
from app.physics import AdjusterSettings, DamperInputError, load_preset

from . import table_samples

DATA = Path(__file__).resolve().parents[1] / "data" / "dyno" / "tables"
MANIFEST = json.loads((DATA / "manifest.json").read_text(encoding="utf-8"))
SAMPLES = MANIFEST["samples"]
REFUSED = MANIFEST["refused"]
DAMPER = load_preset(table_samples.PRESET)
VELOCITY_RESOLUTION_M_S = 1e-9
"""Speeds are round numbers of the file's unit, written exactly: only float rounding remains [m/s]."""


def _parse(name: str, hints: dict | None = None):
    entry = SAMPLES.get(name) or REFUSED[name]
    return parse_dyno_file((DATA / name).read_bytes(), name, ParseHints(**(entry["hints"] if hints is None else hints)))


def test_the_samples_on_disk_are_the_generators():
    """A generator change without `python -m tests.dyno.table_samples` would test stale files."""
    good, refused = table_samples.samples()
    assert set(good) == set(SAMPLES) and set(refused) == set(REFUSED)
    for name, (text, entry) in {**good, **refused}.items():
        assert (DATA / name).read_text(encoding="utf-8") == text, name
        assert json.loads(json.dumps(entry)) == (SAMPLES.get(name) or REFUSED[name]), name


def test_the_manifest_forces_are_the_models_points():
    """The expected forces are the model's, computed afresh (not what the parser read)."""
    entry = SAMPLES["settings_lsc_hsc.csv"]
    for label, points in entry["points"].items():
        settings = AdjusterSettings(**entry["settings"][label])
        comp, reb = table_samples.model_forces(settings, points["compression_velocity_m_s"])
        assert comp.tolist() == pytest.approx(points["compression_force_n"], rel=1e-12)
        assert reb.tolist() == pytest.approx(points["rebound_force_n"], rel=1e-12)
        assert np.all(comp > 0) and np.all(reb < 0)


@pytest.mark.parametrize("name", sorted(SAMPLES))
def test_model_to_table_to_parse_gives_the_points_within_the_rounding(name):
    entry = SAMPLES[name]
    log = _parse(name)
    assert log.kind == "peak_velocity"
    detected = log.detected
    assert detected["table"]["shape"] == entry["shape"]
    assert detected["separator"] == entry["separator"] and detected["decimal"] == entry["decimal"]
    assert detected["header_line"] == entry["header_line"]
    assert detected.get("units_line") == entry.get("units_line")
    assert [t.label for t in log.tables] == list(entry["points"])
    assert [s["label"] for s in detected["table"]["settings"]] == list(entry["points"])
    assert detected["units"]["velocity"]["unit"] == entry["units"]["velocity"]
    force_units = {k: v["unit"] for k, v in detected["units"].items() if k != "velocity"}
    assert set(force_units.values()) == {entry["units"]["force"]}
    for setting in detected["table"]["settings"]:
        assert {k: setting["sign_convention"][k] for k in ("value", "source")} == entry["sign"]
    if "rebound_note" in entry:
        assert detected["rebound_force"] == entry["rebound_note"]
    resolution = entry["force_resolution_n"] * (1 + 1e-9)
    static = entry["static_force_n"]
    for table in log.tables:
        want = entry["points"][table.label]
        for d in ("compression", "rebound"):
            v = getattr(table, f"{d}_velocity_m_s")
            f = getattr(table, f"{d}_force_n")
            order = np.argsort(v)  # signed tables run from fast rebound to fast compression
            assert v[order] == pytest.approx(sorted(want[f"{d}_velocity_m_s"]), abs=VELOCITY_RESOLUTION_M_S)
            expected = np.asarray(want[f"{d}_force_n"])[np.argsort(want[f"{d}_velocity_m_s"])] + static
            assert np.max(np.abs(f[order] - expected)) <= resolution, (d, f[order] - expected)
            assert np.all(v > 0)


def test_a_single_setting_table_keeps_the_pv_arrays_of_earlier_versions():
    log = _parse("cr_imperial_magnitudes.csv")
    table = log.table()
    assert log.pv_velocity_m_s is not None and log.samples == 8
    assert log.pv_velocity_m_s.tolist() == table.compression_velocity_m_s.tolist()
    assert log.pv_rebound_force_n.tolist() == table.rebound_force_n.tolist()
    assert np.all(log.pv_rebound_force_n < 0)
    per_direction = _parse("per_direction_lbf.csv")
    assert per_direction.pv_velocity_m_s is None and per_direction.samples == 7  # rows read
    several = _parse("settings_clicks_lbf.csv")
    assert several.pv_velocity_m_s is None
    with pytest.raises(KeyError, match="'12 clicks', '4 clicks'"):
        several.table()


def test_a_gas_force_that_lifts_slow_rebound_above_zero_keeps_the_signed_reading():
    """With 150 N of gas force the slowest rebound row reads positive: one row against the sign
    rule is the gas force, not a reversed table."""
    log = _parse("signed_with_gas_lbf.csv")
    slowest = int(np.argmin(log.table().rebound_velocity_m_s))
    assert log.table().rebound_force_n[slowest] > 0
    assert "15 of 16" in log.detected["sign_convention"]["evidence"]


def test_a_signed_table_under_auto_takes_positive_as_compression_and_says_so():
    """Negating velocity and force together cannot be told from the thesis signs: auto reads the
    extension-positive table as thesis, swapping the directions, and the record names the hint."""
    auto = _parse("signed_extension_positive.csv", {})
    hinted = _parse("signed_extension_positive.csv")
    assert auto.detected["sign_convention"]["source"] == "undetermined"
    assert "force_positive='extension'" in auto.detected["sign_convention"]["evidence"]
    assert auto.table().compression_force_n.tolist() == pytest.approx((-hinted.table().rebound_force_n).tolist())


def test_the_hint_turns_a_signed_table_whose_velocity_opposes_the_force():
    log = _parse("signed_opposite_semicolon.csv")
    assert np.all(log.table().compression_force_n > 0) and np.all(log.table().rebound_force_n < 0)
    assert log.detected["sign_convention"]["applied"] == "forces negated"
    assert "opposes" in log.detected["sign_convention"]["evidence"]
    with pytest.raises(DynoFormatError, match="force_positive"):
        _parse("signed_opposite_semicolon.csv", {})
    compression = _parse("signed_opposite_semicolon.csv", {"force_positive": "compression"})
    assert compression.detected["sign_convention"]["applied"] == "velocity negated"
    # the other hint is taken at its word: the directions swap
    assert compression.table().compression_force_n.tolist() == (-log.table().rebound_force_n).tolist()


@pytest.mark.parametrize("name", sorted(REFUSED))
def test_refused_tables_name_line_column_and_what_to_do(name):
    entry = REFUSED[name]
    with pytest.raises(DynoFormatError) as info:
        _parse(name)
    assert info.value.line == entry["line"]
    assert info.value.column == entry["column"]
    assert entry["fragment"] in str(info.value)


def test_mapped_columns_read_a_headerless_signed_table():
    text = "-0.5,-396.8\n-0.1,-225.4\n0.1,296.9\n0.5,517.7\n"
    log = parse_dyno_file(text.encode(), "shock.csv", ParseHints(columns={"velocity": 1, "force": 2}))
    assert log.detected["table"]["shape"] == "signed"
    assert log.table().label == "shock"
    assert log.table().compression_force_n.tolist() == [296.9, 517.7]
    assert log.table().rebound_velocity_m_s.tolist() == [0.5, 0.1]


def test_a_table_with_a_time_column_is_still_a_time_series():
    text = "Time [s],Velocity [m/s],Force [N]\n0,0.1,10\n0.001,0.2,20\n0.002,0.3,30\n"
    with pytest.raises(DynoFormatError, match="position"):
        parse_dyno_file(text.encode(), "t.csv")


@pytest.mark.parametrize(
    ("name", "direction", "label"),
    [
        ("Comp 0 clicks", "compression", "0 clicks"),
        ("Reb 12", "rebound", "12"),
        ("LSC5/HSC2 C", "compression", "LSC5/HSC2"),
        ("v_reb", "rebound", ""),
        ("Force", None, ""),
        ("Setting A", None, "Setting A"),
        ("F_rebound", "rebound", ""),
    ],
)
def test_a_column_name_less_its_direction_and_role_words_is_its_setting(name, direction, label):
    assert describe(name)[:2] == (direction, label)


def test_a_lone_letter_is_a_direction_only_beside_its_partner():
    text = "Velocity [m/s],Setting B [N],Setting C [N]\n-0.1,-20,-22\n0.1,30,33\n"
    log = parse_dyno_file(text.encode(), "t.csv")
    assert [t.label for t in log.tables] == ["Setting B", "Setting C"]
    assert log.detected["table"]["shape"] == "signed"


def _settings(name: str, label: str) -> AdjusterSettings:
    return AdjusterSettings(**SAMPLES[name]["settings"][label])


def test_a_table_made_at_its_setting_correlates_with_the_rounding_only_and_another_setting_shows():
    """The points of LSC12/HSC2, read back, against the model at LSC12/HSC2: the error is the
    file's rounding (0.05 N); against LSC4/HSC1 it is the difference of the two settings."""
    name = "settings_lsc_hsc.csv"
    log = _parse(name)
    table = log.table("LSC12/HSC2")
    same = correlate_table(DAMPER, _settings(name, "LSC12/HSC2"), table, MANIFEST["amplitude_m"])
    assert same["kind"] == "table" and same["table_setting"] == "LSC12/HSC2"
    assert same["overall"]["n"] == 16
    assert same["overall"]["max_error_n"] <= SAMPLES[name]["force_resolution_n"] * (1 + 1e-9)
    other = correlate_table(DAMPER, _settings(name, "LSC4/HSC1"), table, MANIFEST["amplitude_m"])
    assert other["overall"]["rmse_n"] > 20.0
    # the stiffer low-speed setting gives more force at the slowest point: the table reads softer
    assert other["points"]["compression"][0]["error_n"] < -40.0


def test_a_table_with_the_gas_force_in_it_correlates_once_the_static_force_is_given():
    name = "cr_with_gas.csv"
    table = _parse(name).table()
    settings = _settings(name, table.label)
    given = correlate_table(DAMPER, settings, table, static_force_n=table_samples.GAS_FORCE_N)
    assert given["overall"]["max_error_n"] <= SAMPLES[name]["force_resolution_n"] * (1 + 1e-9)
    assert "150 N of static" in given["static_force_note"]
    net = correlate_table(DAMPER, settings, table)
    assert net["overall"]["bias_n"] == pytest.approx(table_samples.GAS_FORCE_N, abs=0.05)
    assert "net of the static" in net["static_force_note"]


def test_a_zero_speed_row_is_left_out_of_the_correlation_and_listed():
    text = "Velocity [m/s],Comp [N],Reb [N]\n0,23.4,23.4\n0.1,296.9,-225.4\n0.3,390.9,-299.3\n"
    table = parse_dyno_file(text.encode(), "zero.csv").table()
    points, dropped = measured_points(table)
    assert points.count == 4 and [d["direction"] for d in dropped] == ["compression", "rebound"]


def test_the_report_of_a_table_gives_its_points_and_no_figures():
    name = "per_direction_lbf.csv"
    table = _parse(name).table()
    result = correlate_table(DAMPER, _settings(name, table.label), table)
    html = render_report(result, {"correlation_id": "c1", "dyno_file_name": name})
    assert "<img" not in html
    assert html.count('<td data-metric="velocity_m_s">') == 11  # 4 compression + 7 rebound points
    assert "net of the static (gas) force" in html


@pytest.mark.parametrize(
    ("wanted", "fragment"),
    [(None, "holds 2 settings ('12 clicks', '4 clicks'): say which"), ("8 clicks", "no setting '8 clicks'")],
)
def test_the_setting_to_correlate_is_named_or_refused_listing_the_labels(wanted, fragment):
    records = _parse("settings_clicks_lbf.csv").detected["table"]["settings"]
    with pytest.raises(DynoFormatError, match=re.escape(fragment)) as info:
        choose_setting(records, wanted)
    assert info.value.column == "table_setting"
    assert choose_setting(records, "4 clicks") == "4 clicks"


def test_a_request_the_model_cannot_run_is_refused_before_work():
    record = _parse("cr_si.csv").detected["table"]["settings"][0]
    with pytest.raises(DamperInputError, match="table_amplitude_m"):
        check_request(record, DAMPER.stroke_m, DAMPER)
    with pytest.raises(DamperInputError, match="peak acceleration"):
        check_request({**record, "max_velocity_m_s": 90.0}, 0.001, DAMPER)


def test_a_workbook_with_a_direction_column_and_two_settings_reads_as_text_does():
    """A dyno program's XLSX export: numbers as numeric cells, the direction as text, a title row."""
    import io

    import openpyxl

    speeds = table_samples.SPEEDS["m/s"]
    labels = list(table_samples.SETTINGS)
    forces = {label: table_samples.model_forces(table_samples.SETTINGS[label], speeds) for label in labels}
    book = openpyxl.Workbook()
    sheet = book.active
    sheet.append(["CVP export, CCDB"])
    sheet.append([])
    sheet.append(["Dir", "Speed [m/s]", "Force 12 clicks [N]", "Force 4 clicks [N]"])
    for word, k in (("Comp", 0), ("Reb", 1)):
        for j, v in enumerate(speeds):
            sheet.append([word, v, *(round(abs(float(forces[label][k][j])), 1) for label in labels)])
    buffer = io.BytesIO()
    book.save(buffer)
    log = parse_dyno_file(buffer.getvalue(), "cvp.xlsx")
    assert log.detected["format"] == "xlsx" and log.detected["table"]["shape"] == "direction_column"
    assert [t.label for t in log.tables] == ["12 clicks", "4 clicks"]
    for label in labels:
        table = log.table(label)
        assert table.compression_velocity_m_s.tolist() == speeds
        assert np.max(np.abs(table.compression_force_n - forces[label][0])) <= 0.05 + 1e-9
        assert np.max(np.abs(table.rebound_force_n - forces[label][1])) <= 0.05 + 1e-9


def test_columns_a_table_does_not_use_are_listed_with_the_reason():
    text = "No.,Velocity (in/s),Comp (lbf),Reb (lbf),Oil temp (C)\n1,2,62.68,-47.42,31.5\n2,4,66.88,-50.79,32.0\n"
    log = parse_dyno_file(text.encode(), "ccdb.csv")
    assert log.detected["ignored_columns"] == {
        "No.": "name not recognised",
        "Oil temp (C)": "temperature column: not used in a force-velocity table",
    }
    assert log.detected["columns"] == {
        "Velocity (in/s)": "velocity",
        "Comp (lbf)": "compression_force",
        "Reb (lbf)": "rebound_force",
    }
