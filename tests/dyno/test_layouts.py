"""Layouts rigs write (issue 12, items 2 and 3): each sample of ``layout_samples`` parses with its
hints, the detection is what the sample pins, and the SI arrays come back within the file's
rounding (model -> export in that layout -> parse). Then the refusals: each names the line and
column and the option that would make the file readable."""

from __future__ import annotations

import numpy as np
import pytest
from pydantic import ValidationError

from app.dyno.model import DynoFormatError, ParseHints
from app.dyno.parse import parse_dyno_file

from . import layout_samples as L

SIGNAL = L.model_signal()
SAMPLES = {s.name: s for s in L.samples(SIGNAL)}


def parse(name: str, **hints: object):
    sample = SAMPLES[name]
    content = (L.HERE / name).read_bytes()
    return parse_dyno_file(content, name, ParseHints(**{**sample.hints, **hints}))


def test_every_layout_class_has_a_committed_sample():
    committed = {p.name for p in L.HERE.iterdir()}
    assert set(SAMPLES) <= committed, "run python -m tests.dyno.layout_samples"
    assert "legacy.xls" in SAMPLES  # xlwt (tests extra) writes it


@pytest.mark.parametrize("name", [n for n in SAMPLES if not n.endswith((".xls", ".xlsx"))])
def test_committed_text_samples_are_what_the_generator_writes(name):
    assert (L.HERE / name).read_bytes() == SAMPLES[name].content


@pytest.mark.parametrize("name", list(SAMPLES))
def test_layout_detection_is_pinned(name):
    sample = SAMPLES[name]
    log = parse(name)
    assert log.kind == "time_series"
    for key, value in sample.detected.items():
        if key == "skipped_lines":
            assert [r["line"] for r in log.detected["skipped_rows"]] == value
        elif key == "units":
            for quantity, entry in value.items():
                assert log.detected["units"][quantity] == entry, quantity
        elif key == "columns":
            assert log.detected["columns"] == value
        else:
            assert log.detected[key] == value, key  # type: ignore[literal-required]
    for key, value in sample.metadata.items():
        assert log.metadata[key] == value


@pytest.mark.parametrize("name", list(SAMPLES))
def test_round_trip_gives_the_model_arrays_within_the_file_rounding(name):
    sample = SAMPLES[name]
    log = parse(name)
    res = sample.resolution
    slack = 1e-9  # float noise of the unit factors, far below any file's last digit
    assert log.samples == SIGNAL.t_s.size
    np.testing.assert_allclose(log.t_s, SIGNAL.t_s - SIGNAL.t_s[0], rtol=0, atol=res["time"] / 2 + slack)
    x_m = sample.expected_x_m if sample.expected_x_m is not None else SIGNAL.x_m
    absolute = log.x_m + log.detected["position_offset_m"]  # the parser centres the position
    shift = float(np.median(absolute - x_m))  # a rig's zero (60 mm, 32768 counts) is no error
    assert abs(shift - round(shift * 1e3) * 1e-3) <= res["position"]  # whole millimetres of rig zero
    np.testing.assert_allclose(absolute - shift, x_m, rtol=0, atol=res["position"] / 2 + slack)
    force = sample.expected_force_n if sample.expected_force_n is not None else SIGNAL.force_n
    np.testing.assert_allclose(log.force_n, force, rtol=0, atol=res["force"] / 2 + slack)
    assert log.detected["sign_convention"]["value"] == "compression_positive"
    if "velocity" in res:
        np.testing.assert_allclose(log.v_m_s, SIGNAL.v_m_s, rtol=0, atol=res["velocity"] / 2 + slack)
    if "temperature" in res:
        np.testing.assert_allclose(log.temperature_k, SIGNAL.temperature_k, rtol=0, atol=res["temperature"] / 2 + slack)


VARIANTS = {
    "position_falls": (True, False),
    "force_negative": (False, True),
    "both_turned": (True, True),
}


def _variant_samples() -> list[tuple[str, str]]:
    return [(name, variant) for name in SAMPLES for variant in VARIANTS]


