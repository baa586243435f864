"""Setup sheets: template -> filled in -> read -> evaluated -> written, read back with openpyxl.

Numbers are checked against direct app.physics solves of the same row (peak_velocity_diagram for
the forces, simulate for the knee velocities and the energy), so the batched sheet solve and the
single-configuration paths must agree.
"""

from __future__ import annotations

import csv
import io
import math

import numpy as np
import openpyxl
import pytest

from app.physics import (
    AdjusterSettings,
    Effects,
    PeakVelocitySeries,
    SineMotion,
    SolverOptions,
    load_preset,
    parse_damper,
    preset_data,
    simulate,
)
from app.physics.diagrams import peak_velocity_diagram
from app.sheets import (
    SheetError,
    SheetSolveError,
    evaluate,
    read_setup_sheet,
    template_xlsx,
    write_result_csv,
    write_result_xlsx,
)

PRESET = "cane-creek-double-barrel"
SPRING = "valves.compression.spring_stiffness_n_m"
VELOCITIES_M_S = (0.025, 0.05, 0.1, 0.2, 0.3)
LBF_N = 4.4482216152605  # 1 lbf [N], by definition
INCH_M = 0.0254  # 1 in [m], by definition
HEADER = "setup,damper,ls_compression_clicks,hs_compression_turns,ls_rebound_clicks,hs_rebound_turns"


def _book(content: bytes) -> openpyxl.Workbook:
    return openpyxl.load_workbook(io.BytesIO(content))


def _save(book: openpyxl.Workbook) -> bytes:
    stream = io.BytesIO()
    book.save(stream)
    return stream.getvalue()


def _header_index(sheet, name: str) -> int:
    return [cell.value for cell in sheet[1]].index(name) + 1


@pytest.fixture(scope="module")
def filled() -> bytes:
    """The template with FL's low-speed compression at 4 clicks, RR's low-speed rebound at 20
    clicks and an override column that stiffens FR's compression valve spring."""
    book = _book(template_xlsx())
    setups = book["Setups"]
    assert [setups.cell(row=r, column=1).value for r in range(2, 6)] == ["FL", "FR", "RL", "RR"]
    setups.cell(row=2, column=_header_index(setups, "ls_compression_clicks"), value=4)
    setups.cell(row=5, column=_header_index(setups, "ls_rebound_clicks"), value=20)
    column = setups.max_column + 1
    setups.cell(row=1, column=column, value=SPRING)
    setups.cell(row=3, column=column, value=30_000.0)
    return _save(book)


@pytest.fixture(scope="module")
def round_trip(filled):
    sheet = read_setup_sheet(filled, "setups.xlsx")
    result = evaluate(sheet)
    return sheet, result, write_result_xlsx(sheet, result)


def _series(velocities_m_s, amplitude_m=0.013, steps_per_cycle=400) -> PeakVelocitySeries:
    return PeakVelocitySeries(
        amplitudes_m=[amplitude_m] * len(velocities_m_s),
        frequencies_hz=[v / (2 * math.pi * amplitude_m) for v in velocities_m_s],
        steps_per_cycle=steps_per_cycle,
    )


def _result_row(sheet, setup: str) -> dict[str, object]:
    header = [cell.value for cell in sheet[1]]
    for row in sheet.iter_rows(min_row=2, values_only=True):
        if row[0] == setup:
            return dict(zip(header, row, strict=True))
    raise AssertionError(setup)


def test_template_has_the_corners_options_and_instructions():
    book = _book(template_xlsx())
    assert book.sheetnames == ["Setups", "Options", "Instructions"]
    header = [cell.value for cell in book["Setups"][1]]
    assert header[:6] == HEADER.split(",")
    options = {row[0]: row[1] for row in book["Options"].iter_rows(min_row=2, values_only=True)}
    assert options == {
        "velocities": "0.025; 0.05; 0.1; 0.2; 0.3",
        "velocity_unit": "m/s",
        "force_unit": "N",
        "amplitude_mm": 13,
        "steps_per_cycle": 400,
    }
    documented = {row[0] for row in book["Instructions"].iter_rows(values_only=True)}
    assert set(header) | set(options) | {SPRING, "effects.inertia"} <= documented


