from __future__ import annotations

from datetime import datetime
from typing import Any, Generic, TypeVar

from pydantic import BaseModel, ConfigDict, Field


T = TypeVar("T")


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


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
