"""Provenance kinds of a damper's values (issue 14 item 3)."""

from __future__ import annotations

import json

import pytest

from app.physics import DamperInputError, load_preset, parse_damper
from app.physics.provenance import check_provenance, mark_calibrated, provenance_by_kind, provenance_kind

PRESET = "cane-creek-double-barrel"


def _with_provenance(notes: dict[str, str]) -> object:
    data = json.loads(load_preset(PRESET).model_dump_json())
    data["provenance"] = data["provenance"] | notes
    return parse_damper(data)


def test_the_presets_notes_all_have_a_kind() -> None:
    damper = load_preset(PRESET)
    check_provenance(damper)
    groups = provenance_by_kind(damper)
    # 52 estimates: 40, the chamber lengths, compliance and oil's bulk modulus and gas (docs/physics.md 12.8),
    # each circuit's valve mass and damping (12.10) and its preload spread (12.11).
    assert len(groups["thesis"]) == 41 and len(groups["estimate"]) == 52
    # gas.length_m and the gas's charge temperature carry no note in the preset.
    assert "gas.length_m" in groups["unrecorded"]


@pytest.mark.parametrize(
    ("notes", "field", "says"),
    [
        ({"piston_diameter_m": "guessed from a photo"}, "parameters.provenance.piston_diameter_m", "begin with"),
        ({"rod_diameter_m": "measured " + "x" * 600}, "parameters.provenance.rod_diameter_m", "at most 500"),
    ],
)
def test_a_note_without_a_kind_or_a_value_is_refused_by_name(notes: dict[str, str], field: str, says: str) -> None:
    with pytest.raises(DamperInputError) as caught:
        check_provenance(_with_provenance(notes))
    assert caught.value.field == field
    assert says in caught.value.constraint


def test_a_note_that_names_no_value_is_kept_and_listed_apart() -> None:
    # What a damper edited from another carries (the preset's thread preload note on a click table).
    damper = _with_provenance({"piston_diamter_m": "measured", "name": "maker"})
    check_provenance(damper)
    groups = provenance_by_kind(damper)
    assert groups["not_a_value"] == ["piston_diamter_m", "name"]
    assert "piston_diamter_m" not in groups["measured"]


def test_kinds_are_read_whatever_the_case_and_punctuation() -> None:
    damper = _with_provenance({"piston_diameter_m": "Measured: calipers, 25.02 mm", "rod_diameter_m": "maker drawing"})
    groups = provenance_by_kind(damper)
    assert "piston_diameter_m" in groups["measured"] and "rod_diameter_m" in groups["maker"]
    assert provenance_kind("estimated") is None  # a kind is a word, not a prefix of one


def test_a_fitted_value_stops_calling_itself_an_estimate_and_a_refit_does_not_chain() -> None:
    before = {"piston_length_m": "estimate (leakage study 6.4.4)", "stroke_m": "thesis 5.2"}
    once = mark_calibrated(before, ["piston_length_m"], "calibration c1 from version 1")
    assert once["piston_length_m"] == "calibrated: calibration c1 from version 1 (was estimate (leakage study 6.4.4))"
    assert once["stroke_m"] == "thesis 5.2" and before["piston_length_m"].startswith("estimate")
    twice = mark_calibrated(once, ["piston_length_m"], "calibration c2 from version 2")
    assert twice["piston_length_m"] == "calibrated: calibration c2 from version 2 (was estimate (leakage study 6.4.4))"