def test_result_cells_equal_a_direct_solve_of_the_row(round_trip):
    _, _, content = round_trip
    setups = _book(content)["Setups"]
    fl = _result_row(setups, "FL")
    settings = AdjusterSettings(ls_compression_clicks=4)
    direct = peak_velocity_diagram(load_preset(PRESET), settings, _series(VELOCITIES_M_S), Effects())
    for i, v in enumerate(VELOCITIES_M_S):
        assert isinstance(fl[f"F_comp@{v:g} m/s [N]"], float)
        assert fl[f"F_comp@{v:g} m/s [N]"] == pytest.approx(direct.compression_force_n[i], rel=1e-9)
        assert fl[f"F_reb@{v:g} m/s [N]"] == pytest.approx(direct.rebound_force_n[i], rel=1e-9)
    middle_test = SineMotion(amplitude_m=0.013, frequency_hz=0.1 / (2 * math.pi * 0.013), steps_per_cycle=400)
    middle = simulate(load_preset(PRESET), settings, middle_test)
    assert fl["energy@0.1 m/s [J]"] == pytest.approx(middle.summary["energy_per_cycle_j"], rel=1e-9)
    assert fl["energy@0.1 m/s [J]"] > 0
    assert fl["knee_v_comp [m/s]"] == pytest.approx(middle.summary["knee_velocity_compression_m_s"], rel=1e-12)
    assert fl["knee_v_reb [m/s]"] == pytest.approx(middle.summary["knee_velocity_rebound_m_s"], rel=1e-12)


def test_override_column_reaches_the_solve(round_trip):
    sheet, result, content = round_trip
    assert sheet.rows[1].overrides == {SPRING: 30_000.0} and sheet.rows[0].overrides == {}
    data = preset_data(PRESET)
    data["valves"]["compression"]["spring_stiffness_n_m"] = 30_000.0
    direct = peak_velocity_diagram(parse_damper(data), AdjusterSettings(), _series(VELOCITIES_M_S), Effects())
    fr = _result_row(_book(content)["Setups"], "FR")
    assert fr[SPRING] == 30_000.0
    for i, v in enumerate(VELOCITIES_M_S):
        assert fr[f"F_comp@{v:g} m/s [N]"] == pytest.approx(direct.compression_force_n[i], rel=1e-9)
    # The edited rows differ from the untouched one where their adjuster acts.
    by_setup = {s.setup: s for s in result.setups}
    assert not np.allclose(by_setup["FL"].compression_force_n, by_setup["RL"].compression_force_n)
    assert not np.allclose(by_setup["RR"].rebound_force_n, by_setup["RL"].rebound_force_n)
    np.testing.assert_array_equal(by_setup["RR"].compression_force_n, by_setup["RL"].compression_force_n)


def test_charts_sheet_has_one_series_per_setup_and_the_other_sheets_stay(round_trip):
    _, _, content = round_trip
    book = _book(content)
    assert book.sheetnames == ["Setups", "Options", "Instructions", "Charts"]
    charts = book["Charts"]
    (chart,) = charts._charts
    assert len(chart.series) == 4
    titles = [charts[s.tx.strRef.f.split("!")[1]].value for s in chart.series]
    assert titles == ["FL [N]", "FR [N]", "RL [N]", "RR [N]"]
    data = list(charts.iter_rows(min_row=2, values_only=True))
    velocities = [row[0] for row in data]
    assert velocities == [-0.3, -0.2, -0.1, -0.05, -0.025, 0.025, 0.05, 0.1, 0.2, 0.3]
    assert all(row[1] < 0 for row in data[:5]) and all(row[1] > 0 for row in data[5:])


def test_a_result_workbook_reads_back_and_rewrites_its_result_columns(round_trip):
    sheet, result, content = round_trip
    again = read_setup_sheet(content, "result.xlsx")
    assert again.rows == sheet.rows
    rewritten = _book(write_result_xlsx(again, evaluate(again)))["Setups"]
    header = [cell.value for cell in rewritten[1]]
    assert len(header) == len(set(header)) == 8 + len(result.headers)


