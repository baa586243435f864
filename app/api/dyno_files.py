from __future__ import annotations

import json
from typing import Annotated, Any, Literal

from fastapi import APIRouter, File, Form, Request, Response, UploadFile, status
from fastapi.concurrency import run_in_threadpool
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from pydantic import ValidationError

from app.api.deps import Limit, Offset, SettingsDep, TeamDep
from app.api.errors import busy_response, problem_responses
from app.dyno.model import ParseHints
from app.services.dyno import reinterpret_dyno_file, upload_dyno_file
from app.services.problems import NotFound
from app.services.uploads import ReadersBusy, staged
from app.storage.models import DynoFile

from ..schemas.dyno import (
    DynoFileList,
    DynoFileOut,
    DynoFileSummary,
    DynoInterpretationCreate,
    DynoInterpretationList,
    DynoInterpretationSummary,
    ParseOptions,
)
from ..schemas.results import binary, created_response
from ..storage import repo
from ..storage.db import session_scope
from .downloads import content_disposition

router = APIRouter(prefix="/v1/dyno-files", tags=["dyno files"])

MAPPING_FORM_CHARS = 4000
"""Characters of one JSON mapping form field: seven roles with long column names fit many times."""


def _invalid(loc: tuple[str | int, ...], msg: str, value: object) -> RequestValidationError:
    return RequestValidationError([{"type": "value_error", "loc": ("body", *loc), "msg": msg, "input": value}])


def _mapping_hints(fields: dict[str, str | None], sheet: str | None) -> dict[str, Any]:
    """The JSON mapping form fields as ParseHints fields (checked with the other hints by
    :func:`_checked`)."""
    hints: dict[str, Any] = {}
    for name, text in fields.items():
        if text is None or not text.strip():
            continue
        try:
            value = json.loads(text)
        except json.JSONDecodeError as exc:
            raise _invalid((name,), f"not JSON ({exc.msg} at character {exc.pos}): expected an object", text) from None
        if not isinstance(value, dict):
            raise _invalid((name,), "expected a JSON object {role: value}", text)
        hints[name] = value
    if sheet is not None and sheet.strip():
        hints["sheet"] = int(sheet) if sheet.strip().isdigit() else sheet.strip()
    return hints


def _checked(hints: dict[str, Any]) -> dict[str, Any]:
    """The hints, once validated as ParseHints before the upload is staged: a bad one is a 422
    naming its field and key. The one check of the whole model (not of a field) is the force
    hints contradicting each other, named by the field that replaces the older one."""
    try:
        ParseHints(**hints)
    except ValidationError as exc:
        error = exc.errors()[0]
        loc = tuple(p for p in error["loc"] if p != "[key]") or ("force_positive",)
        raise _invalid(loc, error["msg"], error.get("input")) from None
    return hints


def _out(row: DynoFile) -> DynoFileOut:
    s = row.summary
    return DynoFileOut(
        id=row.id,
        filename=row.filename,
        content_sha256=row.content_sha256,
        size_bytes=row.size_bytes,
        created_at=row.created_at,
        kind=s["kind"],
        samples=s["samples"],
        detected=s["detected"],
        metadata=s["metadata"],
        characterisation=s.get("characterisation"),
        interpretation_of=row.interpretation_of,
        hints=ParseOptions(**row.hints),
    )


