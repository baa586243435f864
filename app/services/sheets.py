"""Setup sheets in the service: validate at upload (422 naming the row and column), pin the team's
dampers as they are now, and let a worker fill the sheet in."""

from __future__ import annotations

import base64
from typing import Any

from app.core.bounded_pool import BoundedPool
from app.core.config import Settings
from app.core.read_limits import ReadLimits
from app.core.version import MODEL_VERSION
from app.physics import preset_data, preset_names
from app.services.problems import PayloadTooLarge
from app.services.uploads import StagedUpload, run_reader, setup_sheet_dampers
from app.sheets.model import Resolver
from app.storage import repo
from app.storage.db import Session
from app.storage.repo import NewJob


def team_resolver(session: Session, team_id: str, used: dict[str, dict[str, Any]]) -> Resolver:
    """resolve(name_or_id): a preset by name or a saved damper of the team by id (its latest
    version); every damper resolved is recorded in ``used`` so the job runs on exactly those."""
    presets = set(preset_names())

    def resolve(name: str) -> dict[str, Any] | None:
        parameters: dict[str, Any]
        if name in used:
            parameters = used[name]["parameters"]
            return parameters
        if name in presets:
            parameters = preset_data(name)
            used[name] = {"preset": name, "parameters": parameters}
            return parameters
        damper = repo.get_damper(session, team_id, name)
        if damper is None:
            return None
        stored = repo.get_damper_version(session, damper.id, damper.latest_version)
        assert stored is not None  # a damper's latest version is stored with it
        used[name] = {"id": damper.id, "version": stored.version, "parameters": stored.parameters}
        return stored.parameters

    return resolve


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
