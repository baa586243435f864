"""Dyno file parsing (issue 4, items 1 and 6): every layout's good sample parses to pinned SI numbers
and says what it detected; every broken sample raises DynoFormatError at the broken line/column.

The samples in tests/data/dyno/ are made by make_samples.py there: a 13 mm, 1.6 Hz sine sampled
at 160 Hz for 2 cycles (201 rows; sample k at t = k / 160 s, on line k + 2 below a names row);
force 300.0 N at peak compression velocity (sample 0), -250.0 N at peak rebound (sample 50) and
the 23.0 N gas force at the stroke ends (samples 25 and 75, x = +13 mm and -13 mm).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from app.dyno import datablock
from app.dyno.columns import classify, split_name
from app.dyno.model import DynoFormatError, ParseHints
from app.dyno.parse import parse_dyno_file

DATA = Path(__file__).resolve().parents[1] / "data" / "dyno"
LBF_N = 4.4482216152605  # exact by definition


def parse(name: str, **hints):
    return parse_dyno_file((DATA / name).read_bytes(), name, ParseHints(**hints) if hints else None)


def parse_text(text: str, name: str = "upload.csv", encoding: str = "utf-8", **hints):
    return parse_dyno_file(text.encode(encoding), name, ParseHints(**hints) if hints else None)


def sine_rows(sep: str = ",", n: int = 201, force_sign: float = 1.0) -> list[str]:
    t = np.arange(n) / 160.0
    x = 13.0 * np.sin(2 * np.pi * 1.6 * t)
    v = np.cos(2 * np.pi * 1.6 * t)
    f = force_sign * np.where(v >= 0, 23 + 277 * np.abs(v) ** 0.6, 23 - 273 * np.abs(v) ** 0.6)
    return [sep.join((f"{a:.5f}", f"{b:.4f}", f"{c:.1f}")) for a, b, c in zip(t, x, f, strict=True)]


def assert_standard(log, x_scale_m: float = 0.013) -> None:
    """The pinned numbers of the standard sine sample."""
    assert log.kind == "time_series"
    assert log.samples == 201
    assert log.t_s[0] == 0.0
    assert log.t_s[1] == pytest.approx(0.00625, abs=1e-12)
    assert log.t_s[-1] == pytest.approx(1.25, abs=1e-9)
    assert log.x_m[25] == pytest.approx(x_scale_m, abs=1e-9)
    assert log.x_m[75] == pytest.approx(-x_scale_m, abs=1e-9)
    assert log.force_n[0] == pytest.approx(300.0, abs=1e-6)
    assert log.force_n[50] == pytest.approx(-250.0, abs=1e-6)
    assert log.force_n[25] == pytest.approx(23.0, abs=1e-6)


# ----------------------------------------------------------------------------- broken samples

BROKEN = [
    # file, line, column, what the message says
    ("comma_broken.csv", 14, 3, "expected a number, got 'abc'"),
    ("semicolon_decimal_comma_broken.csv", 32, 2, "expected a number, got '12,345,6'"),
    ("tab_broken.tsv", 42, 3, "expected 3 columns, got 2"),
    ("whitespace_broken.txt", 9, 4, "expected 3 columns, got 4"),
    ("preamble_broken.csv", 7, None, "the names row has 2 names but the data rows (from line 8) have 3 columns"),
    ("units_row_broken.csv", 2, 2, "unknown position unit 'furlong'"),
    ("units_header_broken.csv", 1, 3, "unknown force unit 'Pa'"),
    ("trailing_separator_broken.csv", 22, 4, "expected 3 columns, got 4 (extra value '7')"),
    ("events_broken.csv", 101, 1, "expected a number, got 'Marker 2'"),
    ("headerless_broken.csv", 6, 2, "expected a number, got '1.2.3'"),
    ("time_datetime_broken.csv", 52, 1, "expected a date-time like 2024-05-01 10:15:02.123456"),
    ("volts_broken.csv", 1, 3, "force is only given as the raw channel 'Force (V)'"),
    ("absolute_position_broken.csv", 35, 2, "expected a number, got 'OVL'"),
    ("dyno_broken.xlsx", 20, 3, "expected a number, got 'abc'"),
    ("peak_velocity_broken.csv", 5, 3, "expected a number, got an empty cell"),
    ("velocity_temperature_broken.csv", 82, 3, "expected a finite number, got 'nan'"),
]


@pytest.mark.parametrize(("name", "line", "column", "fragment"), BROKEN, ids=[b[0] for b in BROKEN])
def test_broken_sample_names_line_and_column(name, line, column, fragment):
    with pytest.raises(DynoFormatError) as info:
        parse(name)
    err = info.value
    assert (err.line, err.column) == (line, column), str(err)
    assert fragment in err.message
    assert str(err).startswith(f"line {line}")


def test_broken_message_reads_like_the_issue():
    with pytest.raises(DynoFormatError, match=r"^line 14, column 3: expected a number, got 'abc'"):
        parse("comma_broken.csv")


# ----------------------------------------------------------------------------- 1. separators, decimals


def test_comma_separated():
    log = parse("comma.csv")
    assert_standard(log)
    d = log.detected
    assert d["format"] == "delimited" and d["encoding"] == "utf-8"
    assert d["separator"] == "comma" and d["decimal"] == "."
    assert d["header_line"] == 1 and d["units_line"] is None and d["data_lines"] == [2, 202]
    assert d["columns"] == {"Time [s]": "time", "Position [mm]": "position", "Force [N]": "force"}
    assert d["units"] == {
        "time": {"unit": "s", "source": "header"},
        "position": {"unit": "mm", "source": "header"},
        "force": {"unit": "N", "source": "header"},
    }
    assert d["time_format"] == "seconds" and d["skipped_rows"] == [] and d["position_offset_m"] == 0.0
    json.dumps(d)  # the summary goes out as JSON


def test_semicolon_with_decimal_commas():
    log = parse("semicolon_decimal_comma.csv")
    assert_standard(log)
    assert log.x_m[1] == pytest.approx(0.0008163, abs=1e-12)
    assert (log.detected["separator"], log.detected["decimal"]) == ("semicolon", ",")


def test_tab_separated_with_bom_and_crlf():
    log = parse("tab.tsv")
    assert_standard(log)
    d = log.detected
    assert (d["separator"], d["encoding"]) == ("tab", "utf-8-sig")
    assert d["columns"] == {"Time (s)": "time", "Displacement (mm)": "position", "Load (N)": "force"}


def test_whitespace_aligned_columns():
    log = parse("whitespace.txt")
    assert_standard(log)
    assert log.detected["separator"] == "whitespace"
    assert log.detected["columns"] == {"time_s": "time", "disp_mm": "position", "force_N": "force"}


def test_whitespace_names_with_spaces_and_date_times():
    text = (
        "Time       Position [mm]   Force [N]\n"
        + "\n".join(f"2024-05-01 10:15:0{k}.5   {k:.1f}   {10 * k:.1f}" for k in range(4))
        + "\n"
    )
    log = parse_text(text, "log.txt")
    assert log.detected["columns"] == {"Time": "time", "Position [mm]": "position", "Force [N]": "force"}
    assert log.t_s.tolist() == [0.0, 1.0, 2.0, 3.0]


def test_pipe_and_quoted_cells():
    text = (
        '"Time [s]"|"Position [mm]"|"Force [N]"\n'
        + "\n".join(f'"{r.split(",")[0]}"|"{r.split(",")[1]}"|"{r.split(",")[2]}"' for r in sine_rows())
        + "\n"
    )
    log = parse_text(text)
    assert_standard(log)
    assert log.detected["separator"] == "pipe"


# ----------------------------------------------------------------------------- 2. preamble


def test_key_value_preamble_goes_to_metadata():
    log = parse("preamble.csv")
    assert_standard(log)
    assert log.metadata == {
        "Test": "CCDB rebound",
        "Operator": "John",
        "Date": "2024-05-01",
        "Frequency [Hz]": "1.6",
        "Amplitude [mm]": "13",
    }
    assert log.detected["header_line"] == 7 and log.detected["data_lines"][0] == 8


def test_preamble_line_without_key_is_kept_by_line_number():
    log = parse_text("CCDB dyno export\n# operator: John\nTime [s],Position [mm],Force [N]\n" + "\n".join(sine_rows()))
    assert log.metadata == {"line 1": "CCDB dyno export", "operator": "John"}


# ----------------------------------------------------------------------------- 3. units


def test_units_row_under_the_names():
    log = parse("units_row.csv")
    assert_standard(log)  # cm and kN in the file
    d = log.detected
    assert (d["header_line"], d["units_line"], d["data_lines"][0]) == (1, 2, 3)
    assert d["units"]["position"] == {"unit": "cm", "source": "units row"}
    assert d["units"]["force"] == {"unit": "kN", "source": "units row"}


def test_imperial_units_and_milliseconds_in_the_header():
    log = parse("units_header.csv")
    assert log.t_s[1] == pytest.approx(0.00625, abs=1e-12)
    assert log.x_m[25] == pytest.approx(0.0127, abs=1e-12)  # 0.5 in = 12.7 mm
    assert log.force_n[0] == pytest.approx(67.443 * LBF_N, abs=1e-9)  # 67.443 lbf = 300.00 N
    assert log.force_n[0] == pytest.approx(300.0, abs=0.01)
    d = log.detected
    assert d["time_format"] == "milliseconds"
    assert {q: u["unit"] for q, u in d["units"].items()} == {"time": "ms", "position": "in", "force": "lbf"}
    assert d["columns"] == {"Time_ms": "time", "Disp_in": "position", "Load (lbf)": "force"}


def test_kgf_and_header_unit_conflicting_with_units_row():
    log = parse_text("Time;Stroke;Load\ns;m;kgf\n0;0;10\n0.01;0.001;20\n0.02;0.002;10\n")
    assert log.force_n[0] == pytest.approx(98.0665)
    with pytest.raises(DynoFormatError) as info:
        parse_text("Time [s];Stroke [mm];Load [N]\ns;m;N\n0;0;10\n0.01;0.001;20\n")
    assert (info.value.line, info.value.column) == (2, 2)


def test_hints_replace_guesses_but_not_units_in_the_file():
    guessed = parse("headerless.csv")
    assert guessed.detected["units"] == {
        "time": {"unit": "s", "source": "guessed"},
        "position": {"unit": "mm", "source": "guessed"},
        "force": {"unit": "N", "source": "guessed"},
    }
    hinted = parse("headerless.csv", time_unit="ms", position_unit="in", force_unit="lbf")
    assert hinted.detected["units"]["position"] == {"unit": "in", "source": "hint"}
    assert hinted.x_m[25] == pytest.approx(13 * 0.0254)
    assert hinted.force_n[0] == pytest.approx(300 * LBF_N)
    assert hinted.t_s[1] == pytest.approx(0.00625e-3)
    stated = parse("comma.csv", position_unit="in")
    assert stated.detected["units"]["position"] == {"unit": "mm", "source": "header", "hint_ignored": "in"}
    assert stated.x_m[25] == pytest.approx(0.013)


def test_position_guessed_in_metres_when_small():
    text = "\n".join(f"{k / 100:.2f},{0.013 * np.sin(k / 5):.6f},{100 * np.cos(k / 5):.2f}" for k in range(50))
    log = parse_text(text)
    assert log.detected["units"]["position"] == {"unit": "m", "source": "guessed"}
    assert np.ptp(log.x_m) < 0.03


COLUMN_NAMES = [
    # header, quantity, unit as written, raw channel
    ("Time [s]", "time", "s", False),
    ("Time_ms", "time", "ms", False),
    ("Timestamp", "time", None, False),
    ("Position (mm)", "position", "mm", False),
    ("Disp_in", "position", "in", False),
    ("Rod Pos. (mm)", "position", "mm", False),
    ("Stroke [cm]", "position", "cm", False),
    ("Extension (mm)", "position", "mm", False),
    ("Force_N", "force", "N", False),
    ("Load (lbf)", "force", "lbf", False),
    ("Shaft Velocity (in/sec)", "velocity", "in/sec", False),
    ("v [m/s]", "velocity", "m/s", False),
    ("Comp (lbf)", "compression_force", "lbf", False),
    ("F_bump [N]", "compression_force", "N", False),
    ("Reb (lbf)", "rebound_force", "lbf", False),
    ("F_rebound [N]", "rebound_force", "N", False),
    ("Temp (C)", "temperature", "C", False),
    ("Temperature [degC]", "temperature", "degC", False),
    ("T_oil [F]", "temperature", "F", False),
    ("Position_V", "position", "V", True),
    ("Force (V)", "force", "V", True),
    ("LoadCell_raw", "force", "raw", True),
    ("Ch3 [mm]", "position", "mm", False),
    ("Pressure [bar]", "pressure", "bar", False),
]


@pytest.mark.parametrize(("header", "quantity", "unit", "raw"), COLUMN_NAMES, ids=[c[0] for c in COLUMN_NAMES])
def test_column_names_are_recognised(header, quantity, unit, raw):
    name, found_unit = split_name(header)
    assert found_unit == unit
    assert classify(name, found_unit) == (quantity, raw)


# ----------------------------------------------------------------------------- 4. trailing separators


def test_trailing_separators_are_ignored():
    log = parse("trailing_separator.csv")
    assert_standard(log)
    assert log.detected["trailing_separator"] is True


# ----------------------------------------------------------------------------- 5. events and comments

EVENT_LINES = [(62, "# valve change"), (123, "EVENT: start 0.8Hz"), (154, ";;;Marker"), (207, "Marker;;")]


def test_event_and_comment_rows_are_skipped_and_listed():
    log = parse("events.csv")
    assert_standard(log)
    assert [(r["line"], r["text"]) for r in log.detected["skipped_rows"]] == EVENT_LINES
    assert log.detected["blank_lines"] == 1
    assert np.all(np.diff(log.t_s) > 0)


def test_events_found_the_same_across_chunk_boundaries(monkeypatch):
    monkeypatch.setattr(datablock, "CHUNK", 17)
    log = parse("events.csv")
    assert_standard(log)
    assert [(r["line"], r["text"]) for r in log.detected["skipped_rows"]] == EVENT_LINES
    with pytest.raises(DynoFormatError) as info:
        parse("comma_broken.csv")
    assert (info.value.line, info.value.column) == (14, 3)


def test_event_right_under_the_names_row():
    log = parse_text("Time [s],Position [mm],Force [N]\nEVENT: start 1.6Hz\n" + "\n".join(sine_rows()))
    assert log.detected["header_line"] == 1
    assert log.detected["skipped_rows"] == [{"line": 2, "text": "EVENT: start 1.6Hz"}]


def test_earliest_bad_cell_is_reported_first():
    rows = sine_rows()
    rows[20] = rows[20].rsplit(",", 1)[0] + ",x"  # line 22, column 3
    rows[30] = "y," + rows[30].split(",", 1)[1]  # line 32, column 1
    with pytest.raises(DynoFormatError) as info:
        parse_text("Time [s],Position [mm],Force [N]\n" + "\n".join(rows))
    assert (info.value.line, info.value.column) == (22, 3)


def test_fast_and_slow_paths_give_the_same_arrays():
    text = "Time [s],Position [mm],Force [N]\n" + "\n".join(sine_rows()) + "\n"
    fast = parse_text(text)
    slow = parse_text(text + "# end of test\n")  # a comment row sends the block down the slow path
    for name in ("t_s", "x_m", "force_n"):
        assert np.array_equal(getattr(fast, name), getattr(slow, name))
    assert slow.detected["skipped_rows"] == [{"line": 203, "text": "# end of test"}]


def test_a_row_of_nan_is_garbage_not_an_event():
    rows = sine_rows()
    rows[9] = "nan,nan,nan"
    with pytest.raises(DynoFormatError, match="expected a finite number, got 'nan'") as info:
        parse_text("Time [s],Position [mm],Force [N]\n" + "\n".join(rows))
    assert (info.value.line, info.value.column) == (11, 1)


# ----------------------------------------------------------------------------- 6. headerless


def test_headerless_three_columns_are_time_position_force():
    log = parse("headerless.csv")
    assert_standard(log)
    d = log.detected
    assert d["header_line"] is None
    assert d["columns"] == {"column 1": "time", "column 2": "position", "column 3": "force"}
    assert d["columns_source"] == "inferred: 3 columns without a names row read as time, position, force"


def test_headerless_two_columns_need_the_sample_rate():
    with pytest.raises(DynoFormatError, match=r"ParseHints.sample_rate_hz"):
        parse("headerless_2col.txt")
    log = parse("headerless_2col.txt", sample_rate_hz=160)
    assert_standard(log)
    assert log.detected["columns"] == {"column 1": "position", "column 2": "force"}
    assert (log.detected["time_format"], log.detected["sample_rate_hz"]) == ("sample rate", 160.0)


def test_headerless_four_columns_are_refused():
    with pytest.raises(DynoFormatError, match=r"needs 2 columns .* or 3"):
        parse_text("\n".join(r + ",1.0" for r in sine_rows()))


def test_headerless_time_that_is_not_time():
    rows = sine_rows()
    rows[3], rows[4] = rows[4], rows[3]
    with pytest.raises(DynoFormatError, match="no names row") as info:
        parse_text("\n".join(rows))
    assert (info.value.line, info.value.column) == (5, 1)


# ----------------------------------------------------------------------------- 7. time formats


def test_date_times_with_microseconds():
    log = parse("time_datetime.csv")
    assert_standard(log)
    d = log.detected
    assert d["time_format"] == "date-time" and d["time_start"] == "2024-05-01T10:15:02.123456"
    assert d["units"]["time"] == {"unit": "date-time", "source": "cells"}


def test_iso_t_date_times():
    log = parse("time_iso.tsv")
    assert_standard(log)
    assert log.detected["time_format"] == "date-time"


def test_times_of_day_over_midnight_and_dotted_dates():
    """Guards against the midnight unwrap adding 86400 s in floating point (it lost 1e-11 s)."""
    rows = ["23:59:59.990;0;1", "23:59:59.995;1;2", "00:00:00.000;2;1", "00:00:00,005;1;2"]
    log = parse_text("Time;Position [mm];Force [N]\n" + "\n".join(rows))
    assert log.t_s == pytest.approx([0.0, 0.005, 0.010, 0.015], abs=1e-12)
    assert log.detected["time_format"] == "time of day"
    rows = ["01.05.2024 10:15:02.25,0,1", "01.05.2024 10:15:02.5,1,2", "01.05.2024 10:15:03.0,2,1"]
    log = parse_text("Date/Time,Position [mm],Force [N]\n" + "\n".join(rows))
    assert log.t_s == pytest.approx([0.0, 0.25, 0.75])


def test_time_units_row_ms_and_hint():
    body = "\n".join(f"{k * 5};{k % 3};{k % 2}" for k in range(5))
    assert parse_text("Time;Position;Force\nms;mm;N\n" + body).t_s[1] == pytest.approx(0.005)
    hinted = parse_text("Time;Position;Force\n" + body, time_unit="ms")
    assert hinted.detected["units"]["time"] == {"unit": "ms", "source": "hint"}
    guessed = parse_text("Time;Position;Force\n" + body)  # 5-unit steps: nobody samples at 0.2 Hz
    assert guessed.detected["units"]["time"] == {"unit": "ms", "source": "guessed"}


def test_time_that_goes_backwards_names_the_line():
    rows = sine_rows()
    rows[10] = "0.01000" + rows[10][7:]
    with pytest.raises(DynoFormatError, match="time does not increase") as info:
        parse_text("Time [s],Position [mm],Force [N]\n" + "\n".join(rows))
    assert (info.value.line, info.value.column) == (12, 1)


# ----------------------------------------------------------------------------- 8. raw volts


def test_converted_channels_are_used_never_volts():
    log = parse("volts.csv")
    assert_standard(log)
    d = log.detected
    assert d["columns"] == {"Time [s]": "time", "Position (mm)": "position", "Force (N)": "force"}
    assert set(d["ignored_columns"]) == {"Position_V", "Force (V)", "LoadCell_raw"}
    assert "raw channel" in d["ignored_columns"]["Force (V)"]


# ----------------------------------------------------------------------------- 9. absolute position


def test_absolute_position_is_centred():
    log = parse("absolute_position.csv")
    assert_standard(log)
    assert log.detected["position_offset_m"] == pytest.approx(0.133, abs=1e-12)
    assert (log.x_m.max(), log.x_m.min()) == (pytest.approx(0.013), pytest.approx(-0.013))


# ----------------------------------------------------------------------------- 10. XLSX


def test_xlsx_first_sheet_with_data():
    log = parse("dyno.xlsx")
    d = log.detected
    assert (d["format"], d["sheet"], d["header_line"], d["data_lines"]) == ("xlsx", "Log", 3, [4, 254])
    assert log.metadata == {"Damper": "CCDB"}
    assert log.samples == 251
    assert log.t_s[1] == pytest.approx(0.005, abs=1e-6)  # date-time cells
    assert log.force_n[0] == pytest.approx(300.0)  # a text cell
    assert log.force_n[1] == pytest.approx(299.8)  # a float cell
    assert log.x_m[1] - log.x_m[0] == pytest.approx(0.0006532, abs=1e-12)
    assert d["time_format"] == "date-time" and d["time_start"] == "2024-05-01T10:15:02.123000"


def test_xlsx_that_is_not_a_workbook():
    with pytest.raises(DynoFormatError, match="not a readable XLSX"):
        parse_dyno_file(b"PK\x03\x04 this is no zip", "log.xlsx")
    with pytest.raises(DynoFormatError, match="97-2003"):
        parse_dyno_file(b"\xd0\xcf\x11\xe0\xa1\xb1\x1a\xe1" + bytes(100), "log.xlsx")


# ----------------------------------------------------------------------------- 11. peak velocity


def test_peak_velocity_imperial_magnitudes():
    log = parse("peak_velocity_imperial.csv")
    assert log.kind == "peak_velocity" and log.samples == 9
    assert log.pv_velocity_m_s[6] == pytest.approx(0.1524)  # 6 in/s
    assert log.pv_compression_force_n[6] == pytest.approx(444.822, abs=1e-3)  # 100 lbf
    assert log.pv_rebound_force_n[6] == pytest.approx(-87.5 * LBF_N)
    assert np.all(log.pv_rebound_force_n < 0) and np.all(log.pv_compression_force_n > 0)
    d = log.detected
    assert d["rebound_force"] == "given as magnitudes: made negative"
    assert d["columns"] == {
        "Velocity (in/s)": "velocity",
        "Comp (lbf)": "compression_force",
        "Reb (lbf)": "rebound_force",
    }
    assert d["units"]["compression_force"] == {"unit": "lbf", "source": "header"}
    json.dumps(d)


def test_peak_velocity_si_with_signed_rebound():
    log = parse("peak_velocity_si.csv")
    assert log.kind == "peak_velocity"
    assert log.pv_velocity_m_s[3] == pytest.approx(0.13)
    assert log.pv_compression_force_n[3] == pytest.approx(300.0)
    assert log.pv_rebound_force_n[3] == pytest.approx(-250.0)
    assert log.detected["rebound_force"] == "given negative"
    assert log.detected["decimal"] == ","


def test_peak_velocity_written_compression_negative():
    log = parse_text("Speed [mm/s],Compression [N],Rebound [N]\n50,-160,140\n100,-255,215\n130,-300,250\n")
    assert log.pv_compression_force_n.tolist() == [160.0, 255.0, 300.0]
    assert log.pv_rebound_force_n.tolist() == [-140.0, -215.0, -250.0]
    assert log.detected["sign_convention"]["value"] == "compression_negative"
    assert log.detected["sign_convention"]["source"] == "detected"


# ----------------------------------------------------------------------------- velocity, temperature


def test_velocity_and_temperature_channels():
    log = parse("velocity_temperature.csv")
    assert_standard(log)
    d = log.detected
    assert d["encoding"] == "latin-1"
    assert log.v_m_s[0] == pytest.approx(0.13069, abs=1e-9)  # 130.69 mm/s
    assert log.temperature_k[0] == pytest.approx(313.15) and log.temperature_k[-1] == pytest.approx(315.15)
    assert d["columns"]["Temperature [°C]"] == "temperature"
    assert d["units"]["velocity"] == {"unit": "mm/s", "source": "header"}
    assert d["velocity_sign"]["flipped"] is False


def test_velocity_of_the_opposite_sign_is_flipped_and_fahrenheit_read():
    rows = [r.split(",") for r in sine_rows()]
    t = np.arange(201) / 160.0
    v = -13.0 * 2 * np.pi * 1.6 * np.cos(2 * np.pi * 1.6 * t)
    body = "\n".join(f"{a},{b},{vv:.3f},{c},212" for (a, b, c), vv in zip(rows, v, strict=True))
    log = parse_text("t [s],x [mm],Vel [mm/s],F [N],T_oil [F]\n" + body)
    assert log.detected["velocity_sign"]["flipped"] is True
    assert log.v_m_s[0] == pytest.approx(0.13069, abs=1e-6)
    assert log.temperature_k[0] == pytest.approx(373.15)


# ----------------------------------------------------------------------------- sign convention


def test_auto_sign_flips_a_compression_negative_file():
    log = parse("compression_negative.csv")
    assert_standard(log)
    sign = log.detected["sign_convention"]
    assert (sign["value"], sign["source"]) == ("compression_negative", "detected")
    assert sign["evidence"].startswith("the static gas force, which pushes the rod out, reads -")
    assert log.detected["direction"]["position_increases"]["source"] == "detected"


def test_auto_sign_leaves_a_normal_file():
    sign = parse("comma.csv").detected["sign_convention"]
    assert (sign["value"], sign["source"]) == ("compression_positive", "detected")


def test_sign_hint_is_applied_as_given():
    log = parse("comma.csv", sign_convention="compression_negative")
    assert log.force_n[0] == pytest.approx(-300.0)
    assert log.detected["sign_convention"] == {
        "value": "compression_negative",
        "source": "hint",
        "applied": "force negated",
    }
    log = parse("compression_negative.csv", sign_convention="compression_positive")
    assert log.force_n[0] == pytest.approx(-300.0)


def test_sign_undetermined_for_a_spring():
    t = np.arange(201) / 160.0
    x = 13 * np.sin(2 * np.pi * 1.6 * t)
    body = "\n".join(f"{a:.5f},{b:.4f},{-20 * b:.4f}" for a, b in zip(t, x, strict=True))  # F = k x: no work
    log = parse_text("Time [s],Position [mm],Force [N]\n" + body)
    assert log.detected["sign_convention"]["source"] == "undetermined"
    assert log.force_n[25] == pytest.approx(-260.0)


# ----------------------------------------------------------------------------- bad input


@pytest.mark.parametrize("content", [b"", b"  \n\n", b"\xef\xbb\xbf\n"])
def test_empty_file(content):
    with pytest.raises(DynoFormatError, match="empty"):
        parse_dyno_file(content, "empty.csv")


def test_header_only_file():
    with pytest.raises(DynoFormatError, match="no data rows"):
        parse_text("Time [s];Position [mm];Force [N]\ns;mm;N\n")


def test_single_data_row():
    with pytest.raises(DynoFormatError, match="at least two data rows") as info:
        parse_text("Time [s];Position [mm];Force [N]\n0;1;2\n")
    assert info.value.line == 2


def test_missing_force_column_says_which_names_are_expected():
    with pytest.raises(DynoFormatError, match="no force column: expected a name like Force or Load") as info:
        parse_text("Time [s],Position [mm],Pressure [bar]\n0,1,2\n0.1,2,3\n")
    assert info.value.line == 1


def test_utf16_export():
    log = parse_text("Time [s]\tPosition [mm]\tForce [N]\n" + "\n".join(sine_rows("\t")), encoding="utf-16")
    assert_standard(log)
    assert log.detected["encoding"] == "utf-16"


def test_duplicate_column_names_stay_apart():
    log = parse_text("Time [s],Position [mm],Force [N],Force [N]\n" + "\n".join(r + ",1" for r in sine_rows()))
    assert log.detected["columns"]["Force [N]"] == "force"
    assert log.detected["ignored_columns"] == {"Force [N] (column 4)": "second force column: 'Force [N]' is used"}


def test_binary_file():
    with pytest.raises(DynoFormatError, match="binary file"):
        parse_dyno_file(b"\x00\x01\x02abc", "log.bin")


@pytest.mark.parametrize(
    "name",
    sorted(p.name for p in DATA.iterdir() if p.suffix in {".csv", ".tsv", ".txt", ".xlsx"} and "broken" not in p.name),
)
def test_every_good_sample_parses_to_json_able_detections(name):
    log = parse(name, **({"sample_rate_hz": 160} if "2col" in name else {}))
    json.dumps(log.detected)
    json.dumps(log.metadata)
    arrays = [a for a in (log.t_s, log.x_m, log.force_n, log.pv_velocity_m_s) if a is not None]
    assert all(a.dtype == np.float64 and np.isfinite(a).all() for a in arrays)
