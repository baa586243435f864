"""Shared fixtures: the presets and the standard dyno test of the thesis (3.2 Hz, 13 mm)."""

from __future__ import annotations

import pytest

from app.physics import SineMotion, load_preset


@pytest.fixture(scope="session")
def twin_tube():
    return load_preset("cane-creek-double-barrel")


@pytest.fixture(scope="session")
def monotube():
    return load_preset("cane-creek-double-barrel-monotube")


@pytest.fixture(scope="session")
def dyno_test():
    return SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=1, steps_per_cycle=400)
