from __future__ import annotations

import math
from datetime import datetime
from typing import Any, Generic, TypeVar

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator
from pydantic_core import InitErrorDetails, PydanticCustomError

T = TypeVar("T")


class Strict(BaseModel):
    """The base of every request model: unknown fields refused, and no NaN or infinity anywhere.

    Python's JSON parser (FastAPI's) reads ``NaN``, ``Infinity`` and ``1e999`` as floats, and
    ``allow_inf_nan=False`` covers only float fields: the values of ``dict[str, Any]`` and
    ``list[Any]`` fields (a sweep's ``vary``, ``overrides``) and nested models with their own
    configuration would carry them to a worker. So the raw input is walked once, and the first
    non-finite number found is refused with its own path (``vary.settings.x.2``)."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    @model_validator(mode="before")
    @classmethod
    def _finite_numbers_only(cls, data: Any) -> Any:
        found = first_non_finite(data)
        if found is not None:
            path, value = found
            raise ValidationError.from_exception_data(
                cls.__name__,
                [
                    InitErrorDetails(
                        type=PydanticCustomError(
                            "finite_number", "Input should be a finite number, not {value}", {"value": repr(value)}
                        ),
                        loc=path,
                        input=repr(value),
                    )
                ],
            )
        return data


def first_non_finite(data: Any) -> tuple[tuple[str | int, ...], float] | None:
    """(path, value) of a NaN or infinite float in JSON-like data (dicts, lists), else None; at each
    level the numbers are looked at before the containers beside them. Iterative: a deeply nested body must not end in a RecursionError (a 500)."""
    if isinstance(data, float):
        return ((), data) if not math.isfinite(data) else None
    if not isinstance(data, (dict, list, tuple)):
        return None
    stack: list[tuple[tuple[str | int, ...], Any]] = [((), data)]
    while stack:
        path, value = stack.pop()
        items = value.items() if isinstance(value, dict) else enumerate(value)
        nested = []
        for key, item in items:
            if isinstance(item, float):
                if not math.isfinite(item):
                    return (*path, key), item
            elif isinstance(item, (dict, list, tuple)):
                nested.append(((*path, key), item))
        # Containers after the numbers beside them; document order among themselves.
        stack.extend(reversed(nested))
    return None


class ValidationIssue(BaseModel):
    """One validation error as FastAPI reports it, with its field path."""

    loc: list[str | int] = Field(description="Where: body, query or path, then field names and list indices [-].")
    msg: str = Field(description="What was expected.")
    type: str = Field(description="Pydantic's error type (missing, greater_than, extra_forbidden ...).")


class Problem(BaseModel):
    """RFC 9457 problem details (``application/problem+json``). Besides the standard members a
    problem carries the ones of its type, all optional; a client ignores members it does not know."""

    type: str = Field(description="URI of the problem type.")
    title: str = Field(description="Short summary of the problem type.")
    status: int = Field(description="HTTP status code [-].")
    detail: str = Field(description="What went wrong with this request, naming the field or the limit.")
    instance: str | None = Field(None, description="Path of the request.")
    field: str | None = Field(None, description="Dotted path of the offending input, when there is one.")
    constraint: str | None = Field(None, description="The rule the input broke.")
    value: Any = Field(None, description="The offending value; a non-finite number as its text.")
    limit: str | None = Field(None, description="Name of the setting whose limit the request exceeds.")
    line: int | None = Field(None, description="Line of the uploaded file, from 1 [-].")
    column: int | str | None = Field(None, description="Column of the uploaded file: index [-] or name.")
    row: int | None = Field(None, description="Row of the setup sheet, from 1 [-].")
    errors: list[ValidationIssue] | None = Field(None, description="Every validation error with its field path.")


class Page(BaseModel, Generic[T]):
    """One page of a list: the items, and the paging that produced it."""

    items: list[T]
    limit: int = Field(description="Page size [-].")
    offset: int = Field(description="Items skipped [-].")


class Timestamps(BaseModel):
    created_at: datetime
    updated_at: datetime | None = None
