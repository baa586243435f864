from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

from app.core.config import Settings
from app.services.problems import Conflict, NotFound

from ..storage import repo
from ..storage.db import Session, session_scope
from ..storage.models import Job


@contextmanager
def finished_job(
    settings: Settings, team_id: str, job_id: str, kind: str | tuple[str, ...]
) -> Iterator[tuple[Session, Job]]:
    """(session, job) of a succeeded job of this team and kind (or of one of several kinds, named
    by the first); 404 or 409 otherwise."""
    kinds = (kind,) if isinstance(kind, str) else kind
    kind = kinds[0]
    with session_scope(settings.database_url, write=False) as session:
        job = repo.get_job(session, team_id, job_id)
        if job is None or job.kind not in kinds:
            raise NotFound(f"no {kind} {job_id}")
        if job.status != repo.SUCCEEDED:
            raise Conflict(
                f"{kind} {job_id} is {job.status}; results exist only for succeeded jobs", job_status=job.status
            )
        yield session, job
