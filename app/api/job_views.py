"""How a job is shown (`JobOut`: status, progress, elapsed time and time left, links) and how a
submit is accepted (stored, queued, answered 202 with its Location). Every router that takes a job
and the submit path beside FastAPI (`app.api.submit`) use these, so none of them imports another's
router module."""

from __future__ import annotations

from datetime import UTC, datetime

from fastapi import Response

from app.core.config import Settings
from app.jobs.kinds import KINDS
from app.jobs.writer import JobWriter
from app.schemas.jobs import DamperUsed, JobOut, JobSummary
from app.services.problems import NotFound
from app.storage import repo
from app.storage.db import session_scope
from app.storage.models import Job, utc_now
from app.storage.repo import NewJob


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
            "links": links(job),
        }
    )


def job_summary(job: Job) -> JobSummary:
    """A stored job as a list shows it (no progress: that reads its tasks)."""
    return JobSummary.model_validate(
        {
            "id": job.id,
            "kind": job.kind,
            "status": job.status,
            "created_at": job.created_at,
            "started_at": job.started_at,
            "finished_at": job.finished_at,
            "damper": DamperUsed(id=job.damper_id, version=job.damper_version, preset=job.preset),
            "model_version": job.model_version,
            "error_title": (job.error or {}).get("title"),
            "links": links(job),
        }
    )


def links(job: Job | NewJob) -> dict[str, str]:
    return {"self": f"/v1/jobs/{job.id}", "result": KINDS[job.kind].result_link.format(id=job.id)}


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
