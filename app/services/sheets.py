"""Setup sheets in the service: validate at upload (422 naming the row and column), pin the team's
dampers as they are now, and let a worker fill the sheet in."""

from __future__ import annotations

import base64

from app.core.bounded_pool import BoundedPool
from app.core.config import Settings
from app.core.read_limits import ReadLimits
from app.core.version import MODEL_VERSION
from app.services.problems import PayloadTooLarge
from app.services.uploads import StagedUpload, run_reader, setup_sheet_dampers
from app.storage.repo import NewJob


def prepare_setup_sheet(
    settings: Settings, pool: BoundedPool, team_id: str, filename: str, upload: StagedUpload
) -> NewJob:
    """Read and validate the sheet in a reader process (``app.services.uploads``: bounded in rows,
    columns, time and memory), which also pins the team's dampers it names; the job carries them."""
    if upload.size_bytes > settings.max_body_bytes:
        raise PayloadTooLarge(
            f"the sheet exceeds MAX_BODY_BYTES = {settings.max_body_bytes} bytes", limit="MAX_BODY_BYTES"
        )
    used, setups = run_reader(
        pool, setup_sheet_dampers, upload.path, filename, settings.database_url, team_id, ReadLimits.of(settings)
    )
    request = {
        "filename": filename,
        "content_b64": base64.b64encode(upload.read_bytes()).decode(),
        "dampers": used,
        "setups": setups,
    }
    return NewJob(team_id=team_id, kind="setup_sheet", request=request, model_version=MODEL_VERSION, chunks=[(0, 1)])
