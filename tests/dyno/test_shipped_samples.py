"""The sample dyno logs the repository ships for newcomers (samples/dyno/, used by the README's
walk-through): what samples/dyno/make_samples.py makes, small, and enough for the upload to find
the steady cycles a correlation and a calibration need."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

from app.dyno.pipeline import read

SAMPLES = Path(__file__).resolve().parents[2] / "samples" / "dyno"
MAX_BYTES = 300_000
"""A sample stays small enough to read in a browser and to keep in git."""


def _maker():
    # samples/ is no package: load the script by path (registered first: its dataclasses need it)
    spec = importlib.util.spec_from_file_location("samples_dyno_make_samples", SAMPLES / "make_samples.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


MAKER = _maker()


def _table(text: str) -> np.ndarray:
    lines = text.splitlines()
    start = lines.index("Time [s],Position [mm],Force [N]") + 1
    return np.array([[float(c) for c in line.split(",")] for line in lines[start:]])


@pytest.mark.parametrize("index, test", list(enumerate(MAKER.TESTS)), ids=lambda v: getattr(v, "name", str(v)))
def test_each_file_is_what_the_script_makes(index, test):
    """Guards against a sample edited by hand or left behind when the script changed. The
    physics runs again, so the last bit of a force may land on the other side of a quantisation
    step on another machine: forces may differ by that one step, nothing else may differ."""
    shipped = (SAMPLES / test.name).read_text()
    made = MAKER.log_text(test, index)
    header = shipped.split("Time [s]")[0]
    assert made.startswith(header)
    a, b = _table(shipped), _table(made)
    assert a.shape == b.shape
    np.testing.assert_array_equal(a[:, :2], b[:, :2])
    assert np.max(np.abs(a[:, 2] - b[:, 2])) <= MAKER.FORCE_STEP_N * (1 + 1e-9)


@pytest.mark.parametrize("test", MAKER.TESTS, ids=lambda t: t.name)
def test_the_upload_finds_steady_cycles_and_trims_the_ramps(test):
    """Guards against the old samples' complaint: two cycles, which the upload refuses, so a
    newcomer had no dyno file that correlates."""
    content = (SAMPLES / test.name).read_bytes()
    assert len(content) < MAX_BYTES
    log, characterisation = read(content, test.name)
    settings = MAKER.SETTINGS
    assert log.metadata["Settings"] == (
        f"LSC {settings.ls_compression_clicks} clicks HSC "
        f"{settings.hs_compression_turns:g} turns LSR {settings.ls_rebound_clicks} "
        f"clicks HSR {settings.hs_rebound_turns:g} turns"
    )
    assert log.detected["position_offset_m"] == pytest.approx(MAKER.POSITION_ZERO_MM / 1e3, abs=2e-5)
    (segment,) = characterisation.segments
    assert segment.cycle_count >= 3
    assert segment.frequency_hz == pytest.approx(test.frequency_hz, rel=1e-3)
    assert segment.stroke_m == pytest.approx(2 * MAKER.CRANK_RADIUS_M, rel=1e-3)
    assert [t.reason for t in characterisation.trimmed] == ["start-up", "stop"]
    assert characterisation.static_friction is not None
