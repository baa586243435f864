"""Setup sheets beyond the readers' bounds are refused naming the setting, before the work the
bound protects; sheets within them read as before (issue 10)."""

from __future__ import annotations

import pytest

from app.core.read_limits import ReadLimitExceeded, ReadLimits
from app.sheets import SheetError, read_setup_sheet
from app.sheets.source import load_source
from tests import attack_files as A

HEADER = "setup,damper,ls_compression_clicks,hs_compression_turns,ls_rebound_clicks,hs_rebound_turns"
ROW = "FL,cane-creek-double-barrel,12,2,12,2"


def _sheet_xlsx(rows: dict[int, dict[int, object]], dimension: str = "A1:F2") -> bytes:
    return A._archive([A.SHEET_HEAD.format(dimension=dimension), A.sheet_rows_xml(rows), A.SHEET_TAIL], "Setups")


def test_far_cell_refused_naming_columns_bound():
    """Guards against the 12 KB setup sheet with one cell at XFD20000, which the full (not
    read-only) load padded to 20,000 x 16,384 cells and took the API past 3.2 GB."""
    content = A.far_cell_sheet_xlsx()
    assert len(content) < 20_000
    with pytest.raises(ReadLimitExceeded) as caught:
        read_setup_sheet(content, "far.xlsx")
    assert (caught.value.limit, caught.value.line) == ("MAX_FILE_COLUMNS", 20000)


def test_declared_dimension_ignored_and_sheet_still_read():
    """A sheet declaring A1:XFD1048576 is read as the cells it holds: one setup, six columns."""
    sheet = read_setup_sheet(_sheet_xlsx(A.setup_rows(), "A1:XFD1048576"), "dim.xlsx")
    assert [row.setup for row in sheet.rows] == ["FL"] and len(sheet.columns) == 6


def test_csv_of_18279_columns_is_a_limit_not_an_internal_error():
    """Guards against the 500 of a setup-sheet CSV with 18,279 or more columns (beyond XFD, the
    column letter raised ValueError): it is refused naming MAX_FILE_COLUMNS before rows are built."""
    with pytest.raises(ReadLimitExceeded) as caught:
        read_setup_sheet(A.wide_csv(18_279), "wide.csv")
    assert (caught.value.limit, caught.value.kind, caught.value.line) == ("MAX_FILE_COLUMNS", "count", 1)
    assert "18279 columns" in caught.value.message


def test_wide_line_below_the_header_is_named():
    content = "\n".join([HEADER, ROW, ",".join(["x"] * 257)]).encode()
    with pytest.raises(ReadLimitExceeded) as caught:
        read_setup_sheet(content, "s.csv")
    assert (caught.value.limit, caught.value.line) == ("MAX_FILE_COLUMNS", 3)
    narrow = "\n".join([HEADER, ROW, ",".join([""] * 255)]).encode()  # 255 separators: 256 cells, allowed
    assert len(read_setup_sheet(narrow, "s.csv").rows) == 1


def test_csv_rows_bound_counted_before_decoding():
    limits = ReadLimits(max_sheet_rows=100)
    fits = "\n".join([HEADER, ROW, *(["# note"] * 98)]).encode()
    assert len(read_setup_sheet(fits, "s.csv", limits=limits).rows) == 1
    over = "\r\n".join([HEADER, ROW, *(["# note"] * 99)]).encode()
    with pytest.raises(ReadLimitExceeded, match="at most MAX_SHEET_ROWS = 100") as caught:
        read_setup_sheet(over, "s.csv", limits=limits)
    assert caught.value.limit == "MAX_SHEET_ROWS"


def test_filled_row_past_the_bound_refused_empty_rows_ignored():
    """Spreadsheet programs write formatted empty rows far down a sheet: those are skipped; a
    filled row past MAX_SHEET_ROWS is refused (before, rows past 20,000 were silently dropped)."""
    limits = ReadLimits(max_sheet_rows=100)
    rows = A.setup_rows()
    body = A.sheet_rows_xml(rows) + "".join(f'<row r="{r}"/>' for r in range(200, 260))
    empty_tail = A._archive([A.SHEET_HEAD.format(dimension="A1:F259"), body, A.SHEET_TAIL], "Setups")
    assert len(read_setup_sheet(empty_tail, "s.xlsx", limits=limits).rows) == 1
    rows[150] = {1: "RR"}
    with pytest.raises(ReadLimitExceeded, match="a filled row at row 150") as caught:
        load_source(_sheet_xlsx(rows), "s.xlsx", limits)
    assert caught.value.limit == "MAX_SHEET_ROWS"


def test_bomb_refused_before_inflating():
    """Guards against the zip bomb on the setup-sheet endpoint (one huge inline string)."""
    content = A.inline_string_bomb_xlsx(3_000_000, chunk_bytes=1_000_000)
    with pytest.raises(ReadLimitExceeded) as caught:
        read_setup_sheet(content, "bomb.xlsx", limits=ReadLimits(max_xlsx_uncompressed_bytes=2_000_000))
    assert (caught.value.limit, caught.value.kind) == ("MAX_XLSX_UNCOMPRESSED_BYTES", "size")


def test_streamed_workbook_still_names_bad_cells():
    """Read-only streaming keeps the row and column of a bad cell in the error."""
    rows = A.setup_rows()
    rows[2][3] = "soft"
    with pytest.raises(SheetError) as caught:
        read_setup_sheet(_sheet_xlsx(rows), "s.xlsx")
    assert (caught.value.row, caught.value.column) == (2, "C")
