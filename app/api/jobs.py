from __future__ import annotations

import time
from datetime import UTC, datetime
from typing import Annotated

from fastapi import APIRouter, Query, Request, Response
from fastapi.concurrency import run_in_threadpool

from app.api.deps import SettingsDep, TeamDep
from app.api.errors import problem_responses
from app.core.config import Settings
from app.jobs.events import publish_job_event
from app.jobs.writer import JobWriter
from app.services.problems import Conflict, NotFound

from ..jobs.kinds import KINDS
from ..schemas.jobs import DamperUsed, JobOut
from ..storage import repo
from ..storage.db import session_scope
from ..storage.models import Job, utc_now
from ..storage.repo import NewJob

router = APIRouter(prefix="/v1/jobs", tags=["jobs"])
POLL_FIRST_S, POLL_GROWTH, POLL_MAX_S = 0.005, 1.5, 0.25
"""Long-poll re-reads: soon at first (most solves end within tens of ms), then less often."""


def job_out(job: Job | NewJob, progress: float, attempts: int) -> JobOut:
    elapsed_s, eta_s = timing(job.status, job.started_at, job.finished_at, progress)
    # validated from the stored row: kind and status are the model's literals, str in the table
    return JobOut.model_validate(
        {
            "id": job.id,
            "kind": job.kind,
            "status": job.status,
            "progress": progress,
            "created_at": job.created_at,
            "started_at": job.started_at,
            "finished_at": job.finished_at,
            "elapsed_s": elapsed_s,
            "eta_s": eta_s,
            "error": job.error,
            "damper": DamperUsed(id=job.damper_id, version=job.damper_version, preset=job.preset),
            "model_version": job.model_version,
            "tasks": job.task_count,
            "attempts": attempts,
            "links": {"self": f"/v1/jobs/{job.id}", "result": KINDS[job.kind].result_link.format(id=job.id)},
        }
    )


def timing(
    status: str, started_at: datetime | None, finished_at: datetime | None, progress: float
) -> tuple[float | None, float | None]:
    """(elapsed [s], estimated time left [s]) of a job. The estimate assumes the rest goes at the
    pace so far: elapsed x (1 - progress) / progress."""
    if started_at is None:
        return None, None
    end = finished_at if finished_at is not None else utc_now()
    elapsed_s = max(0.0, (_aware(end) - _aware(started_at)).total_seconds())
    if status == "succeeded":
        return elapsed_s, 0.0
    if status != "running" or not 0.0 < progress < 1.0:
        return elapsed_s, None
    return elapsed_s, elapsed_s * (1.0 - progress) / progress


def _aware(moment: datetime) -> datetime:
    """SQLite gives the stored UTC times back without their zone."""
    return moment if moment.tzinfo is not None else moment.replace(tzinfo=UTC)


def job_view(settings: Settings, team_id: str, job_id: str) -> JobOut:
    with session_scope(settings.database_url, write=False) as session:
        job = repo.get_job(session, team_id, job_id)
        if job is None:
            raise NotFound(f"no job {job_id}")
        return job_out(job, repo.job_progress(session, job), repo.most_attempts(session, job.id))


async def accepted(writer: JobWriter, job: NewJob) -> Response:
    """Store and queue the job (with whatever other submits are waiting: `app.jobs.writer`), then
    202 Accepted with the job as it was submitted (queued) and its Location; no second read."""
    await writer.accept(job)
    return accepted_response(job)


def accepted_response(job: NewJob) -> Response:
    return Response(
        job_out(job, 0.0, 0).model_dump_json(), 202, {"Location": f"/v1/jobs/{job.id}"}, media_type="application/json"
    )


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
