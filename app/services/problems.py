"""RFC 9457 problem details: the one table of the service's errors and the body builder, used by
the API (`app.api.errors`, which adds FastAPI's own validation error) and by the workers
(`worker.jobs`), so a job that fails on a worker carries exactly the body the API would have
answered for the same error. Plain dicts, no web framework imports: the storage layer and the
workers build bodies too.

    ServiceError
    ├── NotFound            404  an id this team cannot see (another team's ids answer this too)
    ├── Unauthorized        401  missing or unknown API key
    ├── Conflict            409  e.g. a result asked for before its job succeeded
    ├── LimitExceeded       422  a request beyond a configured limit (names the setting)
    ├── PayloadTooLarge     413  a body beyond MAX_BODY_BYTES
    ├── ServiceUnavailable  503  the queue (Redis) or the database cannot be reached
    ├── TaskTimedOut        504  a task past JOB_TIMEOUT_S on its worker
    ├── UnknownJobKind      500  a stored job of a kind no worker knows (`app.jobs` registry)
    └── StoredInputsInvalid 500  a job's stored inputs that do not fit its kind's model

The library errors keep their own classes (DamperInputError, DynoFormatError, ...) and are mapped
here with the fields that locate them (field, line, column, row, step, ...).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any, Generic, NamedTuple, TypeVar

# re-exported: importers take them from here too
from app.core.problem import TYPE_BASE as TYPE_BASE
from app.core.problem import problem as problem
from app.core.read_limits import ReadLimitExceeded
from app.dyno.characterise import CharacterisationError
from app.dyno.model import DynoFormatError
from app.dyno.series import SeriesError
from app.exports.errors import ExportError
from app.physics.errors import ConvergenceError, DamperInputError
from app.sheets.errors import SheetError
from app.storage.db import DataError
from app.vehicle.errors import VehicleIntegrationError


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


class TaskTimedOut(ServiceError): ...


class UnknownJobKind(ServiceError): ...


class StoredInputsInvalid(ServiceError): ...


def jsonable(value: object) -> object:
    """The offending value as JSON can carry it: a non-finite number as its text ("nan", "inf")."""
    if isinstance(value, float) and not math.isfinite(value):
        return repr(value)
    return value if isinstance(value, (str, int, float, bool, type(None))) else repr(value)


E = TypeVar("E", bound=BaseException)


class ProblemType(NamedTuple, Generic[E]):
    """One row of the table: status, the slug of the type URI, the title, and ``describe``: the
    error -> (detail, the extra members of its body). A row is looked up by the class of the
    error it describes, so ``describe`` is only ever handed an instance of that class."""

    status: int
    slug: str
    title: str
    describe: Callable[[E], tuple[str, dict[str, object]]]


def _service(exc: ServiceError) -> tuple[str, dict[str, object]]:
    return exc.detail, dict(exc.extra)


def _damper_input(exc: DamperInputError) -> tuple[str, dict[str, object]]:
    return str(exc), {"field": exc.field, "constraint": exc.constraint, "value": jsonable(exc.value)}


def _dyno_format(exc: DynoFormatError) -> tuple[str, dict[str, object]]:
    return str(exc), {"line": exc.line, "column": jsonable(exc.column)}


def _series(exc: SeriesError) -> tuple[str, dict[str, object]]:
    return str(exc), {"field": exc.field}


def _sheet(exc: SheetError) -> tuple[str, dict[str, object]]:
    return str(exc), exc.to_dict()


def _export(exc: ExportError) -> tuple[str, dict[str, object]]:
    return str(exc), {"field": exc.field, "constraint": exc.constraint, "value": jsonable(exc.value)}


def _plain(exc: BaseException) -> tuple[str, dict[str, object]]:
    return str(exc), {}


def _converge(exc: ConvergenceError) -> tuple[str, dict[str, object]]:
    return str(exc), {
        "configuration": exc.configuration,
        "step": exc.step,
        "time_s": jsonable(exc.time_s),
        "residual_m3_s": jsonable(exc.residual_m3_s),
        "tolerance_m3_s": jsonable(exc.tolerance_m3_s),
        "iterations": exc.iterations,
    }


def _vehicle(exc: VehicleIntegrationError) -> tuple[str, dict[str, object]]:
    return str(exc), {
        "time_s": jsonable(exc.time_s),
        "segment": exc.segment,
        "steps": exc.steps,
        "method": exc.method,
        "rtol": jsonable(exc.rtol),
        "atol": jsonable(exc.atol),
    }


def _read_limit(exc: ReadLimitExceeded) -> tuple[str, dict[str, object]]:
    return str(exc), {"limit": exc.limit, **({"line": exc.line} if exc.line is not None else {})}


def _overflow(exc: OverflowError) -> tuple[str, dict[str, object]]:  # arithmetic on a user's number
    return f"a computation on the request's numbers overflowed: {exc}", {}


def _data(exc: DataError) -> tuple[str, dict[str, object]]:
    reason = str(exc.orig).strip().splitlines()[0] if exc.orig is not None else "invalid value"
    return f"the database refused a value: {reason}", {}


# exception class -> its problem type; the most specific class of an error's MRO wins
# ProblemType[Any]: each row's describe takes its own key's class, which a dict's type cannot say
PROBLEMS: dict[type[BaseException], ProblemType[Any]] = {
    NotFound: ProblemType(404, "not-found", "Not found", _service),
    Unauthorized: ProblemType(401, "unauthorized", "Missing or invalid API key", _service),
    Conflict: ProblemType(409, "conflict", "Not possible in the current state", _service),
    LimitExceeded: ProblemType(422, "limit-exceeded", "Request beyond a configured limit", _service),
    PayloadTooLarge: ProblemType(413, "payload-too-large", "Request body too large", _service),
    ServiceUnavailable: ProblemType(503, "service-unavailable", "A backing service is unavailable", _service),
    TaskTimedOut: ProblemType(504, "timeout", "The job ran out of time", _service),
    UnknownJobKind: ProblemType(500, "unknown-job-kind", "Unknown job kind", _service),
    StoredInputsInvalid: ProblemType(500, "stored-inputs-invalid", "The job's stored inputs are invalid", _service),
    ReadLimitExceeded: ProblemType(422, "limit-exceeded", "Request beyond a configured limit", _read_limit),
    DamperInputError: ProblemType(422, "invalid-damper-input", "Invalid damper input", _damper_input),
    DynoFormatError: ProblemType(422, "invalid-dyno-file", "The dyno file cannot be read", _dyno_format),
    CharacterisationError: ProblemType(422, "dyno-file-unusable", "The dyno log cannot be characterised", _plain),
    SeriesError: ProblemType(422, "invalid-test-series", "The test series cannot be built", _series),
    SheetError: ProblemType(422, "invalid-setup-sheet", "The setup sheet cannot be used", _sheet),
    ExportError: ProblemType(422, "not-exportable", "The result cannot be exported in this form", _export),
    ConvergenceError: ProblemType(422, "not-converged", "The solve did not converge", _converge),
    VehicleIntegrationError: ProblemType(
        422, "vehicle-not-converged", "The quarter-car integration did not converge", _vehicle
    ),
    DataError: ProblemType(422, "unstorable-value", "A value of the request the database cannot take", _data),
    OverflowError: ProblemType(
        422, "number-out-of-range", "A number of the request is too large to compute with", _overflow
    ),
}


def problem_type(
    exc: BaseException, table: Mapping[type[BaseException], ProblemType[Any]] = PROBLEMS
) -> ProblemType[Any]:
    """The table's entry for an error; LookupError for one it does not map."""
    for cls in type(exc).__mro__:
        if cls in table:
            return table[cls]
    raise LookupError(type(exc))


def problem_body(
    exc: BaseException, instance: str | None = None, table: Mapping[type[BaseException], ProblemType[Any]] = PROBLEMS
) -> dict[str, Any]:
    """The problem body of a mapped error; LookupError for one the table does not map."""
    kind = problem_type(exc, table)
    detail, extras = kind.describe(exc)
    return problem(kind.status, kind.slug, kind.title, detail, instance, **extras)


def internal_problem(instance: str | None, detail: str = "the server failed to handle this request") -> dict[str, Any]:
    return problem(500, "internal-error", "Internal error", detail, instance)