@pytest.mark.parametrize(("name", "variant"), _variant_samples())
def test_every_layout_written_with_the_other_signs_comes_back_in_the_thesis_signs(name, variant):
    """Each layout class as a rig with position falling in compression, force negative in
    compression, or both would write it, read with the sample's own hints and the directions on
    auto: the gas force decides both axes, and the arrays are the model's (position up to the rig's
    zero) within the file's rounding."""
    position_falls, force_negative = VARIANTS[variant]
    base = SAMPLES[name]
    made = next(
        sample
        for make in L.MAKERS
        if (sample := make(L.turned(SIGNAL, position_falls, force_negative))) is not None and sample.name == name
    )
    log = parse_dyno_file(made.content, name, ParseHints(**made.hints))
    direction = log.detected["direction"]
    expected_ways = {
        "position_increases": "extension" if position_falls else "compression",
        "force_positive": "extension" if force_negative else "compression",
    }
    for axis, way in expected_ways.items():
        assert (direction[axis]["value"], direction[axis]["source"]) == (way, "detected"), (axis, direction)
    res = base.resolution
    slack = 1e-9
    x_m = base.expected_x_m if base.expected_x_m is not None else SIGNAL.x_m
    # centred on both sides: the means of the two roundings differ by up to half a step more
    np.testing.assert_allclose(log.x_m - log.x_m.mean(), x_m - x_m.mean(), rtol=0, atol=res["position"] + slack)
    force = base.expected_force_n if base.expected_force_n is not None else SIGNAL.force_n
    np.testing.assert_allclose(log.force_n, force, rtol=0, atol=res["force"] / 2 + slack)
    if "velocity" in res:
        np.testing.assert_allclose(log.v_m_s, SIGNAL.v_m_s, rtol=0, atol=res["velocity"] / 2 + slack)


def test_a_calibration_that_reads_force_negative_is_turned_by_auto_and_by_the_hint():
    sample = SAMPLES["raw_counts.csv"]
    hints = {**sample.hints, "scale": {**sample.hints["scale"], "force": -L.LOAD_N_PER_COUNT}}
    hints["offset"] = {**sample.hints["offset"], "force": 2048 * L.LOAD_N_PER_COUNT}
    content = (L.HERE / "raw_counts.csv").read_bytes()
    # the calibration reads force negative in compression: the gas force (about 23 N, pushing the
    # rod out) then reads negative, and auto turns the force
    auto = parse_dyno_file(content, "raw_counts.csv", ParseHints(**hints))
    assert auto.detected["direction"]["force_positive"] | {"evidence": ""} == {
        "value": "extension",
        "source": "detected",
        "evidence": "",
        "applied": "force negated",
    }
    np.testing.assert_allclose(auto.force_n, SIGNAL.force_n, atol=L.LOAD_N_PER_COUNT / 2 + 1e-9)
    log = parse_dyno_file(content, "raw_counts.csv", ParseHints(**hints, force_positive="extension"))
    assert log.detected["sign_convention"]["value"] == "compression_negative"
    np.testing.assert_allclose(log.force_n, SIGNAL.force_n, atol=L.LOAD_N_PER_COUNT / 2 + 1e-9)


def test_the_default_sheet_is_the_first_with_data():
    content = (L.HERE / "two_sheets_by_name.xlsx").read_bytes()
    log = parse_dyno_file(content, "two.xlsx")
    assert log.detected["sheet"] == "Run 1"
    np.testing.assert_allclose(log.force_n, SIGNAL.force_n, atol=0.05 + 1e-9)


# ---------------------------------------------------------------------------------- refusals


def refusal(content: bytes, name: str = "log.csv", **hints: object) -> DynoFormatError:
    with pytest.raises(DynoFormatError) as info:
        parse_dyno_file(content, name, ParseHints(**hints))
    return info.value


def sample_bytes(name: str) -> bytes:
    return (L.HERE / name).read_bytes()


def test_headerless_four_columns_without_a_mapping_names_the_line_and_the_option():
    err = refusal(sample_bytes("headerless_mapped.txt"))
    assert err.line == 1 and "ParseHints.columns" in err.message


