"""Errors of the service and their RFC 9457 problem details, from one mapping table (`app.services.problems`,
shared with the workers; this module adds FastAPI's validation error and the handlers).

The exception hierarchy and what each answers are drawn once, in `app.services.problems`.

Physics input errors (:class:`app.physics.DamperInputError`) answer 422 naming the field;
FastAPI's own validation errors answer 422 keeping their field paths. A value the database
refuses to store or compare (SQLAlchemy's DataError: PostgreSQL takes no NUL character in text,
which the fuzzer sent in an id) answers 422 with the database's reason; its transaction was
rolled back, so nothing was half-written. An OverflowError (arithmetic on a number near the float
limit, which validation let through) answers 422 too.
"""

from __future__ import annotations

import logging
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match
from starlette.types import Scope

from app.api import openapi_doc as openapi
from app.schemas.results import Responses
from app.services import problems
from app.services.problems import (
    ProblemType,
    ServiceUnavailable,
    Unauthorized,
    internal_problem,
    problem,
)

log = logging.getLogger(__name__)
PROBLEM_JSON = "application/problem+json"


def _validation(exc: RequestValidationError) -> tuple[str, dict[str, object]]:
    errors = [{"loc": list(e.get("loc", ())), "msg": e.get("msg", ""), "type": e.get("type", "")} for e in exc.errors()]
    first = errors[0] if errors else {"loc": [], "msg": "invalid"}
    return f"{'.'.join(str(p) for p in first['loc'])}: {first['msg']}", {"errors": errors}


# The one table (`app.services.problems.PROBLEMS`, shared with the workers) plus FastAPI's own validation error.
PROBLEMS: dict[type[BaseException], ProblemType[Any]] = {
    **problems.PROBLEMS,
    RequestValidationError: ProblemType(422, "validation-error", "Invalid request", _validation),
}


def problem_response(body: dict[str, Any], headers: dict[str, str] | None = None) -> JSONResponse:
    return JSONResponse(body, status_code=body["status"], media_type=PROBLEM_JSON, headers=headers)


PROBLEM_SCHEMA = {"$ref": "#/components/schemas/Problem"}


def _problem_response_doc(description: str, headers: dict[str, Any] | None = None) -> dict[str, Any]:
    doc: dict[str, Any] = {
        "description": f"{description} (problem details)",
        "content": {PROBLEM_JSON: {"schema": PROBLEM_SCHEMA}},
    }
    return {**doc, "headers": headers} if headers else doc


ERROR_RESPONSES: Responses = {
    400: _problem_response_doc("A body that cannot be read as sent: a broken multipart form or body stream"),
    401: _problem_response_doc(
        "Missing or invalid API key",
        {
            "WWW-Authenticate": {
                "description": "The scheme to authenticate with: Bearer.",
                "required": True,
                "schema": {"type": "string"},
            }
        },
    ),
    404: _problem_response_doc("Unknown id, or one of another team"),
    409: _problem_response_doc("Not possible in the current state (e.g. a result of a job that has not succeeded)"),
    413: _problem_response_doc("Body beyond MAX_BODY_BYTES (uploads: MAX_UPLOAD_BYTES), chunked or not"),
    422: _problem_response_doc(
        "Invalid input naming the field (FastAPI's field paths in `errors`), or a rule the schema cannot state: "
        "a configured limit (named in `limit`), the physics across fields (`field`, `constraint`), a rule across "
        "fields of the request (`errors` of type value_error), the content of an uploaded file (`line`, "
        "`column`, `row`), a solve that does not converge"
    ),
    500: _problem_response_doc("Internal error"),
    503: _problem_response_doc(
        "Redis or the database unavailable, or every reader of uploads busy",
        {
            "Retry-After": {
                "description": "Seconds [s] after which to try again, when the service can tell (a busy reader pool).",
                "schema": {"type": "integer", "minimum": 0},
            }
        },
    ),
}
"""Every error status an operation can answer; routes pick theirs with :func:`problem_responses`."""

PROBLEM_RESPONSES: Responses = {500: ERROR_RESPONSES[500]}
"""What every operation can answer (the app-wide ``responses=``)."""


def problem_responses(*statuses: int) -> Responses:
    """The ``responses=`` of an operation that can answer these error statuses, each as problem+json.
    Declaring 422 also keeps FastAPI from adding its own application/json HTTPValidationError."""
    return {status: ERROR_RESPONSES[status] for status in statuses}


HTTP_METHODS = ("DELETE", "GET", "HEAD", "OPTIONS", "PATCH", "POST", "PUT")


def allowed_methods(app: FastAPI, scope: Scope) -> str:
    """The methods some route serves this path with, asked of the router itself: Starlette's own
    Allow names only the first route's, and a path here is often served by several routes (GET
    and POST of /v1/dampers)."""
    return ", ".join(
        method
        for method in HTTP_METHODS
        if any(route.matches({**scope, "method": method})[0] is Match.FULL for route in app.router.routes)
    )


async def _for(request: Request, exc: Exception) -> JSONResponse:
    body, headers = problem_of(exc, request.url.path)
    return problem_response(body, headers)


def problem_of(exc: Exception, path: str) -> tuple[dict[str, Any], dict[str, str] | None]:
    """(problem body, extra headers) of an exception the table maps; LookupError for one it does not."""
    body = problems.problem_body(exc, path, PROBLEMS)
    headers = {"WWW-Authenticate": "Bearer"} if isinstance(exc, Unauthorized) else None
    return body, headers


def install(app: FastAPI) -> None:
    openapi.install(app)  # the Problem schema the error responses refer to, and the discriminators
    for exc_type in PROBLEMS:
        if issubclass(exc_type, Exception):  # every class of the table is; Starlette handles no other
            app.add_exception_handler(exc_type, _for)

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        slug = {400: "unreadable-body", 404: "not-found", 405: "method-not-allowed"}.get(exc.status_code, "http-error")
        headers = dict(getattr(exc, "headers", None) or {})
        if exc.status_code == 405:
            headers["Allow"] = allowed_methods(request.app, request.scope)
        return problem_response(
            problem(exc.status_code, slug, str(exc.detail), str(exc.detail), request.url.path), headers or None
        )

    @app.exception_handler(Exception)
    async def _internal(request: Request, exc: Exception) -> JSONResponse:
        log.exception("unhandled error on %s", request.url.path)
        return problem_response(internal_problem(request.url.path))


def busy_response(exc: ServiceUnavailable, path: str) -> JSONResponse:
    """The 503 problem response of a full waiting line of readers (`app.services.uploads.ReadersBusy`), with ``Retry-After`` [s]."""
    body, _ = problem_of(exc, path)
    return problem_response(body, {"Retry-After": str(exc.extra["retry_after_s"])})
