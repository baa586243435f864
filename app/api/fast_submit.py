"""The one hot endpoint, POST /v1/simulations, answered beside FastAPI instead of through it.

Under 50 concurrent submitters the API process is held to one core by the GIL, and a py-spy
profile put half of a submit's time in FastAPI's and Starlette's layers (middleware stack, route
matching over every route, dependency solving, response rendering) rather than in the work.
This outermost ASGI middleware (inside the access log) reads the body and calls
`app.api.submit.submit_simulation`, the function the route calls too: the same key check, JSON
reading, validation, preparation and 202, so the two paths cannot drift apart in what they answer.
Its errors are answered here from the same mapping table (`errors.problem_of`) FastAPI's
exception handlers use.

A body without a Content-Length, beyond MAX_BODY_BYTES, or one the client did not finish sending
is handed to the FastAPI app untouched (what was read replayed to it), where `app.api.body_limit` answers
413 and the route the rest: the limit has one owner.

The route stays in the OpenAPI document as the contract; SUBMIT_FAST_PATH=false turns this off.
"""

from __future__ import annotations

import logging

from starlette.datastructures import State
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from app.api.errors import problem_of, problem_response
from app.api.submit import submit_simulation
from app.services.problems import internal_problem

log = logging.getLogger(__name__)
PATH = "/v1/simulations"


class SubmitFastPath:
    def __init__(self, app: ASGIApp, state: State) -> None:
        self.app = app
        self.state = state  # the FastAPI app's state: settings, key cache, job writer, fast_submits

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope["method"] != "POST" or scope["path"] != PATH:
            return await self.app(scope, receive, send)
        limit: int = self.state.settings.max_body_bytes
        authorization: bytes | None = None
        content_type: bytes | None = None
        length: bytes | None = None
        for name, value in scope["headers"]:
            if name == b"authorization":
                authorization = value
            elif name == b"content-type":
                content_type = value
            elif name == b"content-length":
                length = value
        if length is None or not length.isdigit() or int(length) > limit:
            return await self.app(scope, receive, send)
        messages, body = await _read_body(receive, limit)
        if body is None:
            return await self.app(scope, _replay(messages, receive), send)
        self.state.fast_submits += 1
        try:
            response = await submit_simulation(self.state, _text(authorization), _text(content_type), body)
        except Exception as exc:
            try:
                problem, headers = problem_of(exc, PATH)
            except LookupError:
                log.exception("unhandled error on %s", PATH)
                problem, headers = internal_problem(PATH), None
            response = problem_response(problem, headers)
        await response(scope, receive, send)


def _text(header: bytes | None) -> str | None:
    return None if header is None else header.decode("latin-1")  # as Starlette decodes headers


async def _read_body(receive: Receive, limit: int) -> tuple[list[Message], bytes | None]:
    """(messages received, the whole body), the body None when the client went away or sent more
    than the limit: the ordinary path answers those."""
    messages: list[Message] = []
    parts: list[bytes] = []
    size = 0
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


def _replay(messages: list[Message], receive: Receive) -> Receive:
    pending = list(messages)

    async def replayed() -> Message:
        return pending.pop(0) if pending else await receive()

    return replayed