@router.post(
    "",
    status_code=status.HTTP_201_CREATED,
    operation_id="uploadDynoFile",
    responses={**created_response("dyno file"), **problem_responses(400, 401, 409, 413, 422, 503)},
    response_model=DynoFileOut,  # the return type names the busy answer too
    summary="Upload a dyno log (original bytes kept once; the same bytes with the same options answer 409 "
    "with the stored interpretation, with other options they make a new one)",
)
async def upload(
    team: TeamDep,
    settings: SettingsDep,
    request: Request,
    response: Response,
    file: Annotated[UploadFile, File(description="The dyno export: delimited text, XLSX or legacy .xls.")],
    time_unit: Annotated[Literal["s", "ms"] | None, Form(description="Unit of time when the file has none.")] = None,
    position_unit: Annotated[Literal["m", "mm", "cm", "in"] | None, Form(description="Unit of position.")] = None,
    force_unit: Annotated[Literal["N", "kN", "lbf", "kgf"] | None, Form(description="Unit of force.")] = None,
    velocity_unit: Annotated[Literal["m/s", "mm/s", "in/s"] | None, Form(description="Unit of velocity.")] = None,
    sign_convention: Annotated[
        Literal["auto", "compression_positive", "compression_negative"],
        Form(description="Whether compression force is positive in the file."),
    ] = "auto",
    position_increases: Annotated[
        Literal["auto", "compression", "extension"],
        Form(description="Which way the file's position grows; auto decides from the gas force."),
    ] = "auto",
    force_positive: Annotated[
        Literal["auto", "compression", "extension"],
        Form(description="In which direction the file's force is positive; auto decides from the static gas force."),
    ] = "auto",
    sample_rate_hz: Annotated[
        float | None, Form(gt=0, le=1e7, description="Sampling rate [Hz] without a time column.")
    ] = None,
    columns: Annotated[
        str | None,
        Form(
            max_length=MAPPING_FORM_CHARS,
            description='JSON {role: column name or number (1 = first)}, e.g. {"force": "Load (kg)", "position": 2}; '
            "roles: time, position, velocity, force, temperature, pressure, sample_rate.",
        ),
    ] = None,
    units: Annotated[
        str | None,
        Form(
            max_length=MAPPING_FORM_CHARS,
            description='JSON {role: unit}, e.g. {"force": "kg"}; replaces the unit the file states.',
        ),
    ] = None,
    scale: Annotated[
        str | None,
        Form(
            max_length=MAPPING_FORM_CHARS,
            description='JSON {role: factor} applied to the file\'s numbers, e.g. {"force": 9.80665}.',
        ),
    ] = None,
    offset: Annotated[
        str | None,
        Form(
            max_length=MAPPING_FORM_CHARS,
            description="JSON {role: value} added after the scale, in the role's unit.",
        ),
    ] = None,
    sheet: Annotated[
        str | None,
        Form(max_length=200, description="Workbook sheet: its name, or its number (1 = first)."),
    ] = None,
) -> DynoFileOut | JSONResponse:
    hints: dict[str, Any] = {
        k: v
        for k, v in {
            "time_unit": time_unit,
            "position_unit": position_unit,
            "force_unit": force_unit,
            "velocity_unit": velocity_unit,
            "sign_convention": sign_convention,
            "position_increases": position_increases,
            "force_positive": force_positive,
            "sample_rate_hz": sample_rate_hz,
        }.items()
        if v is not None
    }
    hints.update(_mapping_hints({"columns": columns, "units": units, "scale": scale, "offset": offset}, sheet))
    hints = _checked(hints)
    # The event loop only hands the file on: a reader process parses it (app.services.uploads).
    async with staged(file, settings.max_upload_bytes) as upload:
        try:
            row = await run_in_threadpool(
                upload_dyno_file, settings, request.app.state.parse_pool, team, file.filename or "upload", upload, hints
            )
        except ReadersBusy as exc:
            return busy_response(exc, request.url.path)
    response.headers["Location"] = f"/v1/dyno-files/{row.id}"
    return _out(row)


@router.get("", operation_id="listDynoFiles", responses=problem_responses(401, 422), summary="The team's dyno files")
def list_files(
    team: TeamDep,
    settings: SettingsDep,
    limit: Limit = 100,
    offset: Offset = 0,
) -> DynoFileList:
    with session_scope(settings.database_url, write=False) as session:
        items = [
            DynoFileSummary.model_validate(r, from_attributes=True)
            for r in repo.list_dyno_files(session, team, limit, offset)
        ]
    return DynoFileList(items=items, limit=limit, offset=offset)


