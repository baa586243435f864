"""The upload form's column mapping (issue 12, item 2): JSON form fields columns/units/scale/offset
and sheet reach the parser and the stored hints; a bad one is a 422 naming the field and the key."""

from __future__ import annotations

import json

import pytest

from tests.dyno import layout_samples as L

from .test_dyno_api import upload


def test_raw_counts_upload_with_mapping_scale_and_offset(stack):
    sample = next(s for s in L.samples(L.model_signal()) if s.name == "raw_counts.csv")
    form = {key: json.dumps(value) for key, value in sample.hints.items()}
    with stack.client("dyno-map-a") as client:
        created = upload(client, "raw_counts.csv", (L.HERE / "raw_counts.csv").read_bytes(), **form)
        assert created.status_code == 201, created.text
        body = created.json()
    detected = body["detected"]
    assert detected["mapping"] == {"position": "Disp [counts]", "force": "Load [counts]"}
    assert detected["calibration"]["force"] == {"scale": 0.5, "offset": -1024.0}
    assert detected["units"]["force"] == {"unit": "N", "source": "hint (units)"}
    assert body["samples"] == 480


def test_sheet_by_number_reaches_the_parser(stack):
    with stack.client("dyno-map-b") as client:
        content = (L.HERE / "two_sheets_by_number.xlsx").read_bytes()
        created = upload(client, "two.xlsx", content, sheet="2")
        assert created.status_code == 201, created.text
    assert created.json()["detected"]["sheet"] == "Run 2"


@pytest.mark.parametrize(
    ("form", "field", "key"),
    [
        ({"columns": "{not json"}, "columns", None),
        ({"columns": "[1, 2]"}, "columns", None),
        ({"columns": '{"forse": 2}'}, "columns", "forse"),
        ({"columns": '{"force": 0}'}, "columns", "force"),
        ({"units": '{"force": "mm"}'}, "units", "force"),
        ({"scale": '{"force": "big"}'}, "scale", "force"),
        ({"offset": '{"position": NaN}'}, "offset", "position"),
    ],
)
def test_a_bad_mapping_field_is_a_422_naming_field_and_key(stack, form, field, key):
    content = (L.HERE / "daq_preamble.csv").read_bytes()
    with stack.client("dyno-map-c") as client:
        response = upload(client, "log.csv", content, **form)
    assert response.status_code == 422, response.text
    error = response.json()["errors"][0]
    assert error["loc"][:2] == ["body", field]
    if key is not None:
        assert key in error["loc"] or key in error["msg"]


def test_a_mapping_the_file_refutes_is_a_422_with_the_option(stack):
    content = (L.HERE / "single_letters.csv").read_bytes()
    with stack.client("dyno-map-d") as client:
        response = upload(client, "letters.csv", content, columns='{"time": "A", "force": "Q", "position": "C"}')
    assert response.status_code == 422
    problem = response.json()
    assert problem["line"] == 1 and "ParseHints.columns['force']" in problem["detail"]