def _options_sheet(velocities: str, velocity_unit: str, force_unit: str) -> bytes:
    book = _book(template_xlsx())
    options = book["Options"]
    for row in options.iter_rows(min_row=2):
        name = row[0].value
        row[1].value = {"velocities": velocities, "velocity_unit": velocity_unit, "force_unit": force_unit}.get(
            name, row[1].value
        )
    return _save(book)


def test_units_convert_at_the_sheet_edge():
    si = evaluate(read_setup_sheet(_options_sheet("0.0254; 0.0508; 0.1016", "m/s", "N"), "si.xlsx"))
    imperial_sheet = read_setup_sheet(_options_sheet("1; 2; 4", "in/s", "lbf"), "imperial.xlsx")
    imperial = evaluate(imperial_sheet)
    assert imperial.headers[0] == "F_comp@1 in/s [lbf]" and "knee_v_reb [in/s]" in imperial.headers
    content = write_result_xlsx(imperial_sheet, imperial)
    row = _result_row(_book(content)["Setups"], "FL")
    expected = si.setups[0]
    for i, v in enumerate((1, 2, 4)):
        assert row[f"F_comp@{v} in/s [lbf]"] * LBF_N == pytest.approx(expected.compression_force_n[i], rel=1e-9)
        assert row[f"F_reb@{v} in/s [lbf]"] * LBF_N == pytest.approx(expected.rebound_force_n[i], rel=1e-9)
    assert row["knee_v_comp [in/s]"] * INCH_M == pytest.approx(expected.knee_velocity_compression_m_s, rel=1e-12)
    assert row["energy@2 in/s [J]"] == pytest.approx(expected.energy_per_cycle_j, rel=1e-9)


def _csv_sheet(*rows: str, options: str = "") -> bytes:
    return (options + "\n".join([HEADER + f",{SPRING}", *rows]) + "\n").encode()


def test_a_monitored_evaluation_reports_its_batch_and_gives_the_same_result():
    """Guards against a setup-sheet job whose progress jumped from 0.1 to 1 and whose cancel
    waited for the whole batch: evaluate hands its monitor to the batched solve, block by block."""
    from app.physics import Effects, load_preset
    from app.physics.packing import pack
    from app.sheets.batch import peak_velocity_batch

    sheet = read_setup_sheet(_csv_sheet(*(f"S{i},{PRESET},{i},2,{24 - i},2," for i in range(12))), "s.csv")
    plain = evaluate(sheet)
    calls: list[float] = []
    watched = evaluate(sheet, monitor=calls.append)
    assert [s.cells for s in watched.setups] == [s.cells for s in plain.setups]
    assert calls[-1] == 1.0 and calls == sorted(calls) and all(0.0 <= f <= 1.0 for f in calls)

    rows = np.stack(
        [pack(load_preset(PRESET), AdjusterSettings(ls_compression_clicks=c), Effects()) for c in (0, 8, 16)]
    )
    series = sheet.options.series()
    whole = peak_velocity_batch(rows, series)
    blocks: list[float] = []
    split = peak_velocity_batch(rows, series, max_step_bytes=1, monitor=blocks.append)  # one pair a block
    assert np.array_equal(split.compression_force_n, whole.compression_force_n)
    assert np.array_equal(split.summaries, whole.summaries)
    assert len(blocks) > rows.shape[0] * len(series.tests()) and blocks == sorted(blocks) and blocks[-1] == 1.0


