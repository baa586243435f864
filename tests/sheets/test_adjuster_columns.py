"""Setup-sheet rows whose damper counts its adjusters from the other end (``counts_from`` override
columns, issue 14 item 2): the row's settings are read as that damper's maker counts them."""

from __future__ import annotations

import numpy as np
import pytest

from app.sheets import SheetError, evaluate, read_setup_sheet

PRESET = "cane-creek-double-barrel"
HEADER = "setup,damper,ls_compression_clicks,hs_compression_turns,ls_rebound_clicks,hs_rebound_turns"
COUNTS = "valves.compression.low_speed_adjuster.counts_from,valves.compression.high_speed_adjuster.counts_from"


def _sheet(*rows: str) -> bytes:
    return ("\n".join([f"{HEADER},{COUNTS}", *rows]) + "\n").encode()


def test_a_row_counting_from_open_and_stiff_equals_the_mirrored_thesis_row():
    content = _sheet(f"thesis,{PRESET},4,1,12,2,,", f"mirrored,{PRESET},20,3,12,2,open,stiff")
    thesis, mirrored = evaluate(read_setup_sheet(content, "s.csv")).setups
    assert np.array_equal(np.array(thesis.compression_force_n), np.array(mirrored.compression_force_n))
    assert np.array_equal(np.array(thesis.rebound_force_n), np.array(mirrored.rebound_force_n))
    # Not the same numbers as the row read in the thesis's convention: the column took effect.
    plain = evaluate(read_setup_sheet(_sheet(f"plain,{PRESET},20,3,12,2,,"), "s.csv")).setups[0]
    assert not np.array_equal(np.array(plain.compression_force_n), np.array(mirrored.compression_force_n))


def test_a_setting_beyond_the_range_names_its_cell_and_the_end_counted_from():
    with pytest.raises(SheetError) as error:
        read_setup_sheet(_sheet(f"bad,{PRESET},25,2,12,2,open,"), "s.csv")
    assert (error.value.row, error.value.column) == (2, "C")
    assert "between 0 and 24 clicks" in error.value.message and "from open" in error.value.message


def test_an_unknown_end_names_its_cell():
    with pytest.raises(SheetError) as error:
        read_setup_sheet(_sheet(f"bad,{PRESET},12,2,12,2,shut,"), "s.csv")
    assert (error.value.row, error.value.column) == (2, "G")
    assert "'closed' or 'open'" in error.value.message