def test_a_mapped_name_not_in_the_names_row_lists_the_names():
    err = refusal(sample_bytes("single_letters.csv"), columns={"time": "A", "force": "Load", "position": "C"})
    assert err.line == 1 and "ParseHints.columns['force']" in err.message and "'B'" in err.message


def test_a_mapped_number_past_the_last_column_names_it():
    err = refusal(sample_bytes("single_letters.csv"), columns={"time": 1, "force": 9, "position": 3})
    assert (err.line, err.column) == (1, 9) and "from 1 to 4" in err.message


def test_a_column_mapped_twice_is_refused():
    err = refusal(sample_bytes("single_letters.csv"), columns={"time": 1, "force": 2, "position": 2})
    assert err.column == 2 and "map each column once" in err.message


def test_a_name_mapping_in_a_headerless_file_asks_for_numbers():
    err = refusal(sample_bytes("headerless_mapped.txt"), columns={"force": "Force", "time": 2, "position": 4})
    assert "column's number" in err.message and "ParseHints.columns['force']" in err.message


def test_raw_counts_without_a_scale_name_the_column_and_the_scale_option():
    err = refusal(sample_bytes("raw_counts.csv"))
    assert (err.line, err.column) == (1, 2) and "ParseHints.scale['position']" in err.message


def test_a_bad_sample_rate_cell_names_line_and_column():
    content = sample_bytes("sample_rate_column.csv").replace(b",256\n", b",fast\n", 1)
    err = refusal(content)
    assert (err.line, err.column) == (2, 3) and "ParseHints.sample_rate_hz" in err.message


def test_an_unknown_sheet_names_the_sheets_and_the_option():
    err = refusal(sample_bytes("two_sheets_by_name.xlsx"), "two.xlsx", sheet="Run 3")
    assert "'Run 1', 'Run 2'" in err.message and "ParseHints.sheet" in err.message
    err = refusal(sample_bytes("two_sheets_by_name.xlsx"), "two.xlsx", sheet=3)
    assert "from 1 to 2" in err.message


def test_a_bad_cell_in_an_xls_names_its_row_and_column():
    import xlrd  # noqa: F401 - the reader the parser uses

    xlwt = pytest.importorskip("xlwt")
    import io

    book = xlwt.Workbook()
    ws = book.add_sheet("S")
    for j, name in enumerate(["Time (s)", "Position (mm)", "Force (N)"]):
        ws.write(0, j, name)
    for k in range(20):
        ws.write(k + 1, 0, k * 0.01)
        ws.write(k + 1, 1, float(k))
        ws.write(k + 1, 2, "n/a" if k == 7 else float(k * k))
    buffer = io.BytesIO()
    book.save(buffer)
    err = refusal(buffer.getvalue(), "old.xls")
    assert (err.line, err.column) == (9, 3)


@pytest.mark.parametrize(
    ("hints", "where"),
    [
        ({"units": {"force": "mm"}}, "units"),
        ({"units": {"force": "furlong"}}, "units"),
        ({"columns": {"forse": 2}}, "columns"),
        ({"columns": {"force": 0}}, "columns"),
        ({"scale": {"force": 0.0}}, "scale"),
        ({"offset": {"position": float("nan")}}, "offset"),
        ({"sheet": 0}, "sheet"),
    ],
)
def test_bad_hints_are_refused_naming_the_field_and_key(hints, where):
    with pytest.raises(ValidationError) as info:
        ParseHints(**hints)
    error = info.value.errors()[0]
    assert error["loc"][0] == where
    key = next(iter(hints[where])) if isinstance(hints[where], dict) else None
    if key is not None:
        assert key in str(error["loc"]) or key in error["msg"]


def test_units_mapping_replaces_the_file_unit_and_says_so():
    log = parse("force_kgf.csv", units={"force": "kp"})
    assert log.detected["units"]["force"] == {"unit": "kgf", "source": "hint (units)"}
    log = parse("force_kgf.csv", units={"force": "N"})
    assert log.detected["units"]["force"] == {"unit": "N", "source": "hint (units)", "file_said": "kgf"}
    np.testing.assert_allclose(log.force_n, SIGNAL.force_n / L.G0, atol=6e-4)


# ------------------------------------------------------------------------- units registry