@router.get(
    "/{file_id}",
    operation_id="getDynoFile",
    responses=problem_responses(401, 404, 422),
    summary="What was parsed and measured in a dyno file",
)
def get_file(file_id: str, team: TeamDep, settings: SettingsDep) -> DynoFileOut:
    with session_scope(settings.database_url, write=False) as session:
        row = repo.get_dyno_file(session, team, file_id)
        if row is None:
            raise NotFound(f"no dyno file {file_id}")
        return _out(row)


@router.get(
    "/{file_id}/content",
    operation_id="getDynoFileContent",
    summary="The original bytes of a dyno file",
    responses={**binary("application/octet-stream", "The file's original bytes"), **problem_responses(401, 404, 422)},
    response_class=Response,
)
def get_content(file_id: str, team: TeamDep, settings: SettingsDep) -> Response:
    with session_scope(settings.database_url, write=False) as session:
        row = repo.get_dyno_file(session, team, file_id)
        if row is None:
            raise NotFound(f"no dyno file {file_id}")
        return Response(
            repo.dyno_content_bytes(session, row.content_id),
            media_type="application/octet-stream",
            headers={"Content-Disposition": content_disposition(row.filename)},
        )


@router.delete(
    "/{file_id}",
    status_code=status.HTTP_204_NO_CONTENT,
    operation_id="deleteDynoFile",
    responses=problem_responses(401, 404, 422),
    summary="Delete a dyno file (correlations keep its hash; the bytes stay while another interpretation reads them)",
)
def delete_file(file_id: str, team: TeamDep, settings: SettingsDep) -> Response:
    with session_scope(settings.database_url) as session:
        row = repo.get_dyno_file(session, team, file_id)
        if row is None:
            raise NotFound(f"no dyno file {file_id}")
        repo.delete_dyno_file(session, row)
    return Response(status_code=status.HTTP_204_NO_CONTENT)


@router.post(
    "/{file_id}/interpretations",
    status_code=status.HTTP_201_CREATED,
    operation_id="reinterpretDynoFile",
    responses={**created_response("dyno file"), **problem_responses(400, 401, 404, 409, 413, 422, 503)},
    response_model=DynoFileOut,  # the return type names the busy answer too
    summary="Read a stored dyno file again with other parse options (a new dyno file of the same bytes)",
)
async def reinterpret(
    file_id: str,
    body: DynoInterpretationCreate,
    team: TeamDep,
    settings: SettingsDep,
    request: Request,
    response: Response,
) -> DynoFileOut | JSONResponse:
    hints = body.model_dump(mode="json", exclude_defaults=True)
    try:
        row = await run_in_threadpool(
            reinterpret_dyno_file, settings, request.app.state.parse_pool, team, file_id, hints
        )
    except ReadersBusy as exc:
        return busy_response(exc, request.url.path)
    response.headers["Location"] = f"/v1/dyno-files/{row.id}"
    return _out(row)


@router.get(
    "/{file_id}/interpretations",
    operation_id="listDynoFileInterpretations",
    responses=problem_responses(401, 404, 422),
    summary="Every interpretation of a dyno file's bytes, oldest first",
)
def list_interpretations(
    file_id: str, team: TeamDep, settings: SettingsDep, limit: Limit = 100, offset: Offset = 0
) -> DynoInterpretationList:
    with session_scope(settings.database_url, write=False) as session:
        row = repo.get_dyno_file(session, team, file_id)
        if row is None:
            raise NotFound(f"no dyno file {file_id}")
        items = [
            DynoInterpretationSummary(
                id=r.id,
                filename=r.filename,
                created_at=r.created_at,
                interpretation_of=r.interpretation_of,
                hints=ParseOptions(**r.hints),
                kind=r.summary["kind"],
                samples=r.summary["samples"],
            )
            for r in repo.dyno_interpretations(session, row.content_id, limit, offset)
        ]
    return DynoInterpretationList(items=items, limit=limit, offset=offset)
