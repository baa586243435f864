"""Dyno files beyond the readers' bounds are refused before the work the bound protects, naming
the setting; files within them read as before (issue 10: uploads that took the API down)."""

from __future__ import annotations

import io
import pickle
import zipfile

import pytest

from app.core.config import Settings
from app.core.read_limits import DEFAULT_LIMITS, SETTING_NAMES, ReadLimitExceeded, ReadLimits
from app.dyno.delimited import least_lines, split_lines
from app.dyno.model import DynoFormatError
from app.dyno.parse import parse_dyno_file
from app.dyno.xlsx import SheetSource
from tests import attack_files as A

CSV_HEAD = "Time [s],Position [mm],Force [N]\n"


def _log_lines(rows: int) -> str:
    return "".join(f"{i / 1000:.4f},{(i % 200) / 10:.3f},{(i % 50) * 3.0:.1f}\n" for i in range(rows))


def test_declared_dimension_is_ignored():
    """Guards against the 6 KB XLSX declaring A1:XFD1048576: openpyxl padded every row to the
    declared 16,384 columns; streamed with the dimension reset, rows are as wide as their cells."""
    source = SheetSource.from_bytes(A.declared_dimension_xlsx())
    assert len(source.rows) == 201
    assert {len(row) for row in source.rows} == {3}
    log = parse_dyno_file(A.declared_dimension_xlsx(), "dim.xlsx")
    assert log.samples == 200


def test_far_cell_refused_at_its_row():
    """Guards against a sheet with one cell at XFD20000 being padded out to 16,384 columns on
    every row: the row that holds it is refused naming MAX_FILE_COLUMNS."""
    with pytest.raises(ReadLimitExceeded) as caught:
        parse_dyno_file(A.far_cell_sheet_xlsx(), "far.xlsx")
    assert (caught.value.limit, caught.value.kind, caught.value.line) == ("MAX_FILE_COLUMNS", "count", 20000)
    assert "16384 columns" in caught.value.message


@pytest.mark.parametrize("bomb", ["inline", "shared"])
def test_member_beyond_uncompressed_budget_refused_before_reading(bomb):
    """Guards against the zip bomb (one huge inline or shared string): the member's declared size
    is checked before openpyxl opens the archive, so nothing is inflated."""
    string_bytes = 3_000_000
    content = (
        A.inline_string_bomb_xlsx(string_bytes, chunk_bytes=1_000_000)
        if bomb == "inline"
        else A.shared_string_bomb_xlsx(string_bytes)
    )
    assert len(content) < 100_000  # the point of a bomb: small on the wire
    limits = ReadLimits(max_xlsx_uncompressed_bytes=2_000_000)
    with pytest.raises(ReadLimitExceeded) as caught:
        parse_dyno_file(content, "bomb.xlsx", limits=limits)
    assert (caught.value.limit, caught.value.kind) == ("MAX_XLSX_UNCOMPRESSED_BYTES", "size")
    member = "sheet1.xml" if bomb == "inline" else "sharedStrings.xml"
    assert member in caught.value.message


def test_members_together_beyond_budget_refused():
    """Guards against spreading a bomb over many members each under the bound."""
    content = io.BytesIO()
    with zipfile.ZipFile(content, "w", zipfile.ZIP_DEFLATED) as z:
        for i in range(5):
            z.writestr(f"xl/media/pad{i}.bin", b"\0" * 500_000)
    with pytest.raises(ReadLimitExceeded, match="unpacks to 2500000 bytes in 5 members") as caught:
        parse_dyno_file(content.getvalue(), "pad.xlsx", limits=ReadLimits(max_xlsx_uncompressed_bytes=1_000_000))
    assert caught.value.limit == "MAX_XLSX_UNCOMPRESSED_BYTES"


def test_million_column_csv_refused_by_counting():
    """Guards against the 1,000,000-column CSV (14.5 s of splitting every candidate separator):
    the sampled line's separators are counted first and the file refused naming its line."""
    with pytest.raises(ReadLimitExceeded) as caught:
        parse_dyno_file(A.wide_csv(1_000_000), "wide.csv")
    assert (caught.value.limit, caught.value.line) == ("MAX_FILE_COLUMNS", 1)
    assert "1000000 columns" in caught.value.message