@pytest.mark.parametrize(
    ("spelling", "quantity", "factor", "offset"),
    [
        ("lbs", "force", L.LBF_N, 0.0),
        ("lbf", "force", L.LBF_N, 0.0),
        ("[lb]", "force", L.LBF_N, 0.0),  # a pound on a load cell is its weight
        ("kgf", "force", L.G0, 0.0),
        ("kp", "force", L.G0, 0.0),
        ("kg", "force", L.G0, 0.0),
        ("g", "force", L.G0 / 1000, 0.0),
        ("kN", "force", 1000.0, 0.0),
        ("in", "position", L.INCH_M, 0.0),
        ("(mm)", "position", 1e-3, 0.0),
        ("ips", "velocity", L.INCH_M, 0.0),
        ("in/s", "velocity", L.INCH_M, 0.0),
        ("cm/s", "velocity", 1e-2, 0.0),
        ("mm/s", "velocity", 1e-3, 0.0),
        ("ms", "time", 1e-3, 0.0),
        ("°C", "temperature", 1.0, 273.15),
        ("F", "temperature", 5 / 9, 273.15 - 32 * 5 / 9),
        ("bar", "pressure", 1e5, 0.0),
        ("psi", "pressure", L.LBF_N / L.INCH_M**2, 0.0),
        ("kHz", "sample_rate", 1000.0, 0.0),
    ],
)
def test_rig_spellings_convert_by_the_exact_definitions(spelling, quantity, factor, offset):
    from app.core.units import to_si

    got_factor, got_offset = to_si(spelling, quantity)
    assert got_factor == pytest.approx(factor, rel=1e-15)
    assert got_offset == pytest.approx(offset, rel=1e-15, abs=1e-12)


def test_raw_and_wrong_units_are_no_units_of_the_quantity():
    from app.core.units import UnitError, is_raw, to_si
    from app.dyno.units import canonical

    assert is_raw("[V]") and is_raw("counts")
    assert canonical("force", "V") is None and canonical("position", "N") is None
    assert canonical("position", "furlong") is None  # pint knows it; no rig writes it
    with pytest.raises(UnitError, match="not a force unit"):
        to_si("mm", "force")


def test_setup_sheet_units_are_the_exact_definitions():
    from app.sheets.units import FORCE_UNITS, VELOCITY_UNITS

    assert pytest.approx({"N": 1.0, "lbf": L.LBF_N, "kgf": L.G0}, rel=1e-15) == FORCE_UNITS
    assert pytest.approx({"m/s": 1.0, "mm/s": 1e-3, "in/s": L.INCH_M}, rel=1e-15) == VELOCITY_UNITS


def test_a_preamble_of_a_thousand_lines_is_metadata():
    body = L.lines(L.fmt(SIGNAL.t_s, 6), L.fmt(SIGNAL.x_m * 1e3, 3), L.fmt(SIGNAL.force_n, 1), sep=",")
    preamble = [f"Channel {i} gain: {i * 0.5}" for i in range(1000)]
    log = parse_dyno_file(L.text([*preamble, "t,x,F", *body]), "long.csv")
    assert log.detected["header_line"] == 1001 and len(log.metadata) == 1000
    assert log.metadata["Channel 999 gain"] == "499.5"
    assert log.detected["columns"] == {"t": "time", "x": "position", "F": "force"}
    np.testing.assert_allclose(log.force_n, SIGNAL.force_n, atol=0.05 + 1e-9)


def test_an_unknown_unit_in_the_file_names_the_units_option():
    content = sample_bytes("force_kgf.csv").replace(b"Force (kgf)", b"Force [stone]", 1)
    err = refusal(content)
    assert (err.line, err.column) == (1, 3) and "ParseHints.units['force']" in err.message
    log = parse_dyno_file(content, "log.csv", ParseHints(units={"force": "kgf"}))
    assert log.detected["units"]["force"] == {"unit": "kgf", "source": "hint (units)", "file_said": "stone"}


