from __future__ import annotations

from datetime import datetime
from typing import Any, Generic, TypeVar

from pydantic import BaseModel, ConfigDict, Field


T = TypeVar("T")


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class Problem(BaseModel):
    """RFC 9457 problem details."""

    type: str
    title: str
    status: int = Field(description="HTTP status code [-].")
    detail: str
    instance: str | None = None
    field: str | None = Field(None, description="Dotted path of the offending input, when there is one.")
    errors: list[dict[str, Any]] | None = Field(None, description="Every validation error with its field path.")


class Page(BaseModel, Generic[T]):
    """One page of a list: the items, and the paging that produced it."""

    items: list[T]
    limit: int = Field(description="Page size [-].")
    offset: int = Field(description="Items skipped [-].")


class Timestamps(BaseModel):
    created_at: datetime
    updated_at: datetime | None = None