def test_a_csv_sheet_works_the_same(round_trip):
    _, xlsx_result, _ = round_trip
    content = _csv_sheet(
        f"FL,{PRESET},4,2,12,2,", f"FR,{PRESET},12,2,12,2,30000", f"RL,{PRESET},12,2,12,2,", f"RR,{PRESET},12,2,20,2,"
    )
    sheet = read_setup_sheet(content, "setups.csv")
    assert sheet.kind == "csv" and [r.row for r in sheet.rows] == [2, 3, 4, 5]
    result = evaluate(sheet)
    numbers = [header for header in result.headers if header != "warnings"]
    for mine, theirs in zip(result.setups, xlsx_result.setups, strict=True):
        assert [mine.cells[h] for h in numbers] == pytest.approx([theirs.cells[h] for h in numbers], rel=1e-12)
    text = write_result_csv(sheet, result)
    assert text.startswith("# velocities=0.025; 0.05; 0.1; 0.2; 0.3\n")
    lines = [line for line in text.splitlines() if not line.startswith("#")]
    table = list(csv.DictReader(lines))
    assert float(table[0]["F_comp@0.05 m/s [N]"]) == result.setups[0].compression_force_n[1]

    def content_of(rows):
        return [(r.setup, r.damper, r.settings, r.overrides, r.notes) for r in rows]

    again = read_setup_sheet(text.encode(), "result.csv")  # the option lines shift the rows
    assert content_of(again.rows) == content_of(sheet.rows) and again.options == sheet.options
    book = _book(write_result_xlsx(sheet, result))
    assert book.sheetnames == ["Setups", "Options", "Instructions", "Charts"]
    assert _result_row(book["Setups"], "FR")[SPRING] == 30000


def test_csv_options_and_a_semicolon_export_with_decimal_commas():
    content = (
        "# velocity_unit=mm/s\n# velocities=50; 150\n# amplitude_mm=10\n"
        "setup;damper;ls_compression_clicks;hs_compression_turns;ls_rebound_clicks;hs_rebound_turns\n"
        f"FL;{PRESET};12;2,5;12;2\n"
    ).encode()
    sheet = read_setup_sheet(content, "export.csv")
    assert sheet.options.velocities == (50.0, 150.0) and sheet.options.amplitude_mm == 10.0
    assert sheet.rows[0].row == 5 and sheet.rows[0].settings["hs_compression_turns"] == 2.5
    result = evaluate(sheet)
    direct = peak_velocity_diagram(
        load_preset(PRESET),
        AdjusterSettings(hs_compression_turns=2.5),
        _series([0.05, 0.15], amplitude_m=0.010),
        Effects(),
    )
    np.testing.assert_allclose(result.setups[0].compression_force_n, direct.compression_force_n, rtol=1e-9)


def test_saved_dampers_resolve_through_the_callers_function_and_bring_their_ranges():
    short = load_preset(PRESET).model_dump(mode="json")
    short["valves"]["compression"]["low_speed_adjuster"]["click_range"] = 10
    saved = {"d-42": short}
    ok = read_setup_sheet(_csv_sheet("FL,d-42,8,2,12,2,"), "s.csv", saved.get)
    assert ok.rows[0].damper == "d-42" and evaluate(ok, saved.get).setups[0].setup == "FL"
    with pytest.raises(SheetError) as error:
        read_setup_sheet(_csv_sheet("FL,d-42,12,2,12,2,"), "s.csv", saved.get)
    assert (error.value.row, error.value.column) == (2, "C") and "between 0 and 10 clicks" in error.value.message
    with pytest.raises(SheetError) as error:
        read_setup_sheet(_csv_sheet(f"FL,{PRESET},12,2,12,2,", "FR,d-43,12,2,12,2,"), "s.csv", saved.get)
    assert (error.value.row, error.value.column, error.value.header) == (3, "B", "damper")
    assert "'d-43'" in error.value.message and "saved damper" in error.value.message


def _xlsx_with(row: int, header: str, value: object) -> bytes:
    book = _book(template_xlsx())
    setups = book["Setups"]
    setups.cell(row=row, column=_header_index(setups, header)).value = value  # None clears the cell
    return _save(book)