def test_a_mapped_sample_rate_column_in_a_headerless_file_gives_the_time_base():
    content = sample_bytes("sample_rate_column.csv").split(b"\n", 1)[1]  # the names row dropped
    log = parse_dyno_file(
        content,
        "rate.csv",
        ParseHints(
            columns={"position": 1, "force": 2, "sample_rate": 3}, units={"position": "mm", "sample_rate": "Hz"}
        ),
    )
    assert log.detected["columns_source"] == "mapping" and log.detected["time_format"] == "sample-rate column"
    np.testing.assert_allclose(log.t_s, SIGNAL.t_s - SIGNAL.t_s[0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(log.force_n, SIGNAL.force_n, rtol=0, atol=0.05 + 1e-9)


def test_a_calibration_for_a_role_without_a_column_is_a_warning():
    log = parse("daq_preamble.csv", scale={"pressure": 2.0}, units={"temperature": "degF"})
    assert "ParseHints.scale['pressure'] ignored: the log has no pressure column" in log.detected["warnings"]
    assert "ParseHints.units['temperature'] ignored: the log has no temperature column" in log.detected["warnings"]


def test_a_peak_velocity_table_takes_a_force_and_velocity_calibration():
    """A table logged in load-cell counts (0.5 N a count, zero at count 100) and speed in tenths of
    the unit: the scale and offset apply to every column of the role; a role it has no column of
    is named as ignored."""
    content = (L.HERE.parent / "peak_velocity_si.csv").read_bytes()
    plain = parse_dyno_file(content, "pv.csv", ParseHints())
    lines = content.decode().splitlines()
    header, rows = lines[0], [line.split(";") for line in lines[1:] if line.strip()]

    def counts(cell: str) -> str:
        return f"{float(cell.replace(',', '.')) / 0.5 + 100:.0f}"

    raw = [header] + [";".join([f"{float(r[0].replace(',', '.')) * 10:g}", counts(r[1]), counts(r[2])]) for r in rows]
    hints = ParseHints(scale={"force": 0.5, "velocity": 0.1}, offset={"force": -50.0, "position": 1.0})
    log = parse_dyno_file("\n".join(raw).encode(), "pv.csv", hints)
    np.testing.assert_allclose(log.pv_velocity_m_s, plain.pv_velocity_m_s, rtol=1e-12)
    np.testing.assert_allclose(log.pv_compression_force_n, plain.pv_compression_force_n, atol=0.25 + 1e-9)
    np.testing.assert_allclose(log.pv_rebound_force_n, plain.pv_rebound_force_n, atol=0.25 + 1e-9)
    assert log.detected["calibration"]["force"] == {"scale": 0.5, "offset": -50.0}
    assert log.detected["warnings"] == ["ParseHints.offset['position'] ignored: the log has no position column"]


def test_a_sample_rate_column_beside_a_time_column_is_left_out():
    body = L.lines(
        L.fmt(SIGNAL.t_s, 6),
        L.fmt(SIGNAL.x_m * 1e3, 3),
        L.fmt(SIGNAL.force_n, 1),
        ["999"] + [""] * (SIGNAL.t_s.size - 1),
        sep=",",
    )
    log = parse_dyno_file(L.text(["Time [s],Position [mm],Force [N],Sample rate", *body]), "t.csv")
    assert log.detected["ignored_columns"]["Sample rate"] == "sample-rate column: the time column is used"
    assert "Sample rate" not in log.detected["columns"] and log.detected["time_format"] == "seconds"
    np.testing.assert_allclose(log.t_s, SIGNAL.t_s, rtol=0, atol=5e-7 + 1e-12)  # not 999 Hz


def test_tab_separated_text_under_a_xls_name_is_read_as_text():
    log = parse_dyno_file(sample_bytes("imperial.tsv"), "export.xls")
    assert log.detected["format"] == "delimited" and log.detected["separator"] == "tab"


def test_a_value_beyond_any_dyno_range_names_its_line_column_and_the_scale():
    content = sample_bytes("force_kgf.csv").split(b"\n")
    cells = content[40].split(b",")
    content[40] = b",".join([*cells[:2], b"1e300"])
    err = refusal(b"\n".join(content))
    assert (err.line, err.column) == (41, 3) and "ParseHints.scale" in err.message and "N after" in err.message
