"""One submit of POST /v1/simulations, from what arrived to the answer: the bearer key, the JSON
body and the prepared job. The fast path beside FastAPI (`app.api.fast_submit`) and the route
(`app.api.simulations`, whose FastAPI parameters are the OpenAPI contract) both call
:func:`submit_simulation`, so their answers cannot drift apart. Errors leave as the exceptions of
the problem table (`app.api.errors`): Unauthorized, FastAPI's RequestValidationError with its
``body.*`` field paths, the physics' and the limits' own. The body size limit stays with
`app.api.body_limit.BodySizeLimit`, the one place that answers 413."""

from __future__ import annotations

import json
import re
from collections.abc import Callable, Coroutine
from typing import Any, TypeVar

import orjson
from fastapi import Request
from fastapi.concurrency import run_in_threadpool
from fastapi.exceptions import RequestValidationError
from fastapi.routing import APIRoute
from fastapi.security.utils import get_authorization_scheme_param
from pydantic import ValidationError
from starlette.datastructures import State
from starlette.responses import Response

from app.api.deps import KeyCache, key_lookup
from app.api.job_views import accepted
from app.core.config import Settings
from app.jobs.kinds import KINDS
from app.jobs.writer import JobWriter
from app.schemas.jobs import SimulationCreate
from app.services.problems import Unauthorized
from app.services.submissions import needs_database
from app.storage.repo import hash_key


async def team_of(state: State, authorization: str | None) -> str:
    """The team of a ``Bearer KEY`` header (a key this process checked within API_KEY_CACHE_S is
    not looked up again); Unauthorized for a missing, malformed or unknown key."""
    scheme, key = get_authorization_scheme_param(authorization)
    if not authorization or scheme.lower() != "bearer" or not key:
        raise Unauthorized("send the team's API key as 'Authorization: Bearer KEY'")
    settings: Settings = state.settings
    cache: KeyCache = state.key_cache
    team_id = await cache.team_of(hash_key(key), settings.api_key_cache_s, key_lookup(settings, key))
    if team_id is None:
        raise Unauthorized("unknown or revoked API key")
    return team_id


def parse_simulation(content_type: str | None, body: bytes) -> SimulationCreate:
    """The body as a SimulationCreate, read as FastAPI reads a JSON body parameter: JSON only under
    a JSON content type (anything else is validated as the bytes it is, and refused), field paths
    under ``body``. orjson first for speed; what it refuses or reads otherwise than the stdlib
    (NaN; an integer beyond 64 bits, which orjson makes a float) is read as FastAPI would, for the
    model to refuse or take."""
    if not body:
        raise RequestValidationError([{"type": "missing", "loc": ("body",), "msg": "Field required", "input": None}])
    data: object = _json(body) if _is_json(content_type) else body
    try:
        return SimulationCreate.model_validate(data)
    except ValidationError as exc:
        raise RequestValidationError(
            [{**e, "loc": ("body", *e["loc"])} for e in exc.errors(include_url=False)]
        ) from None


_LONG_DIGIT_RUN = re.compile(rb"\d{20}")
"""Twenty digits in a row: a number orjson may read otherwise than the stdlib (the largest 64-bit
integer has 19 digits)."""


def _json(body: bytes) -> object:
    """The JSON of a body, as the stdlib reads it; RequestValidationError as FastAPI words it."""
    if not _LONG_DIGIT_RUN.search(body):
        try:
            return orjson.loads(body)
        except orjson.JSONDecodeError:
            pass  # NaN and the like: the stdlib reads them, and the model refuses them by name
    try:
        return json.loads(body)
    except json.JSONDecodeError as exc:
        raise RequestValidationError(
            [
                {
                    "type": "json_invalid",
                    "loc": ("body", exc.pos),
                    "msg": "JSON decode error",
                    "input": {},
                    "ctx": {"error": exc.msg},
                }
            ]
        ) from None
    except UnicodeDecodeError as exc:
        raise RequestValidationError(
            [
                {
                    "type": "json_invalid",
                    "loc": ("body", exc.start),
                    "msg": "JSON decode error",
                    "input": {},
                    "ctx": {"error": "the body is not UTF-8"},
                }
            ]
        ) from None
    except RecursionError:  # arrays or objects nested beyond the interpreter's stack
        raise RequestValidationError(
            [
                {
                    "type": "json_invalid",
                    "loc": ("body",),
                    "msg": "JSON decode error",
                    "input": {},
                    "ctx": {"error": "nested too deeply"},
                }
            ]
        ) from None


def _is_json(content_type: str | None) -> bool:
    """Whether the media type is JSON (application/json or application/*+json), parameters and
    case aside: FastAPI's test, without its email-header parser (5 us a submit)."""
    if not content_type:
        return False
    main, _, sub = content_type.split(";", 1)[0].strip().lower().partition("/")
    return main == "application" and (sub == "json" or sub.endswith("+json"))


async def submit_simulation(state: State, authorization: str | None, content_type: str | None, body: bytes) -> Response:
    """Bytes and key -> the job prepared, stored and queued, and its 202; or the exception of the
    problem that refuses it."""
    team_id = await team_of(state, authorization)
    request = parse_simulation(content_type, body)
    return await queue_simulation(request, team_id, state.settings, state.job_writer)


async def queue_simulation(body: SimulationCreate, team_id: str, settings: Settings, writer: JobWriter) -> Response:
    """Prepare, store and queue one simulation: what the route and the fast path both run."""
    if needs_database(body.damper):
        job = await run_in_threadpool(KINDS["simulation"].prepare, settings, team_id, body)
    else:  # a preset or inline damper: a fraction of a millisecond, cheaper than a thread hop
        job = KINDS["simulation"].prepare(settings, team_id, body)
    return await accepted(writer, job)


Endpoint = TypeVar("Endpoint", bound=Callable[..., Any])
_READS_ITS_OWN_BODY: set[Callable[..., Any]] = set()


def reads_its_own_body(endpoint: Endpoint) -> Endpoint:
    """Mark an endpoint whose request :class:`SubmitRoute` reads with :func:`submit_simulation`."""
    _READS_ITS_OWN_BODY.add(endpoint)
    return endpoint


class SubmitRoute(APIRoute):
    """The route of POST /v1/simulations answers through :func:`submit_simulation`, as the fast
    path does; the endpoint's FastAPI parameters then only document the contract (OpenAPI) and
    are filled in by it. Other endpoints of the router are routed as usual."""

    def get_route_handler(self) -> Callable[[Request], Coroutine[Any, Any, Response]]:
        if self.endpoint not in _READS_ITS_OWN_BODY:
            return super().get_route_handler()

        async def handler(request: Request) -> Response:
            return await submit_simulation(
                request.app.state,
                request.headers.get("authorization"),
                request.headers.get("content-type"),
                await request.body(),
            )

        return handler