@pytest.mark.parametrize(
    ("content", "filename", "row", "column", "words"),
    [
        (
            _xlsx_with(4, "ls_compression_clicks", "soft"),
            "s.xlsx",
            4,
            "C",
            "expected a whole number of clicks, got 'soft'",
        ),
        (_xlsx_with(3, "ls_rebound_clicks", 12.5), "s.xlsx", 3, "E", "expected a whole number of clicks, got 12.5"),
        (_xlsx_with(2, "hs_compression_turns", "two"), "s.xlsx", 2, "D", "expected a number of turns"),
        (_xlsx_with(3, "ls_compression_clicks", 30), "s.xlsx", 3, "C", "must be between 0 and 24 clicks (got 30)"),
        (_xlsx_with(5, "hs_rebound_turns", 4.5), "s.xlsx", 5, "F", "must be between 0 and 4 turns"),
        (_xlsx_with(2, "ls_rebound_clicks", -1), "s.xlsx", 2, "E", "greater than or equal to 0"),
        (_xlsx_with(4, "damper", "cane-creek"), "s.xlsx", 4, "B", "did you mean 'cane-creek-double-barrel'?"),
        (_xlsx_with(2, "setup", None), "s.xlsx", 2, "A", "empty cell"),
        (_xlsx_with(3, "setup", "FL"), "s.xlsx", 3, "A", "already named in row 2"),
        (_csv_sheet(f"FL,{PRESET},12,2,12,2,abc"), "s.csv", 2, "G", "expected a number"),
        (_csv_sheet(f"FL,{PRESET},12,2,12,2,-5"), "s.csv", 2, "G", "greater than 0"),
        (
            _csv_sheet(f"FL,{PRESET},12,2,12,2,", options="# amplitude_mm=40\n"),
            "s.csv",
            3,
            "B",
            "exceeds half the stroke",
        ),
        (
            (HEADER + ",valves.compression.spring_stiffnes_n_m\n" + f"FL,{PRESET},12,2,12,2,1\n").encode(),
            "s.csv",
            1,
            "G",
            f"unknown column; did you mean {SPRING!r}?",
        ),
        (
            (HEADER.replace("ls_rebound_clicks", "ls_rebound_click") + f"\nFL,{PRESET},12,2,12,2\n").encode(),
            "s.csv",
            1,
            "E",
            "did you mean 'ls_rebound_clicks'?",
        ),
        (
            (HEADER.replace(",hs_rebound_turns", "") + f"\nFL,{PRESET},12,2,12\n").encode(),
            "s.csv",
            1,
            None,
            "missing required column 'hs_rebound_turns'",
        ),
        (b"", "s.csv", 1, None, "the sheet is empty"),
        (b"\n\n", "s.xlsx.csv", 1, None, "the sheet is empty"),
        ((HEADER + "\n").encode(), "s.csv", 2, None, "no setup rows"),
    ],
    ids=[
        "word-for-clicks",
        "fractional-clicks",
        "word-for-turns",
        "clicks-out-of-range",
        "turns-out-of-range",
        "negative-clicks",
        "unknown-preset",
        "empty-setup",
        "duplicate-setup",
        "bad-override-number",
        "override-rejected-by-the-model",
        "amplitude-beyond-stroke",
        "unknown-path-column",
        "typo-in-a-required-column",
        "missing-column",
        "empty-file",
        "blank-file",
        "header-only",
    ],
)
def test_bad_sheets_name_the_row_and_column(content, filename, row, column, words):
    with pytest.raises(SheetError) as error:
        read_setup_sheet(content, filename)
    assert (error.value.row, error.value.column) == (row, column), str(error.value)
    assert words in error.value.message, str(error.value)
    if column:
        assert str(error.value).startswith(f"row {row}, column {column} (")


def test_the_message_reads_as_the_issue_asks():
    with pytest.raises(SheetError) as error:
        read_setup_sheet(_xlsx_with(4, "ls_compression_clicks", "soft"), "s.xlsx")
    assert str(error.value) == "row 4, column C (ls_compression_clicks): expected a whole number of clicks, got 'soft'"


def test_an_empty_workbook_is_rejected():
    book = openpyxl.Workbook()
    book.active.title = "Setups"
    with pytest.raises(SheetError) as error:
        read_setup_sheet(_save(book), "empty.xlsx")
    assert error.value.row == 1 and "empty" in error.value.message


