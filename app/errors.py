"""Errors of the service and their RFC 9457 problem details, from one mapping table.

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
import math

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from sqlalchemy.exc import DataError
from starlette.exceptions import HTTPException as StarletteHTTPException

from app.dyno.characterise import CharacterisationError
from app.dyno.model import DynoFormatError
from app.physics import DamperInputError
from app.sheets import SheetError

from .problems import problem
from .schemas.common import Problem

log = logging.getLogger(__name__)
PROBLEM_JSON = "application/problem+json"


class ServiceError(Exception):
    def __init__(self, detail: str, **extra: object) -> None:
        super().__init__(detail)
        self.detail = detail
        self.extra = extra


class NotFound(ServiceError): ...


class Unauthorized(ServiceError): ...


class Conflict(ServiceError): ...


class LimitExceeded(ServiceError): ...


class PayloadTooLarge(ServiceError): ...


class ServiceUnavailable(ServiceError): ...


# exception class -> (status, type slug, title)
PROBLEMS: dict[type[Exception], tuple[int, str, str]] = {
    NotFound: (404, "not-found", "Not found"),
    Unauthorized: (401, "unauthorized", "Missing or invalid API key"),
    Conflict: (409, "conflict", "Not possible in the current state"),
    LimitExceeded: (422, "limit-exceeded", "Request beyond a configured limit"),
    PayloadTooLarge: (413, "payload-too-large", "Request body too large"),
    ServiceUnavailable: (503, "service-unavailable", "A backing service is unavailable"),
    DamperInputError: (422, "invalid-damper-input", "Invalid damper input"),
    DynoFormatError: (422, "invalid-dyno-file", "The dyno file cannot be read"),
    CharacterisationError: (422, "dyno-file-unusable", "The dyno log cannot be characterised"),
    SheetError: (422, "invalid-setup-sheet", "The setup sheet cannot be used"),
    RequestValidationError: (422, "validation-error", "Invalid request"),
    DataError: (422, "unstorable-value", "A value of the request the database cannot take"),
    OverflowError: (422, "number-out-of-range", "A number of the request is too large to compute with"),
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


def _mapped(exc: Exception) -> tuple[int, str, str]:
    for cls in type(exc).__mro__:
        if cls in PROBLEMS:
            return PROBLEMS[cls]
    raise LookupError(type(exc))


async def _for(request: Request, exc: Exception) -> JSONResponse:
    body, headers = problem_of(exc, request.url.path)
    return problem_response(body, headers)


def problem_of(exc: Exception, path: str) -> tuple[dict, dict[str, str] | None]:
    """(problem body, extra headers) of an exception the table maps; LookupError for one it does not."""
    status, slug, title = _mapped(exc)
    if isinstance(exc, RequestValidationError):
        errors = [
            {"loc": list(e.get("loc", ())), "msg": e.get("msg", ""), "type": e.get("type", "")} for e in exc.errors()
        ]
        first = errors[0] if errors else {"loc": [], "msg": "invalid"}
        detail = f"{'.'.join(str(p) for p in first['loc'])}: {first['msg']}"
        return problem(status, slug, title, detail, path, errors=errors), None
    if isinstance(exc, DamperInputError):
        return problem(status, slug, title, str(exc), path, field=exc.field, constraint=exc.constraint,
                       value=_jsonable(exc.value)), None
    if isinstance(exc, DynoFormatError):
        return problem(status, slug, title, str(exc), path, line=exc.line, column=_jsonable(exc.column)), None
    if isinstance(exc, SheetError):
        return problem(status, slug, title, str(exc), path, **exc.to_dict()), None
    if isinstance(exc, CharacterisationError):
        return problem(status, slug, title, str(exc), path), None
    if isinstance(exc, OverflowError):  # arithmetic on a user's number in the API process
        return problem(status, slug, title, f"a computation on the request's numbers overflowed: {exc}", path), None
    if isinstance(exc, DataError):
        reason = str(exc.orig).strip().splitlines()[0] if exc.orig is not None else "invalid value"
        return problem(status, slug, title, f"the database refused a value: {reason}", path), None
    headers = {"WWW-Authenticate": "Bearer"} if isinstance(exc, Unauthorized) else None
    return problem(status, slug, title, exc.detail, path, **exc.extra), headers


def internal_problem(path: str) -> dict:
    return problem(500, "internal-error", "Internal error", "the server failed to handle this request", path)


def _jsonable(value: object) -> object:
    """The offending value as JSON can carry it: a non-finite number as its text ("nan", "inf")."""
    if isinstance(value, float) and not math.isfinite(value):
        return repr(value)
    return value if isinstance(value, (str, int, float, bool, type(None))) else repr(value)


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
