"""The HTTP contract carries the adjusters' ``counts_from`` and the click-table kind, and checks a
submitted setting against the damper's adjusters as the maker counts them (issue 14 item 2).
In-process app (httpx's ASGI transport) on a SQLite file and the test Redis; no worker needed."""

from __future__ import annotations

import copy
import uuid

import httpx
import pytest

from app.core.config import Settings
from app.main import create_app
from app.physics.presets import preset_data
from app.storage import repo
from app.storage.db import session_scope
from app.storage.migrate import upgrade

from .live import REDIS_URL, redis_reachable

PRESET = "cane-creek-double-barrel"
MOTION = {"kind": "sine", "amplitude_m": 0.01, "frequency_hz": 2.0, "steps_per_cycle": 64}
pytestmark = pytest.mark.anyio


@pytest.fixture
def anyio_backend() -> str:
    return "asyncio"


@pytest.fixture
def service(tmp_path):
    if not redis_reachable(REDIS_URL):
        pytest.fail(f"no Redis at {REDIS_URL}")
    url = f"sqlite:///{tmp_path / 'damper.db'}"
    upgrade(url)
    with session_scope(url) as session:
        key = repo.create_api_key(session, "alpha")
    settings = Settings(database_url=url, redis_url=REDIS_URL, queue_name=f"test-adj-{uuid.uuid4().hex}")
    app = create_app(settings, run_reaper=False)
    yield app, {"Authorization": f"Bearer {key}"}
    app.state.job_writer.stop()


def _counting_from_open() -> dict:
    data = copy.deepcopy(preset_data(PRESET))
    data["valves"]["compression"]["low_speed_adjuster"]["counts_from"] = "open"
    data["valves"]["rebound"]["high_speed_adjuster"] = {
        "kind": "click_table",
        "preloads_n": [60.0, 45.0, 30.0, 26.0],
        "counts_from": "stiff",
    }
    return data


async def _post(app, headers: dict, path: str, body: dict) -> httpx.Response:
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://test") as client:
        return await client.post(path, json=body, headers=headers)


async def test_a_damper_counting_from_open_is_saved_and_read_back_as_given(service):
    app, headers = service
    saved = await _post(app, headers, "/v1/dampers", {"name": "counted", "parameters": _counting_from_open()})
    assert saved.status_code == 201, saved.text
    valves = saved.json()["parameters"]["valves"]
    assert valves["compression"]["low_speed_adjuster"]["counts_from"] == "open"
    assert valves["compression"]["high_speed_adjuster"]["counts_from"] == "soft"  # the default, shown
    assert valves["rebound"]["high_speed_adjuster"]["kind"] == "click_table"


async def test_a_setting_within_the_makers_range_is_accepted(service):
    app, headers = service
    body = {"damper": {"parameters": _counting_from_open()}, "motion": MOTION, "settings": {"hs_rebound_turns": 3}}
    answer = await _post(app, headers, "/v1/simulations", body)
    assert answer.status_code == 202, answer.text


@pytest.mark.parametrize(
    ("settings", "field", "words"),
    [
        ({"ls_compression_clicks": 25}, "settings.ls_compression_clicks", ["0 and 24 clicks", "from open"]),
        ({"hs_rebound_turns": 3.5}, "settings.hs_rebound_turns", ["0 and 3 clicks", "from full stiff"]),
    ],
)
async def test_a_setting_beyond_the_adjuster_is_422_naming_field_range_and_end(service, settings, field, words):
    app, headers = service
    body = {"damper": {"parameters": _counting_from_open()}, "motion": MOTION, "settings": settings}
    answer = await _post(app, headers, "/v1/simulations", body)
    assert answer.status_code == 422 and answer.json()["field"] == field
    assert all(word in answer.json()["detail"] for word in words), answer.json()["detail"]


async def test_a_falling_click_table_is_422_naming_its_index(service):
    app, headers = service
    data = _counting_from_open()
    data["valves"]["rebound"]["high_speed_adjuster"]["preloads_n"] = [60.0, 45.0, 50.0, 26.0]
    answer = await _post(app, headers, "/v1/dampers", {"name": "bad", "parameters": data})
    assert answer.status_code == 422, answer.text
    detail = answer.json()["detail"]
    # FastAPI's own path to the adjuster (its loc keeps the kind), then the index within it.
    assert detail.startswith("body.parameters.valves.rebound.high_speed_adjuster.click_table: ")
    assert "preloads_n.2: preload must not rise with clicks from stiff" in detail
