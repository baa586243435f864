"""POST /v1/simulations answered by app.api.fast_submit beside FastAPI: the same answers as the route
gives (same status, headers and body) for good and bad submits alike, both through the one
`app.api.submit.submit_simulation`; bodies beyond the limit left to `app.api.body_limit`; nothing stored
twice or left stored when the queue refuses. In-process apps (httpx's ASGI transport) on
a SQLite file and the test Redis; no worker is needed to accept a job."""

from __future__ import annotations

import logging
import uuid

import httpx
import orjson
import pytest
from sqlalchemy import func, select

from app.core.config import Settings
from app.main import create_app
from app.physics.presets import preset_names
from app.storage import repo
from app.storage.db import session_scope
from app.storage.migrate import upgrade
from app.storage.models import Job

from .live import REDIS_URL, free_port, redis_reachable

SIMULATION = {
    "damper": {"preset": "cane-creek-double-barrel"},
    "motion": {"kind": "sine", "amplitude_m": 0.01, "frequency_hz": 2.0, "steps_per_cycle": 64},
}
VOLATILE = ("id", "created_at", "links")
pytestmark = pytest.mark.anyio


@pytest.fixture
def anyio_backend() -> str:
    return "asyncio"


@pytest.fixture
def database_url(tmp_path) -> str:
    url = f"sqlite:///{tmp_path / 'damper.db'}"
    upgrade(url)
    return url


@pytest.fixture
def key(database_url) -> str:
    with session_scope(database_url) as session:
        return repo.create_api_key(session, "alpha")


def _app(database_url: str, fast: bool, redis_url: str = REDIS_URL):
    if not redis_reachable(REDIS_URL):
        pytest.fail(f"no Redis at {REDIS_URL}")
    settings = Settings(
        database_url=database_url,
        redis_url=redis_url,
        queue_name=f"test-fast-{uuid.uuid4().hex}",
        submit_fast_path=fast,
        redis_timeout_s=0.5,
    )
    return create_app(settings, run_reaper=False)


async def _post(
    app, key: str, body, content_type: str | None = "application/json", authorization: str | None = ""
) -> httpx.Response:
    content = body if isinstance(body, bytes) else httpx.Request("POST", "/", json=body).content
    headers = {"Authorization": f"Bearer {key}" if authorization == "" else authorization, "Content-Type": content_type}
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app), base_url="http://test") as client:
        return await client.post(
            "/v1/simulations", content=content, headers={k: v for k, v in headers.items() if v is not None}
        )


def _jobs(database_url: str) -> int:
    with session_scope(database_url, write=False) as session:
        return session.scalar(select(func.count()).select_from(Job))


def _stable(response: httpx.Response) -> tuple:
    body = response.json()
    if isinstance(body, dict):
        body = {k: v for k, v in body.items() if k not in VOLATILE}
    return response.status_code, response.headers["content-type"], body


async def test_a_plain_submit_is_answered_beside_fastapi_as_the_route_answers_it(database_url, key):
    fast, route = _app(database_url, True), _app(database_url, False)
    first = await _post(fast, key, SIMULATION)  # an unchecked key is looked up once, then cached
    assert fast.state.fast_submits == 1 and first.status_code == 202
    answers = [await _post(fast, key, SIMULATION), await _post(route, key, SIMULATION)]
    assert fast.state.fast_submits == 2 and route.state.fast_submits == 0
    assert _stable(answers[0]) == _stable(answers[1])
    for answer in answers:
        job = answer.json()
        assert answer.status_code == 202 and answer.headers["location"] == f"/v1/jobs/{job['id']}"
        assert job["status"] == "queued" and job["links"]["result"] == f"/v1/simulations/{job['id']}/result"
    assert _jobs(database_url) == 3
    fast.state.job_writer.stop()
    route.state.job_writer.stop()


