from __future__ import annotations

import time
from typing import Annotated

from fastapi import APIRouter, Query, Request
from fastapi.concurrency import run_in_threadpool

from app.api.deps import IdFilter, Limit, Offset, SettingsDep, TeamDep
from app.api.errors import problem_responses
from app.api.job_views import job_summary, job_view
from app.jobs.events import publish_job_event
from app.services.problems import Conflict, NotFound

from ..schemas.jobs import JobKindName, JobList, JobOut, JobStatus
from ..storage import repo
from ..storage.db import session_scope

router = APIRouter(prefix="/v1/jobs", tags=["jobs"])
POLL_FIRST_S, POLL_GROWTH, POLL_MAX_S = 0.005, 1.5, 0.25
"""Long-poll re-reads: soon at first (most solves end within tens of ms), then less often."""


@router.get(
    "",
    operation_id="listJobs",
    responses=problem_responses(401, 422),
    summary="The team's jobs, oldest first, by kind, status or damper (a lost job id is not a lost result)",
)
def list_jobs(
    team: TeamDep,
    settings: SettingsDep,
    kind: JobKindName | None = None,
    status: JobStatus | None = None,
    damper_id: IdFilter = None,
    preset: Annotated[str | None, Query(max_length=100, description="A preset's name.")] = None,
    limit: Limit = 100,
    offset: Offset = 0,
) -> JobList:
    with session_scope(settings.database_url, write=False) as session:
        rows = repo.list_jobs(
            session, team, limit, offset, kind=kind, status=status, damper_id=damper_id, preset=preset
        )
        items = [job_summary(job) for job in rows]
    return JobList(items=items, limit=limit, offset=offset)


@router.get(
    "/{job_id}",
    operation_id="getJob",
    responses=problem_responses(401, 404, 422),
    summary="Status, progress and error of a job",
)
async def get_job(
    job_id: str,
    team: TeamDep,
    settings: SettingsDep,
    request: Request,
    wait: Annotated[float, Query(ge=0, le=3600, description="Long-poll: seconds [s] to wait for the job to end.")] = 0,
) -> JobOut:
    deadline = time.monotonic() + min(wait, settings.long_poll_max_s)
    pause = POLL_FIRST_S
    while True:
        view = await run_in_threadpool(job_view, settings, team, job_id)
        left = deadline - time.monotonic()
        if view.status in repo.TERMINAL or left <= 0:
            return view
        await request.app.state.job_events.wait(job_id, min(pause, left))  # or sooner, when the job changes
        pause = min(pause * POLL_GROWTH, POLL_MAX_S)


@router.delete(
    "/{job_id}",
    operation_id="cancelJob",
    responses=problem_responses(401, 404, 409, 422),
    summary="Cancel a queued or running job",
)
def cancel_job(job_id: str, team: TeamDep, settings: SettingsDep) -> JobOut:
    with session_scope(settings.database_url) as session:
        job = repo.get_job(session, team, job_id)
        if job is None:
            raise NotFound(f"no job {job_id}")
        if not repo.cancel_job(session, job):
            raise Conflict(f"job {job_id} has already ended ({job.status})", job_status=job.status)
    publish_job_event(settings, job_id)
    return job_view(settings, team, job_id)
