"""A circuit's preload spread through the HTTP contract (docs/physics.md 12.11): a saved damper
keeps it, and one outside 0 <= w <= 1 is a 422 naming the field. In-process app on a SQLite file and
the test Redis, as tests/service/test_adjuster_conventions_api.py."""

from __future__ import annotations

import copy

import pytest

from app.physics.presets import preset_data

from .test_adjuster_conventions_api import _post, anyio_backend, service  # noqa: F401 (fixtures)

PRESET = "cane-creek-double-barrel"
pytestmark = pytest.mark.anyio


def _with_spread(direction: str, value: float) -> dict:
    data = copy.deepcopy(preset_data(PRESET))
    data["valves"][direction]["preload_spread"] = value
    return data


async def test_a_damper_with_a_spread_is_saved_and_read_back(service):  # noqa: F811
    app, headers = service
    saved = await _post(app, headers, "/v1/dampers", {"name": "spread", "parameters": _with_spread("rebound", 0.35)})
    assert saved.status_code == 201, saved.text
    valves = saved.json()["parameters"]["valves"]
    assert valves["rebound"]["preload_spread"] == 0.35
    assert valves["compression"]["preload_spread"] == 0.2  # the default, shown


@pytest.mark.parametrize(("direction", "value"), [("compression", -0.1), ("rebound", 1.5)])
async def test_a_spread_outside_0_to_1_is_422_naming_the_field(service, direction, value):  # noqa: F811
    app, headers = service
    answer = await _post(app, headers, "/v1/dampers", {"name": "bad", "parameters": _with_spread(direction, value)})
    assert answer.status_code == 422, answer.text
    assert f"valves.{direction}.preload_spread" in answer.text, answer.text
