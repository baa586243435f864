"""Test series: runs of uploaded dyno files and their peak-velocity diagram (`app.dyno.series`),
and the correlation of that diagram with the model (answered at `/v1/correlations/{id}`)."""

from __future__ import annotations

from fastapi import APIRouter, Response, status
from fastapi.concurrency import run_in_threadpool

from app.api.deps import Limit, Offset, SettingsDep, TeamDep, WriterDep
from app.api.errors import problem_responses
from app.services.problems import NotFound
from app.services.series import create_series, get_series
from app.storage.models import TestSeries

from ..jobs.kinds import KINDS
from ..schemas.jobs import JobOut
from ..schemas.results import created_response, queued_response
from ..schemas.series import (
    SeriesCorrelationCreate,
    SeriesCreate,
    SeriesList,
    SeriesOut,
    SeriesRunOut,
    SeriesSummary,
)
from ..storage import repo
from ..storage.db import session_scope
from .job_views import accepted

router = APIRouter(prefix="/v1/test-series", tags=["test series"])


def _out(row: TestSeries, correlations: list[str]) -> SeriesOut:
    return SeriesOut(
        id=row.id,
        name=row.name,
        created_at=row.created_at,
        static_force_n=row.pvp["static_force_n"],
        runs=[SeriesRunOut.model_validate(run) for run in row.pvp["runs"]],
        warnings=row.pvp.get("warnings") or [],
        correlations=correlations,
    )


@router.post(
    "",
    status_code=status.HTTP_201_CREATED,
    operation_id="createTestSeries",
    responses={**created_response("test series"), **problem_responses(400, 401, 404, 413, 422, 503)},
    summary="Make a test series of runs of uploaded dyno files: its peak-velocity diagram (thesis 2.3)",
)
def create(body: SeriesCreate, team: TeamDep, settings: SettingsDep, response: Response) -> SeriesOut:
    row = create_series(settings, team, body)
    response.headers["Location"] = f"/v1/test-series/{row.id}"
    return _out(row, [])


@router.get("", operation_id="listTestSeries", responses=problem_responses(401, 422), summary="The team's test series")
def list_series(team: TeamDep, settings: SettingsDep, limit: Limit = 100, offset: Offset = 0) -> SeriesList:
    with session_scope(settings.database_url, write=False) as session:
        items = [
            SeriesSummary(id=r.id, name=r.name, created_at=r.created_at, run_count=len(r.runs))
            for r in repo.list_test_series(session, team, limit, offset)
        ]
    return SeriesList(items=items, limit=limit, offset=offset)


@router.get(
    "/{series_id}",
    operation_id="getTestSeries",
    responses=problem_responses(401, 404, 422),
    summary="A test series: its runs' points, warnings and correlations",
)
def get_one(series_id: str, team: TeamDep, settings: SettingsDep) -> SeriesOut:
    return _out(*get_series(settings, team, series_id))


@router.delete(
    "/{series_id}",
    status_code=status.HTTP_204_NO_CONTENT,
    operation_id="deleteTestSeries",
    responses=problem_responses(401, 404, 422),
    summary="Delete a test series (its correlations keep their points)",
)
def delete(series_id: str, team: TeamDep, settings: SettingsDep) -> Response:
    with session_scope(settings.database_url) as session:
        row = repo.get_test_series(session, team, series_id)
        if row is None:
            raise NotFound(f"no test series {series_id}")
        repo.delete_test_series(session, row)
    return Response(status_code=status.HTTP_204_NO_CONTENT)


@router.post(
    "/{series_id}/correlations",
    status_code=status.HTTP_202_ACCEPTED,
    operation_id="createTestSeriesCorrelation",
    responses={**queued_response(), **problem_responses(400, 401, 404, 413, 422, 503)},
    response_model=JobOut,
    summary="Queue a correlation of a series' PVP with the model's exact sine tests at the same peak velocities",
)
async def create_correlation(
    series_id: str, body: SeriesCorrelationCreate, team: TeamDep, settings: SettingsDep, writer: WriterDep
) -> Response:
    kind = KINDS["series_correlation"]
    return await accepted(writer, await run_in_threadpool(kind.prepare, settings, team, series_id, body))
