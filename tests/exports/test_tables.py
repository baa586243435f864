"""The characteristic as a CSV table (`app.exports.tables`), read back with the csv module and
compared with the physics' own peak-velocity diagram."""

from __future__ import annotations

import csv
import io
import math

import numpy as np
import pytest

from app.exports import solve_characteristic
from app.exports.tables import write_characteristic_csv
from app.physics import AdjusterSettings, Effects, PeakVelocitySeries
from app.physics.diagrams import peak_velocity_diagram

VELOCITIES_M_S = [0.05, 0.4, 0.2]
SETTINGS = [AdjusterSettings(hs_compression_turns=0.0), AdjusterSettings(ls_rebound_clicks=20)]
AMPLITUDE_M = 0.02


def read(text: str) -> tuple[dict[str, str], list[dict[str, str]]]:
    """('# key=value' lines, rows) of the table."""
    lines = text.splitlines()
    about = dict(line[2:].split("=", 1) for line in lines if line.startswith("# "))
    return about, list(csv.DictReader(line for line in lines if not line.startswith("#")))


@pytest.fixture(scope="module")
def table(twin_tube):
    characteristic = solve_characteristic(
        twin_tube,
        SETTINGS,
        VELOCITIES_M_S,
        damper_source="preset x",
        model_version="test-version",
        amplitude_m=AMPLITUDE_M,
        steps_per_cycle=100,
        cycles=2,
        effects=Effects(inertia=False),
    )
    buffer = io.StringIO()
    write_characteristic_csv(characteristic, buffer)
    return read(buffer.getvalue())


def test_the_table_reads_back_to_the_physics_diagram_exactly(twin_tube, table):
    _, rows = table
    v = np.sort(VELOCITIES_M_S)
    series = PeakVelocitySeries(
        amplitudes_m=[AMPLITUDE_M] * v.size,
        frequencies_hz=list(v / (2 * math.pi * AMPLITUDE_M)),
        cycles=2,
        steps_per_cycle=100,
    )
    assert len(rows) == len(SETTINGS) * (2 * v.size + 1)
    for index, settings in enumerate(SETTINGS, start=1):
        pvp = peak_velocity_diagram(twin_tube, settings, series, Effects(inertia=False))
        mine = [row for row in rows if row["setting"] == str(index)]
        for row in mine:  # the CSV's text, validated as settings again
            assert AdjusterSettings(**{name: row[name] for name in AdjusterSettings.model_fields}) == settings
        by_direction = {d: [r for r in mine if r["direction"] == d] for d in ("rebound", "rest", "compression")}
        compression, rebound, rest = by_direction["compression"], by_direction["rebound"], by_direction["rest"]
        np.testing.assert_array_equal([float(r["velocity_m_s"]) for r in compression], pvp.peak_velocity_m_s)
        np.testing.assert_array_equal([float(r["force_n"]) for r in compression], pvp.compression_force_n)
        np.testing.assert_array_equal([float(r["velocity_m_s"]) for r in rebound], -pvp.peak_velocity_m_s[::-1])
        np.testing.assert_array_equal([float(r["force_n"]) for r in rebound], pvp.rebound_force_n[::-1])
        np.testing.assert_array_equal([float(r["frequency_hz"]) for r in compression], pvp.frequency_hz)
        np.testing.assert_array_equal([float(r["amplitude_m"]) for r in rebound], pvp.amplitude_m[::-1])
        assert [(r["velocity_m_s"], r["force_n"], r["amplitude_m"], r["frequency_hz"]) for r in rest] == [
            ("0.0", "0.0", "", "")
        ]
        velocity = [float(r["velocity_m_s"]) for r in mine]
        assert np.all(np.diff(velocity) > 0), "each curve runs from -v_max to +v_max"


def test_the_header_carries_units_and_the_comments_what_made_it(table):
    about, rows = table
    assert list(rows[0]) == [
        "setting",
        *AdjusterSettings.model_fields,
        "direction",
        "velocity_m_s",
        "force_n",
        "amplitude_m",
        "frequency_hz",
    ]
    assert about["model_version"] == "test-version" and about["damper_source"] == "preset x"
    assert about["method"] == "peak_velocity_diagram" and (about["cycles"], about["steps_per_cycle"]) == ("2", "100")
    assert (about["viscous"], about["inertia"], about["friction"]) == ("1", "0", "coulomb")
    assert about["discharge"] == "constant"
    assert about["seat_leakage"] == "0"
    assert about["valve_dynamics"] == "0"
    assert about["preload_spread"] == "0"
    assert "compression" in about["sign"]


def test_compression_rows_push_and_rebound_rows_pull(table):
    """Thesis sign (docs/physics.md): force > 0 where velocity > 0 (compression), < 0 in rebound."""
    _, rows = table
    for row in rows:
        v, f = float(row["velocity_m_s"]), float(row["force_n"])
        assert np.sign(f) == np.sign(v)
        assert row["direction"] == {1: "compression", -1: "rebound", 0: "rest"}[int(np.sign(v))]
