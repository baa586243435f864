"""Setup sheets through the service: template -> filled with openpyxl -> upload -> the filled sheet
back as XLSX, CSV and JSON; a saved damper by id; bad sheets rejected naming row and column."""

from __future__ import annotations

import io

import openpyxl
import pytest

from app.physics import AdjusterSettings, PeakVelocitySeries, load_preset, preset_data
from app.physics.diagrams import peak_velocity_diagram

from .test_api import wait

XLSX = "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet"


def _column(sheet, name: str) -> int:
    return [c.value for c in sheet[1]].index(name) + 1


def test_template_filled_uploaded_and_read_back(stack):
    with stack.client("sheets") as client:
        template = client.get("/v1/setup-sheets/template.xlsx")
        assert template.status_code == 200 and template.headers["content-type"] == XLSX
        book = openpyxl.load_workbook(io.BytesIO(template.content))
        setups = book["Setups"]
        saved = client.post("/v1/dampers", json={"name": "rear", "parameters": preset_data("cane-creek-double-barrel")})
        setups.cell(row=4, column=_column(setups, "damper"), value=saved.json()["id"])  # RL on a saved damper
        setups.cell(row=2, column=_column(setups, "hs_compression_turns"), value=3)
        stream = io.BytesIO()
        book.save(stream)
        job = client.post("/v1/setup-sheets", files={"file": ("car.xlsx", stream.getvalue(), XLSX)})
        assert job.status_code == 202, job.text
        done = wait(client, job.json()["id"], 60)
        assert done["status"] == "succeeded", done
        xlsx = client.get(done["links"]["result"])
        as_csv = client.get(done["links"]["result"], params={"format": "csv"})
        as_json = client.get(done["links"]["result"], params={"format": "json"}).json()
    assert xlsx.headers["content-type"] == XLSX
    result = openpyxl.load_workbook(io.BytesIO(xlsx.content))
    sheet = result["Setups"]
    header = [c.value for c in sheet[1]]
    fl = dict(zip(header, [c.value for c in sheet[2]], strict=True))
    force_column = next(h for h in header if h and h.startswith("F_comp@0.1"))
    series = PeakVelocitySeries(
        amplitudes_m=[0.013], frequencies_hz=[0.1 / (2 * 3.141592653589793 * 0.013)], steps_per_cycle=400
    )
    direct = peak_velocity_diagram(
        load_preset("cane-creek-double-barrel"), AdjusterSettings(hs_compression_turns=3), series
    )
    assert fl[force_column] == pytest.approx(float(direct.compression_force_n[0]), rel=1e-9)
    assert "Charts" in result.sheetnames
    assert len(as_json["setups"]) == 4 and as_json["dampers"][saved.json()["id"]]["version"] == 1
    assert (
        force_column
        in as_csv.text.splitlines()[
            next(i for i, line in enumerate(as_csv.text.splitlines()) if line.startswith("setup,"))
        ]
    )


def test_a_bad_sheet_names_row_and_column(stack):
    csv = (
        b"setup,damper,ls_compression_clicks,hs_compression_turns,ls_rebound_clicks,hs_rebound_turns\n"
        b"FL,cane-creek-double-barrel,12,2,12,2\nFR,cane-creek-double-barrel,soft,2,12,2\n"
    )
    unknown = (
        b"setup,damper,ls_compression_clicks,hs_compression_turns,ls_rebound_clicks,hs_rebound_turns\n"
        b"FL,no-such-damper,12,2,12,2\n"
    )
    with stack.client("sheets") as client:
        bad = client.post("/v1/setup-sheets", files={"file": ("car.csv", csv, "text/csv")})
        missing = client.post("/v1/setup-sheets", files={"file": ("car.csv", unknown, "text/csv")})
    assert bad.status_code == 422 and bad.json()["row"] == 3 and bad.json()["column"] == "C"
    assert missing.status_code == 422 and missing.json()["row"] == 2 and missing.json()["column"] == "B"
