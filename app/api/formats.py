"""Content negotiation for results: JSON by default, CSV on `Accept: text/csv` or `?format=csv`."""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from typing import Annotated, Literal

import numpy as np
import numpy.typing as npt
from fastapi import Query, Request
from fastapi.responses import JSONResponse, Response

from app.physics.tables import json_ready, write_arrays_csv, write_rows_csv
from app.schemas.results import Responses

FormatQuery = Annotated[Literal["json", "csv"] | None, Query(description="Response format; overrides Accept.")]
CSV_RESPONSES: Responses = {200: {"content": {"text/csv": {}, "application/json": {}}}}


def wants_csv(request: Request, format: str | None) -> bool:
    if format is not None:
        return format == "csv"
    return "text/csv" in request.headers.get("accept", "")


def arrays_csv(arrays: Mapping[str, npt.NDArray[np.float64]], summary: Mapping[str, object]) -> Response:
    buffer = io.StringIO()
    write_arrays_csv(arrays, summary, buffer)
    return Response(buffer.getvalue(), media_type="text/csv")


def rows_csv(rows: Sequence[Mapping[str, object]]) -> Response:
    buffer = io.StringIO()
    write_rows_csv(rows, buffer)
    return Response(buffer.getvalue(), media_type="text/csv")


def json_response(data: object, status_code: int = 200, headers: dict[str, str] | None = None) -> JSONResponse:
    return JSONResponse(json_ready(data), status_code=status_code, headers=headers)