@pytest.mark.parametrize(
    "body, content_type, status",
    [
        ({**SIMULATION, "motion": {**SIMULATION["motion"], "amplitude_m": "far"}}, "application/json", 422),
        ({**SIMULATION, "settings": {"ls_compression_clicks": 999}}, "application/json", 422),
        ({**SIMULATION, "damper": {"id": "no-such-damper"}}, "application/json", 404),
        ({**SIMULATION, "colour": "red"}, "application/json", 422),
        (b'{"damper": {"preset": "cane-creek-double-barrel"}, "motion": ', "application/json", 422),
        (
            b'{"damper": {"preset": "cane-creek-double-barrel"}, "motion": {"kind": "sine", "amplitude_m": NaN, '
            b'"frequency_hz": 2.0, "steps_per_cycle": 64}}',
            "application/json",
            422,
        ),
        (
            b'{"damper": {"preset": "cane-creek-double-barrel"}, "motion": {"kind": "sine", "amplitude_m": 0.01, '
            b'"frequency_hz": 2.0, "steps_per_cycle": 123456789012345678901234567890}}',
            "application/json",
            422,
        ),
        (b"\xff\xfe{}", "application/json", 422),
        (b"[" * 100_000 + b"]" * 100_000, "application/json", 422),  # deeper than either JSON parser goes
        (b"", "application/json", 422),
        (SIMULATION, "text/plain", 422),
        (SIMULATION, None, 422),
        ({**SIMULATION, "damper": {"preset": "cane-creek-double-barrel", "id": "x"}}, "application/json", 422),
    ],
)
async def test_a_refused_submit_gets_the_same_answer_from_both_paths(database_url, key, body, content_type, status):
    """Guards against the fast path and the route each reading the key and the body their own way:
    both now call app.api.submit.submit_simulation, and the fast path answers the refusals itself."""
    fast, route = _app(database_url, True), _app(database_url, False)
    await _post(fast, key, SIMULATION)  # caches the key
    answers = [await _post(fast, key, body, content_type), await _post(route, key, body, content_type)]
    assert fast.state.fast_submits == 2
    assert _stable(answers[0]) == _stable(answers[1])
    assert answers[0].status_code == status, answers[0].text
    assert answers[0].headers["content-type"] == "application/problem+json"
    if status == 422 and answers[0].json()["type"].endswith("/validation-error"):
        assert all(error["loc"][0] == "body" for error in answers[0].json()["errors"])
    assert _jobs(database_url) == 1
    fast.state.job_writer.stop()
    route.state.job_writer.stop()


@pytest.mark.parametrize("authorization", ["Bearer dk_not-a-key", "Basic dk_not-a-key", "Bearer", None])
async def test_a_missing_or_unknown_key_is_refused_alike_by_both_paths(database_url, key, authorization):
    fast, route = _app(database_url, True), _app(database_url, False)
    answers = [await _post(app, key, SIMULATION, authorization=authorization) for app in (fast, route)]
    assert _stable(answers[0]) == _stable(answers[1])
    for answer in answers:
        assert answer.status_code == 401 and answer.headers["www-authenticate"] == "Bearer"
    assert fast.state.fast_submits == 1 and _jobs(database_url) == 0
    fast.state.job_writer.stop()
    route.state.job_writer.stop()


async def test_a_body_beyond_the_limit_is_left_to_the_limit_and_answered_alike(database_url, key):
    fast, route = _app(database_url, True), _app(database_url, False)
    big = orjson.dumps({**SIMULATION, "overrides": {"name": "x" * 11_000_000}})
    answers = [await _post(app, key, big) for app in (fast, route)]
    assert fast.state.fast_submits == 0
    assert [a.status_code for a in answers] == [413, 413]
    assert _stable(answers[0]) == _stable(answers[1]) and _jobs(database_url) == 0
    fast.state.job_writer.stop()
    route.state.job_writer.stop()


async def test_a_queue_that_refuses_is_a_503_and_nothing_stays_stored(database_url, key):
    fast = _app(database_url, True, redis_url=f"redis://127.0.0.1:{free_port()}/0")
    fast.state.key_cache.put(repo.hash_key(key), _team_id(database_url, key))  # as if checked a moment ago
    answer = await _post(fast, key, SIMULATION)
    assert fast.state.fast_submits == 1
    assert answer.status_code == 503 and answer.headers["content-type"] == "application/problem+json"
    assert answer.json()["type"].endswith("/service-unavailable") and "Redis" in answer.json()["detail"]
    assert _jobs(database_url) == 0
    fast.state.job_writer.stop()


def _team_id(database_url: str, key: str) -> str:
    with session_scope(database_url, write=False) as session:
        return repo.team_for_key(session, key).id


