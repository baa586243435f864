"""Correlating logs without cycles by simulating their measured motion (issue 12, item 4): a
random-excitation log and a constant-velocity log, each synthesised from the model at one setting,
agree with the model at that setting and clearly not at another; calibration takes them too."""

from __future__ import annotations

import numpy as np
import pytest

from app.dyno.calibrate import CalibrationCase, calibrate
from app.dyno.characterise import CharacterisationError, characterise
from app.dyno.correlate import correlate, plateau_means
from app.dyno.model import DynoFormatError, DynoLog
from app.dyno.pipeline import measured_run, read
from app.physics import AdjusterSettings, Effects, load_preset, preset_data
from app.physics.packing import static_force_n

from . import cycle_samples as cs
from . import ramp_samples as rs

SETTING = AdjusterSettings()
OTHER = AdjusterSettings(ls_compression_clicks=4, ls_rebound_clicks=20)
EFFECTS = Effects(inertia=False)  # both samples are made without fluid inertia


def _random():
    return characterise(cs.random_log("random_road", 200.0, 1e-5))


def test_random_log_correlates_at_its_setting_and_not_at_another():
    result = _random()
    assert result.kind == "random"
    run = measured_run(result)
    assert run.test_kind == "random" and run.segments == [] and run.motion.steps == result.samples
    assert run.static_force_method == "symmetric_friction"
    damper = load_preset(cs.PRESET)
    # symmetric friction: static + (38 - 30) / 2 N; the fit over a random scatter's low-speed band
    # (the rod accelerating hard there) is within 3 N of it
    assert run.static_force_n == pytest.approx(static_force_n(damper) + 4.0, abs=3.0)
    at_setting = correlate(damper, SETTING, run.motion, run.measured_net_force_n, EFFECTS)
    elsewhere = correlate(damper, OTHER, run.motion, run.measured_net_force_n, EFFECTS)
    # what remains at the setting: the filtered velocity and the static-force estimate
    assert at_setting.overall.rmse_n < 8.0 and at_setting.overall.r2 > 0.99
    assert elsewhere.overall.rmse_n > 4.0 * at_setting.overall.rmse_n


def test_constant_velocity_log_correlates_at_its_setting_and_not_at_another():
    _, result = read(rs.ramp_sample((1.0, 5.0, 10.0, 50.0, 100.0), 100.0).text.encode(), "ramps.csv")
    run = measured_run(result)
    assert run.test_kind == "constant_velocity" and run.static_force_method == "rest"
    assert [p[0] for p in run.plateaus] == list(range(10)) and run.plateaus[-1][2] == run.motion.steps
    damper = load_preset(rs.PRESET)
    at_setting = correlate(damper, SETTING, run.motion, run.measured_net_force_n, rs.EFFECTS)
    elsewhere = correlate(damper, OTHER, run.motion, run.measured_net_force_n, rs.EFFECTS)
    assert at_setting.overall.rmse_n < 1.5  # the 1 N noise of the force channel
    assert elsewhere.overall.rmse_n > 3.0 * at_setting.overall.rmse_n
    means = plateau_means(at_setting, run.plateaus)
    assert len(means) == 10 and all(abs(m["error_n"]) < 1.0 for m in means)
    assert max(abs(m["error_n"]) for m in plateau_means(elsewhere, run.plateaus)) > 10.0


def test_a_segment_of_a_log_without_segments_is_refused():
    with pytest.raises(DynoFormatError, match="random log has no segments") as error:
        measured_run(_random(), segment=0)
    assert error.value.column == "segment"


def test_calibration_takes_a_constant_velocity_log():
    """The compression friction (the preset's 38 N) from one constant-velocity log, starting at 20 N."""
    _, result = read(rs.ramp_sample((1.0, 5.0, 10.0, 50.0, 100.0), 100.0).text.encode(), "ramps.csv")
    run = measured_run(result)
    base = preset_data(rs.PRESET)
    start = dict(base, friction_compression_n=20.0)
    case = CalibrationCase(run.motion, run.measured_net_force_n, SETTING, "ramps.csv")
    fitted = calibrate(start, [case], {"friction_compression_n": (0.0, 100.0)}, rs.EFFECTS)
    assert fitted.parameters[0].fitted == pytest.approx(base["friction_compression_n"], abs=1.0)
    assert fitted.after[0].rmse_n < fitted.before[0].rmse_n


def test_calibration_takes_a_random_log():
    run = measured_run(_random())
    case = CalibrationCase(run.motion, run.measured_net_force_n, SETTING, "random.csv")
    fitted = calibrate(preset_data(cs.PRESET), [case], {"friction_rebound_n": (0.0, 100.0)}, EFFECTS)
    assert fitted.after[0].rmse_n <= fitted.before[0].rmse_n


def test_a_log_whose_grid_would_outgrow_its_rows_is_refused_before_resampling():
    """A random log is simulated on every sample of its uniform grid: a pause of 100x the log's
    length would have made 100x the samples MAX_JOB_DYNO_SAMPLES counted (the rows)."""
    log = cs.random_log("random_road", 200.0, 1e-5)
    t = np.asarray(log.t_s).copy()
    t[2000:] += 100.0 * float(t[-1])
    gapped = DynoLog(kind="time_series", t_s=t, x_m=log.x_m, force_n=log.force_n)
    with pytest.raises(CharacterisationError, match=r"largest gap is .* after t_s\[1999\]"):
        characterise(gapped)
