"""The one hot endpoint, POST /v1/simulations, answered beside FastAPI instead of through it.

Under 50 concurrent submitters the API process is held to one core by the GIL, and a py-spy
profile put half of a submit's time in FastAPI's and Starlette's layers (middleware stack, route
matching over every route, dependency solving, response rendering) rather than in the work.
This outermost ASGI middleware takes a submit that needs none of what those layers add: a JSON
body within MAX_BODY_BYTES, a key this process checked within API_KEY_CACHE_S, a preset or inline
damper. It calls what the route calls, in the same order (`SimulationCreate` validation,
`prepare_simulation`, the job writer, the 202 of `api.jobs.accepted_response`), so the two paths
cannot drift apart in what they do.

Everything else is handed to the FastAPI app untouched, the body already read replayed to it:
a body that does not validate, an unknown key, a saved damper, a physics error. FastAPI then
answers it as it answers any request (its 422 field paths, the problem mapping table), so the
fast path never renders an input error of its own. Only what happens after the job was handed to
the writer is answered here, from the same mapping table (`errors.problem_of`): a submit must
not be stored twice.

The route stays in the OpenAPI document as the contract; SUBMIT_FAST_PATH=false turns this off.
"""

from __future__ import annotations

import logging

import orjson

from .api.jobs import accepted_response
from .deps import key_lookup
from .errors import internal_problem, problem_of, problem_response
from .schemas.jobs import SimulationCreate
from .storage.repo import hash_key
from .submissions import needs_database, prepare_simulation

log = logging.getLogger(__name__)
PATH = "/v1/simulations"


class SubmitFastPath:
    def __init__(self, app, state) -> None:
        self.app = app
        self.state = state  # the FastAPI app's state: settings, key cache, job writer, fast_submits

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http" or scope["method"] != "POST" or scope["path"] != PATH:
            return await self.app(scope, receive, send)
        settings = self.state.settings
        team_id = self._team(scope, settings.api_key_cache_s, settings.max_body_bytes)
        if team_id is None:
            return await self.app(scope, receive, send)
        messages, body = await _read_body(receive, settings.max_body_bytes)
        if body is None:
            return await self.app(scope, _replay(messages, receive), send)
        job = _prepared(settings, team_id, body)
        if job is None:
            return await self.app(scope, _replay(messages, receive), send)
        self.state.fast_submits += 1
        try:
            await self.state.job_writer.accept(job)
        except Exception as exc:  # stored or not, it must not be tried again through the route
            try:
                problem, headers = problem_of(exc, PATH)
            except LookupError:
                log.exception("unhandled error on %s", PATH)
                problem, headers = internal_problem(PATH), None
            return await problem_response(problem, headers)(scope, receive, send)
        await accepted_response(job)(scope, receive, send)

    def _team(self, scope, cache_s: float, max_body_bytes: int) -> str | None:
        """The caller's team when its key is cached and the request is plain JSON within the
        size limit; None sends the request the ordinary way."""
        authorization = content_type = length = None
        for name, value in scope["headers"]:
            if name == b"authorization":
                authorization = value
            elif name == b"content-type":
                content_type = value
            elif name == b"content-length":
                length = value
        if (authorization is None or content_type is None or length is None or not length.isdigit()
                or int(length) > max_body_bytes or content_type.split(b";", 1)[0].strip().lower() != b"application/json"):
            return None
        scheme, _, raw_key = authorization.partition(b" ")
        if scheme.lower() != b"bearer" or not raw_key.strip():
            return None
        key = raw_key.strip().decode("latin-1")
        key_hash, cache = hash_key(key), self.state.key_cache
        team_id = cache.get(key_hash, cache_s)
        if team_id is not None:
            cache.refresh_if_due(key_hash, cache_s, key_lookup(self.state.settings, key))
        return team_id


async def _read_body(receive, limit: int) -> tuple[list[dict], bytes | None]:
    """(messages received, the whole body), the body None when the client went away or sent more
    than the limit: the ordinary path answers those."""
    messages, parts, size = [], [], 0
    while True:
        message = await receive()
        messages.append(message)
        if message["type"] != "http.request":
            return messages, None
        chunk = message.get("body", b"")
        size += len(chunk)
        if size > limit:
            return messages, None
        parts.append(chunk)
        if not message.get("more_body", False):
            return messages, b"".join(parts)


def _replay(messages: list[dict], receive):
    pending = list(messages)

    async def replayed():
        return pending.pop(0) if pending else await receive()

    return replayed


def _prepared(settings, team_id: str, body: bytes):
    """The job the route would store, or None for anything the route should answer itself."""
    try:
        request = SimulationCreate.model_validate(orjson.loads(body))
        if needs_database(request.damper):
            return None
        return prepare_simulation(settings, team_id, request)
    except Exception:  # invalid JSON or input, a physics error: the route meets it again and answers it
        return None
