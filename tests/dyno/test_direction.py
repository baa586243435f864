"""Which way position and force run, decided from the physics of the log (app/dyno/direction.py),
on logs of the model written with either sign of each axis (tests/dyno/direction_samples.py)."""

from __future__ import annotations

import numpy as np
import pytest
from pydantic import ValidationError

from app.dyno.calibrate import CalibrationCase, calibrate
from app.dyno.characterise import characterise
from app.dyno.model import ParseHints
from app.dyno.parse import parse_dyno_file
from app.dyno.pipeline import measured_run, read
from app.physics import AdjusterSettings, preset_data
from app.physics.paths import set_paths

from .direction_samples import PRESET, sample

WAYS = ["compression", "extension"]
# The thesis damper's frictions are 38 N in compression and 30 N in rebound: a static force read
# with equal frictions assumed comes out (38 - 30) / 2 = 4 N above the gas force (characterise.py).
FRICTION_OFFSET_N = 4.0


def parse(text: str, **hints: str):
    return parse_dyno_file(text.encode(), "rig.csv", ParseHints(**hints))


@pytest.mark.parametrize("frequency_hz", [1.6, 3.2])
@pytest.mark.parametrize("position_increases", WAYS)
@pytest.mark.parametrize("force_positive", WAYS)
def test_auto_recovers_the_thesis_signs_for_every_way_a_rig_writes(frequency_hz, position_increases, force_positive):
    s = sample(frequency_hz, position_increases, force_positive)
    log = parse(s.text)
    d = log.detected["direction"]
    assert d["position_increases"]["value"] == position_increases
    assert d["force_positive"]["value"] == force_positive
    assert d["position_increases"]["source"] == d["force_positive"]["source"] == "detected"
    assert ("applied" in d["position_increases"]) == (position_increases == "extension")
    assert ("applied" in d["force_positive"]) == (force_positive == "extension")
    assert log.detected["warnings"] == []
    # the pinned detection: the static force (in the file's sign) and the work decide, the weak
    # gas spring of the preset (4 N over the stroke) is reported with them
    signals = d["signals"]
    file_force = 1 if force_positive == "compression" else -1
    agree = 1 if position_increases == force_positive else -1
    assert file_force * signals["static_force"]["value"] == pytest.approx(s.static_force_n, abs=FRICTION_OFFSET_N)
    assert signals["static_force"]["strength"] > 4.0 and signals["static_force"]["unit"] == "N"
    assert agree * signals["work"]["value"] > 0 and signals["work"]["strength"] > 0.9
    assert signals["gas_spring"]["unit"] == "N/m" and agree * signals["gas_spring"]["value"] > 0
    # the same SI arrays as the model wrote, in the thesis sign
    np.testing.assert_allclose(log.x_m, s.x_m - 0.5 * (s.x_m.max() + s.x_m.min()), atol=1e-12)
    np.testing.assert_allclose(log.force_n, s.force_n, atol=1e-9)
    static = characterise(log).static_friction
    assert static is not None and static.static_force_n == pytest.approx(
        s.static_force_n + FRICTION_OFFSET_N, abs=FRICTION_OFFSET_N
    )
    legacy = log.detected["sign_convention"]
    assert legacy["value"] == ("compression_positive" if force_positive == "compression" else "compression_negative")
    assert legacy["source"] == "detected"


def test_the_gas_spring_decides_when_it_is_strong():
    """A five-fold gas charge: 118 N static and a gas spring of ~650 N/m, strong enough to count."""
    log = parse(sample(1.6, "extension", "compression", gas_pressure_pa_gauge=2.3e6).text)
    d = log.detected["direction"]
    assert d["signals"]["gas_spring"]["value"] < 0 and d["signals"]["gas_spring"]["strength"] > 3.0
    assert d["position_increases"] == {
        "value": "extension",
        "source": "detected",
        "evidence": "work and gas spring say position and force disagree, force positive in compression",
        "applied": "position negated",
    }


@pytest.mark.parametrize("position_increases", WAYS)
@pytest.mark.parametrize("force_positive", WAYS)
def test_hints_are_applied_as_given(position_increases, force_positive):
    s = sample(1.6)  # a normal log: both axes grow in compression
    log = parse(s.text, position_increases=position_increases, force_positive=force_positive)
    d = log.detected["direction"]
    assert d["position_increases"]["source"] == d["force_positive"]["source"] == "hint"
    sx = 1 if position_increases == "compression" else -1
    sf = 1 if force_positive == "compression" else -1
    np.testing.assert_allclose(log.x_m, sx * (s.x_m - 0.5 * (s.x_m.max() + s.x_m.min())), atol=1e-12)
    np.testing.assert_allclose(log.force_n, sf * s.force_n, atol=1e-9)
    warnings = log.detected["warnings"]
    assert any("check force_positive" in w for w in warnings) == (sf < 0)
    assert any("check position_increases" in w for w in warnings) == (sx * sf < 0)


