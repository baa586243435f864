"""``damper export adams|csv`` through the top-level console script (`app.cli.main`)."""

from __future__ import annotations

import csv
import io
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from app.cli import main
from app.core.version import MODEL_VERSION
from app.exports import solve_characteristic
from app.exports.adams import write_dpr
from app.physics import AdjusterSettings, Effects, load_preset

from .teimorbit import parse, si_factors

ROOT = Path(__file__).resolve().parents[2]
PRESET = "cane-creek-double-barrel"


def test_damper_help_names_the_export_command(capsys):
    assert main(["--help"]) == 0
    assert "export adams" in capsys.readouterr().out
    with pytest.raises(SystemExit) as done:
        main(["export", "--help"])
    assert done.value.code == 0
    out = capsys.readouterr().out
    assert "adams" in out and "csv" in out


def test_adams_file_is_the_library_s_file_for_the_same_inputs(tmp_path, capsys):
    """The flags reach the solve and the writer as given: base settings from the adjuster flags,
    one curve per --setting, the amplitude in mm, the units, the model version of the service."""
    out = tmp_path / "fl.dpr"
    status = main(
        [
            "export",
            "adams",
            "--preset",
            PRESET,
            "--hs-compression-turns",
            "1",
            "--no-inertia",
            "--setting",
            "ls_compression_clicks=6",
            "--setting",
            "settings.hs_rebound_turns=3",
            "--velocities-m-s",
            "0.2,0.05",
            "--amplitude-mm",
            "20",
            "--steps-per-cycle",
            "100",
            "--length-unit",
            "meter",
            "-o",
            str(out),
        ]
    )
    assert status == 0, capsys.readouterr().err
    base = AdjusterSettings(hs_compression_turns=1.0)
    expected = solve_characteristic(
        load_preset(PRESET),
        [base.model_copy(update={"ls_compression_clicks": 6}), base.model_copy(update={"hs_rebound_turns": 3.0})],
        [0.2, 0.05],
        damper_source=f"preset {PRESET}",
        model_version=MODEL_VERSION,
        amplitude_m=0.02,
        steps_per_cycle=100,
        effects=Effects(inertia=False),
    )
    buffer = io.StringIO()
    write_dpr(expected, buffer, length_unit="meter")
    assert out.read_text() == buffer.getvalue()
    parsed = parse(out.read_text())
    assert parsed.block("MODEL").parameters["MODEL_VERSION"] == MODEL_VERSION
    assert [row[1:] for row in parsed.block("SETTINGS").table().rows] == [[6, 1, 12, 2], [12, 1, 12, 3]]
    assert si_factors(parsed.block("UNITS"))[0] == 1.0


def test_csv_to_stdout_with_evenly_spaced_velocities(capsys):
    assert main(["export", "csv", "--preset", PRESET, "--max-velocity-m-s", "0.5", "--velocity-count", "4"]) == 0
    lines = [line for line in capsys.readouterr().out.splitlines() if not line.startswith("#")]
    rows = list(csv.DictReader(lines))
    compression = [float(r["velocity_m_s"]) for r in rows if r["direction"] == "compression"]
    np.testing.assert_allclose(compression, [0.125, 0.25, 0.375, 0.5], rtol=1e-12)
    assert {r["setting"] for r in rows} == {"1"}


@pytest.mark.parametrize(
    "argv, names",
    [
        (["--velocities-m-s", "0.1", "--setting", "ls_compresion_clicks=3"], "did you mean 'ls_compression_clicks'"),
        (["--velocities-m-s", "0.1", "--setting", "ls_compression_clicks=99"], "between 0 and"),
        (["--velocities-m-s", "0.1,fast"], "--velocities-m-s"),
        (["--velocities-m-s", "0.1", "--velocity-count", "3"], "--velocity-count"),
        (["--max-velocity-m-s", "1", "--velocity-count", "201"], "ExportLimits.max_velocities"),
        (["--velocities-m-s", "0.1", "--steps-per-cycle", "101"], "steps_per_cycle"),
        (
            [*(f"--setting=ls_compression_clicks={i % 24}" for i in range(101)), "--velocities-m-s", "0.1"],
            "ExportLimits.max_settings",
        ),
    ],
)
def test_invalid_input_exits_2_with_one_line_naming_it(capsys, argv, names):
    assert main(["export", "adams", "--preset", PRESET, *argv]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith("damper: error: ") and captured.err.count("\n") == 1 and names in captured.err


def test_the_console_script_runs_the_export():
    done = subprocess.run(
        [sys.executable, "-m", "app.cli", "export", "csv", "--preset", PRESET, "--velocities-m-s", "0.1"],
        check=False,
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    assert "velocity_m_s,force_n" in done.stdout