async def test_each_request_gets_an_access_log_line_with_its_status_and_duration(database_url, key):
    fast = _app(database_url, True)
    await _post(fast, key, SIMULATION)
    await _post(fast, key, {"damper": {}})
    records: list[logging.LogRecord] = []
    handler = logging.Handler()
    handler.emit = records.append
    logger = logging.getLogger("damper.access")
    logger.addHandler(handler)
    level, logger.level = logger.level, logging.INFO
    try:
        fast.state.access_log.flush()
    finally:
        logger.removeHandler(handler)
        logger.setLevel(level)
    lines = [line for record in records for line in record.getMessage().splitlines()]
    assert len(lines) == 2
    assert '"POST /v1/simulations HTTP/1.1" 202 ' in lines[0] and lines[0].endswith(" ms")
    assert '"POST /v1/simulations HTTP/1.1" 422 ' in lines[1]
    fast.state.job_writer.stop()


@pytest.mark.parametrize("preset", preset_names())
def test_an_unchanged_preset_packs_for_every_setting_its_adjusters_allow(preset):
    """What lets a submit check only the settings' ranges for a preset (submissions.check_packs)."""
    import itertools

    import numpy as np

    from app.physics import AdjusterSettings, Effects, load_preset
    from app.physics.packing import pack

    def clicks(circuit) -> list[int]:
        top = circuit.low_speed_adjuster.max_clicks
        return sorted({0, 1, top // 2, top})

    def turns(circuit) -> list[float]:
        return [0.0, 0.37, circuit.high_speed_adjuster.max_turns]

    damper = load_preset(preset)
    c, r = damper.valves.compression, damper.valves.rebound
    for lc, hc, lr, hr in itertools.product(clicks(c), turns(c), clicks(r), turns(r)):
        settings = AdjusterSettings(
            ls_compression_clicks=lc, hs_compression_turns=hc, ls_rebound_clicks=lr, hs_rebound_turns=hr
        )
        for effects in (
            Effects(),
            Effects(viscous=False, inertia=False),
            Effects(temperature=True, temperature_k=233.15),  # the bounds of a run's temperature
            Effects(temperature=True, temperature_k=423.15),
        ):
            assert np.isfinite(pack(damper, settings, effects)).all()


@pytest.mark.parametrize("content_type", ["application/json; charset=utf-8", "Application/JSON", "application/x+json"])
async def test_a_json_body_under_any_json_media_type_is_accepted_by_both_paths(database_url, key, content_type):
    """The JSON media-type test (app.api.submit) is FastAPI's: parameters and case aside, */json or +json."""
    fast, route = _app(database_url, True), _app(database_url, False)
    answers = [await _post(app, key, SIMULATION, content_type) for app in (fast, route)]
    assert [a.status_code for a in answers] == [202, 202] and fast.state.fast_submits == 1
    fast.state.job_writer.stop()
    route.state.job_writer.stop()


async def test_the_temperature_effect_is_accepted_and_its_errors_named_alike_by_both_paths(database_url, key):
    """effects.temperature flows through the request's Effects; a temperature without the switch, a
    series, and a damper without oil data are 422s naming the field, from either path."""
    fast, route = _app(database_url, True), _app(database_url, False)
    await _post(fast, key, SIMULATION)  # caches the key
    hot = {**SIMULATION, "effects": {"temperature": True, "temperature_k": 353.15}}
    answers = [await _post(fast, key, hot), await _post(route, key, hot)]
    assert [answer.status_code for answer in answers] == [202, 202]
    for body, field in (
        ({**SIMULATION, "effects": {"temperature_k": 353.15}}, "effects.temperature true"),
        ({**SIMULATION, "effects": {"temperature": True, "temperature_k": [300.0, 310.0]}}, "series"),
        (
            {**SIMULATION, "effects": {"temperature": True}, "overrides": {"fluid.reference_temperature_k": None}},
            "fluid.reference_temperature_k",
        ),
    ):
        answers = [await _post(fast, key, body), await _post(route, key, body)]
        assert _stable(answers[0]) == _stable(answers[1])
        assert answers[0].status_code == 422 and field in answers[0].text, answers[0].text
    fast.state.job_writer.stop()
    route.state.job_writer.stop()