@pytest.mark.parametrize(
    ("name", "value", "words"),
    [
        ("velocity_unit", "km/h", "must be one of m/s, mm/s, in/s"),
        ("velocities", "0.1; fast", "'fast'"),
        ("force_unit", "kN", "must be one of N, lbf, kgf"),
        ("steps_per_cycle", 401, "even whole number"),
        ("amplitude_mm", 0, "positive amplitude"),
        # a sine of either made its frequency overflow on the worker
        ("velocities", "0.1; 1e300", "beyond the 100 m/s a solve takes"),
        ("amplitude_mm", 1e-300, "raise amplitude_mm"),
    ],
)
def test_bad_options_name_the_options_cell(name, value, words):
    book = _book(template_xlsx())
    options = book["Options"]
    (row,) = [r for r in options.iter_rows(min_row=2) if r[0].value == name]
    row[1].value = value
    with pytest.raises(SheetError) as error:
        read_setup_sheet(_save(book), "s.xlsx")
    assert (error.value.sheet, error.value.row, error.value.column) == ("Options", row[0].row, "B")
    assert words in error.value.message


def test_an_unknown_option_suggests_the_closest():
    with pytest.raises(SheetError) as error:
        read_setup_sheet(_csv_sheet(f"FL,{PRESET},12,2,12,2,", options="# velocity_units=mm/s\n"), "s.csv")
    assert error.value.row == 1 and "did you mean 'velocity_unit'?" in error.value.message


def test_a_monotube_batch_equals_its_single_diagram():
    """A monotube has no passage inertia, so the batched solve also splits time into chunks; the
    forces must still be those of the one-configuration diagram."""
    monotube = "cane-creek-double-barrel-monotube"
    sheet = read_setup_sheet(_csv_sheet(f"F,{monotube},6,1.5,18,3,", f"R,{PRESET},12,2,12,2,"), "s.csv")
    result = evaluate(sheet)
    settings = AdjusterSettings(
        ls_compression_clicks=6, hs_compression_turns=1.5, ls_rebound_clicks=18, hs_rebound_turns=3.0
    )
    direct = peak_velocity_diagram(load_preset(monotube), settings, _series(VELOCITIES_M_S), Effects())
    np.testing.assert_allclose(result.setups[0].compression_force_n, direct.compression_force_n, rtol=1e-9)
    np.testing.assert_allclose(result.setups[0].rebound_force_n, direct.rebound_force_n, rtol=1e-9)


def test_a_solve_that_does_not_converge_names_the_row_and_velocity():
    sheet = read_setup_sheet(_csv_sheet(f"FL,{PRESET},12,2,12,2,", f"FR,{PRESET},12,2,12,2,"), "s.csv")
    starved = SolverOptions(max_iterations=5, residual_tolerance=1e-300, step_tolerance=1e-300)
    with pytest.raises(SheetSolveError) as error:
        evaluate(sheet, solver_options=starved)
    assert (error.value.row, error.value.column) == (2, "B")
    assert error.value.velocity_m_s in VELOCITIES_M_S and "did not converge" in error.value.message


def test_options_above_the_header_of_a_workbook_read_back_from_its_result():
    """Options given as '# name=value' rows on the Setups sheet stay the only statement of them:
    the result must not add an Options sheet that would give them twice."""
    book = openpyxl.Workbook()
    setups = book.active
    setups.title = "Setups"
    setups.append(["# force_unit=kgf"])
    setups.append(HEADER.split(","))
    setups.append(["FL", PRESET, 12, 2, 12, 2])
    sheet = read_setup_sheet(_save(book), "inline.xlsx")
    assert sheet.options.force_unit == "kgf" and sheet.header_row == 2 and sheet.rows[0].row == 3
    result = write_result_xlsx(sheet, evaluate(sheet))
    assert "Options" not in _book(result).sheetnames
    again = read_setup_sheet(result, "result.xlsx")
    assert again.options == sheet.options
    filled_in = _book(result)["Setups"]
    row = dict(zip([cell.value for cell in filled_in[2]], [cell.value for cell in filled_in[3]], strict=True))
    assert row["F_comp@0.1 m/s [kgf]"] * 9.80665 == pytest.approx(evaluate(sheet).setups[0].compression_force_n[2])


def test_garbage_bytes_are_a_sheet_error_not_a_crash():
    """Guards the fuzzer's find: random bytes with a lone carriage return made the csv module raise
    its own error, which the service answered with 500 instead of 422."""
    with pytest.raises(SheetError):
        read_setup_sheet(b"\x9f\r9\x18\xd5\x9e\xf0\x13\xe6lG", "file")
    with pytest.raises(SheetError):
        read_setup_sheet(b'setup,damper\n"FL,cane\n', "file.csv")