def test_contradicting_signals_leave_the_position_as_written_and_name_the_option():
    """Samples in reverse order: the work says position and force disagree, the gas spring that
    they agree; the static gas force still gives the force sign."""
    s = sample(1.6, "extension", "extension", gas_pressure_pa_gauge=2.3e6, reverse_time=True)
    log = parse(s.text)
    d = log.detected["direction"]
    assert d["signals"]["work"]["value"] < 0 and d["signals"]["gas_spring"]["value"] > 0
    assert d["position_increases"]["source"] == "undetermined"
    assert d["position_increases"]["value"] == "compression" and "applied" not in d["position_increases"]
    assert d["force_positive"] == {
        "value": "extension",
        "source": "detected",
        "evidence": d["force_positive"]["evidence"],
        "applied": "force negated",
    }
    centred = 140e-3 - s.x_m
    np.testing.assert_allclose(log.x_m, centred - 0.5 * (centred.max() + centred.min()), atol=1e-12)
    assert log.detected["warnings"] == [
        "the position direction could not be decided (work and gas spring disagree on whether position and force "
        "agree): kept as in the file; set position_increases to 'compression' or 'extension'"
    ]


@pytest.mark.parametrize("frequency_hz", [1.6, 3.2])
@pytest.mark.parametrize("force_positive", WAYS)
def test_a_damper_without_gas_charge_is_not_flipped_on_noise(frequency_hz, force_positive):
    s = sample(frequency_hz, "extension", force_positive, gas_pressure_pa_gauge=0.0)
    log = parse(s.text)
    d = log.detected["direction"]
    assert d["force_positive"]["source"] == d["position_increases"]["source"] == "undetermined"
    assert abs(d["signals"]["static_force"]["value"]) < 0.02 * (s.force_n.max() - s.force_n.min())
    file_x = 140e-3 - s.x_m
    file_f = s.force_n if force_positive == "compression" else -s.force_n
    np.testing.assert_allclose(log.x_m, file_x - 0.5 * (file_x.max() + file_x.min()), atol=1e-12)
    np.testing.assert_allclose(log.force_n, file_f, atol=1e-9)
    warnings = log.detected["warnings"]
    assert len(warnings) == 2
    assert "set force_positive to 'compression' or 'extension'" in warnings[0]
    assert "set position_increases to 'compression' or 'extension'" in warnings[1]


def test_one_hint_settles_a_damper_without_gas_charge():
    """The work ties the axes together: with the position's direction given, it gives the force's."""
    s = sample(1.6, "extension", "extension", gas_pressure_pa_gauge=0.0)
    log = parse(s.text, position_increases="extension")
    d = log.detected["direction"]
    assert d["force_positive"]["value"] == "extension" and d["force_positive"]["source"] == "detected"
    assert log.detected["warnings"] == []
    np.testing.assert_allclose(log.force_n, s.force_n, atol=1e-9)


def test_sign_convention_is_the_older_name_of_force_positive():
    s = sample(1.6, "extension", "extension")
    log = parse(s.text, sign_convention="compression_negative")
    d = log.detected
    assert d["direction"]["force_positive"]["source"] == "hint"
    assert d["direction"]["position_increases"] == {
        "value": "extension",
        "source": "detected",
        "evidence": "work and gas spring say position and force agree, force positive in extension",
        "applied": "position negated",
    }
    assert d["sign_convention"] == {"value": "compression_negative", "source": "hint", "applied": "force negated"}
    np.testing.assert_allclose(log.force_n, s.force_n, atol=1e-9)
    both = ParseHints(sign_convention="compression_negative", force_positive="extension")
    assert both.force_direction == "extension"


def test_contradicting_force_hints_are_refused_naming_both():
    with pytest.raises(ValidationError, match="sign_convention='compression_positive' and force_positive='extension'"):
        ParseHints(sign_convention="compression_positive", force_positive="extension")


def test_position_hint_on_a_peak_velocity_table_is_reported_as_ignored():
    log = parse("Speed [mm/s],Compression [N],Rebound [N]\n50,160,-140\n100,255,-215\n", position_increases="extension")
    assert log.detected["warnings"] == ["ParseHints.position_increases ignored: a peak-velocity table has no position"]


def test_a_position_inverted_log_calibrates_the_compression_valve_on_compression_data():
    """Guards against a rig whose position falls in compression: it read with a negative static
    gas force, and the calibration fitted the compression valve to the rebound half of the loop."""
    s = sample(1.6, "extension", "compression", cycles=6)
    _, characterisation = read(s.text.encode(), "inverted.csv")
    assert characterisation is not None
    run = measured_run(characterisation)
    assert run.static_force_n == pytest.approx(s.static_force_n + FRICTION_OFFSET_N, abs=FRICTION_OFFSET_N)
    peak, trough = int(np.argmax(run.measured_net_force_n)), int(np.argmin(run.measured_net_force_n))
    assert run.motion.v_m_s[peak] > 0 > run.motion.v_m_s[trough]
    path = "valves.compression.bleed_discharge_coefficient"
    truth = preset_data(PRESET)["valves"]["compression"]["bleed_discharge_coefficient"]
    base = set_paths(preset_data(PRESET), {path: 0.5})  # the fit starts away from the log's value
    case = CalibrationCase(run.motion, run.measured_net_force_n, AdjusterSettings(), "inverted 1.6 Hz")
    result = calibrate(base, [case], {path: (0.3, 0.95)}, max_evaluations=30)
    fitted = {p.path: p.fitted for p in result.parameters}
    assert fitted[path] == pytest.approx(truth, rel=0.05)
