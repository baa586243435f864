"""Setup sheets in the service: validate at upload (422 naming the row and column), pin the team's
dampers as they are now, and let a worker fill the sheet in."""

from __future__ import annotations

import base64

from app.physics import preset_data, preset_names
from app.sheets import read_setup_sheet

from .config import Settings
from .errors import PayloadTooLarge
from .storage import repo
from .storage.db import session_scope
from .storage.repo import NewJob
from .version import MODEL_VERSION


def team_resolver(session, team_id: str, used: dict[str, dict]):
    """resolve(name_or_id): a preset by name or a saved damper of the team by id (its latest
    version); every damper resolved is recorded in ``used`` so the job runs on exactly those."""
    presets = set(preset_names())

    def resolve(name: str) -> dict | None:
        if name in used:
            return used[name]["parameters"]
        if name in presets:
            used[name] = {"preset": name, "parameters": preset_data(name)}
            return used[name]["parameters"]
        damper = repo.get_damper(session, team_id, name)
        if damper is None:
            return None
        stored = repo.get_damper_version(session, damper.id, damper.latest_version)
        used[name] = {"id": damper.id, "version": stored.version, "parameters": stored.parameters}
        return stored.parameters

    return resolve


def prepare_setup_sheet(settings: Settings, team_id: str, filename: str, content: bytes) -> NewJob:
    if len(content) > settings.max_body_bytes:
        raise PayloadTooLarge(f"the sheet exceeds MAX_BODY_BYTES = {settings.max_body_bytes} bytes",
                              limit="MAX_BODY_BYTES")
    used: dict[str, dict] = {}
    with session_scope(settings.database_url, write=False) as session:
        sheet = read_setup_sheet(content, filename, team_resolver(session, team_id, used))
        request = {
            "filename": filename, "content_b64": base64.b64encode(content).decode(), "dampers": used,
            "setups": len(sheet.rows),
        }
        return NewJob(team_id=team_id, kind="setup_sheet", request=request, model_version=MODEL_VERSION,
                      chunks=[(0, 1)])