def test_an_effects_friction_column_reaches_the_solve():
    """effects.friction (text) and friction_velocity_m_s override columns switch the smooth law on
    for their row only: at peak velocity v the force falls by F_fc (1 - tanh(v / v_f))."""
    header = HEADER + ",effects.friction,friction_velocity_m_s"
    content = (header + f"\nC,{PRESET},12,2,12,2,,\nS,{PRESET},12,2,12,2,smooth,0.05\n").encode()
    result = evaluate(read_setup_sheet(content, "friction.csv"))
    coulomb, smooth = (np.array(setup.compression_force_n) for setup in result.setups)
    velocities = np.array(VELOCITIES_M_S)
    np.testing.assert_allclose(coulomb - smooth, 38.0 * (1.0 - np.tanh(velocities / 0.05)), rtol=1e-9)


def test_an_effects_discharge_column_reaches_the_solve():
    """effects.discharge = reynolds on one row only: below the knee (0.025 m/s) the laminar drop adds
    force, above it (0.3 m/s, valve open) the two laws are within a few percent."""
    header = HEADER + ",effects.discharge,valves.compression.bleed_laminar_flow_coefficient"
    content = (header + f"\nC,{PRESET},12,2,12,2,,\nR,{PRESET},12,2,12,2,reynolds,0.1\n").encode()
    constant, reynolds = (np.array(s.compression_force_n) for s in evaluate(read_setup_sheet(content, "d.csv")).setups)
    assert reynolds[0] > constant[0]
    assert reynolds[-1] == pytest.approx(constant[-1], rel=0.05)
    with pytest.raises(SheetError) as error:
        read_setup_sheet(f"{header}\nbad,{PRESET},12,2,12,2,blasius,\n".encode(), "d.csv")
    assert "effects.discharge" in str(error.value)


def test_an_effects_seat_leakage_column_reaches_the_solve():
    """effects.seat_leakage on one row only: the seat leak carries flow the bleed would, so below the
    knee (0.025 m/s) the force is lower; with the Reynolds law on the same row it names the cell."""
    header = HEADER + ",effects.seat_leakage"
    content = (header + f"\nC,{PRESET},12,2,12,2,\nL,{PRESET},12,2,12,2,TRUE\n").encode()
    thesis, leaking = (np.array(s.compression_force_n) for s in evaluate(read_setup_sheet(content, "l.csv")).setups)
    assert leaking[0] < thesis[0]
    both = header + ",effects.discharge"
    with pytest.raises(SheetError) as error:
        evaluate(read_setup_sheet(f"{both}\nbad,{PRESET},12,2,12,2,TRUE,reynolds\n".encode(), "l.csv"))
    assert "effects.seat_leakage" in str(error.value)


def test_a_sheet_takes_the_oil_temperature_by_its_effect_columns():
    """A setup row at 80 C (effects.temperature, effects.temperature_k) has less force at every
    velocity than the same row at the preset's 22 C; a temperature without the switch names its cell."""
    header = HEADER + ",effects.temperature,effects.temperature_k"
    rows = [f"cold,{PRESET},12,2,12,2,,", f"hot,{PRESET},12,2,12,2,TRUE,353.15"]
    result = evaluate(read_setup_sheet(("\n".join([header, *rows]) + "\n").encode(), "s.csv"))
    cold, hot = result.setups
    assert all(h < c for h, c in zip(hot.compression_force_n, cold.compression_force_n, strict=True))
    assert all(abs(h) < abs(c) for h, c in zip(hot.rebound_force_n, cold.rebound_force_n, strict=True))
    with pytest.raises(SheetError) as error:  # refused as the sheet is read, before any solve
        read_setup_sheet(f"{header}\nbad,{PRESET},12,2,12,2,,353.15\n".encode(), "s.csv")
    assert str(error.value).startswith("row 2, column H (effects.temperature_k): is used only with effects.temperature")