def test_one_wide_line_in_a_normal_table_is_named():
    """A table that reads with its separator but has one over-wide line deep inside (outside the
    detection's sample) is refused at that line, before any data row is split."""
    lines = (CSV_HEAD + _log_lines(5000)).splitlines()
    lines[2500] = ",".join(["1"] * 300)
    with pytest.raises(ReadLimitExceeded) as caught:
        parse_dyno_file("\n".join(lines).encode(), "log.csv")
    assert (caught.value.limit, caught.value.line) == ("MAX_FILE_COLUMNS", 2501)


@pytest.mark.parametrize("ending", ["\n", "\r\n", "\r"])
def test_rows_bound_counted_before_splitting(ending):
    """A text file of more lines than MAX_DYNO_ROWS is refused before it is decoded or split, for
    every line ending; one of exactly that many lines still parses."""
    limits = ReadLimits(max_dyno_rows=2001)
    fits = (CSV_HEAD + _log_lines(2000)).replace("\n", ending).encode()
    assert parse_dyno_file(fits, "ok.csv", limits=limits).samples == 2000
    over = (CSV_HEAD + _log_lines(2001)).replace("\n", ending).encode()
    with pytest.raises(ReadLimitExceeded, match="2002 rows; at most MAX_DYNO_ROWS = 2001") as caught:
        parse_dyno_file(over, "over.csv", limits=limits)
    assert caught.value.limit == "MAX_DYNO_ROWS"


def test_mixed_line_ends_counted_exactly_after_the_cheap_bound():
    """The count before splitting is a lower bound (max of the two line-end characters); lines
    ending alternately in \\n and \\r pass it and are still refused once split."""
    text = "".join(f"{i},{i * 2}" + ("\n" if i % 2 else "\r") for i in range(30))
    assert least_lines(text) == 15 and len(split_lines(text)) == 30
    with pytest.raises(ReadLimitExceeded, match="30 rows"):
        parse_dyno_file(text.encode(), "mixed.csv", limits=ReadLimits(max_dyno_rows=20))


def test_xlsx_rows_beyond_bound_refused():
    rows = A.dyno_rows(300)
    content = A._archive([A.SHEET_HEAD.format(dimension="A1:C301"), A.sheet_rows_xml(rows), A.SHEET_TAIL], "Log")
    assert parse_dyno_file(content, "ok.xlsx", limits=ReadLimits(max_dyno_rows=301)).samples == 300
    with pytest.raises(ReadLimitExceeded, match="a filled row at row 201: more than 200") as caught:
        parse_dyno_file(content, "long.xlsx", limits=ReadLimits(max_dyno_rows=200))
    assert caught.value.limit == "MAX_DYNO_ROWS"


def test_limit_error_keeps_its_fields_across_processes():
    """Guards against losing the setting's name on the way back from the reader process: the
    exception has keyword-only fields, which plain exception pickling drops."""
    error = ReadLimitExceeded("too wide", limit="MAX_FILE_COLUMNS", kind="count", line=7)
    again = pickle.loads(pickle.dumps(error))
    assert (again.message, again.limit, again.kind, again.line, str(again)) == (
        "too wide",
        "MAX_FILE_COLUMNS",
        "count",
        7,
        "line 7: too wide",
    )


def test_settings_and_reader_defaults_agree():
    """Each bound is one setting of the same name and default, so the service passes what the
    readers document."""
    settings = Settings()
    for name, setting in SETTING_NAMES.items():
        assert getattr(settings, name) == getattr(DEFAULT_LIMITS, name), setting
        assert Settings.model_fields[name].description
        assert name.upper() == setting


def test_streamed_row_that_ends_early_names_the_empty_cell():
    """Guards against a regression of streaming without the declared dimension: a row whose last
    cell is missing must still read as an empty cell at its line and column, as it did when
    openpyxl padded every row to the sheet's width."""
    rows = A.dyno_rows(300)
    del rows[50][3]
    content = A._archive([A.SHEET_HEAD.format(dimension="A1:C301"), A.sheet_rows_xml(rows), A.SHEET_TAIL], "Log")
    with pytest.raises(DynoFormatError, match="expected a number, got an empty cell") as caught:
        parse_dyno_file(content, "gap.xlsx")
    assert (caught.value.line, caught.value.column) == (50, 3)
