"""Errors of the service and their RFC 9457 problem details, from one mapping table (`app.problems`,
shared with the workers; this module adds FastAPI's validation error and the handlers).

    ServiceError
    ├── NotFound            404  an id this team cannot see (another team's ids answer this too)
    ├── Unauthorized        401  missing or unknown API key
    ├── Conflict            409  e.g. a result asked for before its job succeeded
    ├── LimitExceeded       422  a request beyond a configured limit (names the setting)
    ├── PayloadTooLarge     413  a body beyond MAX_BODY_BYTES
    └── ServiceUnavailable  503  the queue (Redis) or the database cannot be reached

Physics input errors (:class:`app.physics.DamperInputError`) answer 422 naming the field;
FastAPI's own validation errors answer 422 keeping their field paths. A value the database
refuses to store or compare (SQLAlchemy's DataError: PostgreSQL takes no NUL character in text,
which the fuzzer sent in an id) answers 422 with the database's reason; its transaction was
rolled back, so nothing was half-written. An OverflowError (arithmetic on a number near the float
limit, which validation let through) answers 422 too.
"""

from __future__ import annotations

import logging

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from . import problems
from .problems import (  # noqa: F401  (the names this module's importers use)
    Conflict, LimitExceeded, NotFound, PayloadTooLarge, ProblemType, ServiceError, ServiceUnavailable, Unauthorized,
    internal_problem, jsonable as _jsonable, problem,
)
from .schemas.common import Problem

log = logging.getLogger(__name__)
PROBLEM_JSON = "application/problem+json"


def _validation(exc: RequestValidationError) -> tuple[str, dict]:
    errors = [{"loc": list(e.get("loc", ())), "msg": e.get("msg", ""), "type": e.get("type", "")} for e in exc.errors()]
    first = errors[0] if errors else {"loc": [], "msg": "invalid"}
    return f"{'.'.join(str(p) for p in first['loc'])}: {first['msg']}", {"errors": errors}


# The one table (`app.problems.PROBLEMS`, shared with the workers) plus FastAPI's own validation error.
PROBLEMS: dict[type[BaseException], ProblemType] = {
    **problems.PROBLEMS,
    RequestValidationError: ProblemType(422, "validation-error", "Invalid request", _validation),
}


def problem_response(body: dict, headers: dict[str, str] | None = None) -> JSONResponse:
    return JSONResponse(body, status_code=body["status"], media_type=PROBLEM_JSON, headers=headers)


def _problem_response_doc(description: str) -> dict:
    return {"description": description, "model": Problem, "content": {PROBLEM_JSON: {}}}


PROBLEM_RESPONSES = {
    401: _problem_response_doc("Missing or invalid API key (problem details)"),
    404: _problem_response_doc("Unknown id, or one of another team (problem details)"),
    409: _problem_response_doc("Not possible in the job's current state (problem details)"),
    413: _problem_response_doc("Body beyond MAX_BODY_BYTES (problem details)"),
    422: _problem_response_doc("Invalid input, naming the field, or beyond a limit (problem details)"),
    503: _problem_response_doc("Redis or the database unavailable (problem details)"),
}


async def _for(request: Request, exc: Exception) -> JSONResponse:
    body, headers = problem_of(exc, request.url.path)
    return problem_response(body, headers)


def problem_of(exc: Exception, path: str) -> tuple[dict, dict[str, str] | None]:
    """(problem body, extra headers) of an exception the table maps; LookupError for one it does not."""
    body = problems.problem_body(exc, path, PROBLEMS)
    headers = {"WWW-Authenticate": "Bearer"} if isinstance(exc, Unauthorized) else None
    return body, headers


def install(app: FastAPI) -> None:
    for exc_type in PROBLEMS:
        app.add_exception_handler(exc_type, _for)

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        slug = {404: "not-found", 405: "method-not-allowed"}.get(exc.status_code, "http-error")
        return problem_response(problem(exc.status_code, slug, str(exc.detail), str(exc.detail), request.url.path),
                                getattr(exc, "headers", None))

    @app.exception_handler(Exception)
    async def _internal(request: Request, exc: Exception) -> JSONResponse:
        log.exception("unhandled error on %s", request.url.path)
        return problem_response(internal_problem(request.url.path))
