"""The tasks a reader process runs (:func:`app.services.uploads.run_reader`), each returning a small
picklable result:

    dyno_summary(path, filename, hints, limits) -> the stored summary of a dyno file
    setup_sheet_dampers(path, filename, database_url, team_id, limits) -> (dampers used, setups)

This module imports only what reading needs, at the top what every reader preloads and in the
function what only one task needs: a reader process is bounded in memory (PARSE_MEMORY_BYTES) and
the 1,000,000-sample parse must stay under 500 MB with the interpreter (bench/dyno.py), so the
service's problem table, the web framework and the compiled solver stay out of it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from app.core.read_limits import ReadLimits

if TYPE_CHECKING:
    from app.sheets.model import Resolver
    from app.storage.db import Session

READER_MODULES = ("app.services.reader_tasks", "app.dyno.pipeline", "app.sheets.read", "openpyxl")
"""What the reader processes' fork server imports once, so that no task pays for the imports: the
readers and nothing else (not :mod:`app.services.uploads`, whose problem table imports every domain
package and, through them, the compiled solver: about 140 MB more in every reader)."""


def dyno_summary(path: str, filename: str, hints: dict[str, Any], limits: ReadLimits) -> dict[str, Any]:
    """Parse and characterise a dyno file; what ``upload_dyno_file`` stores beside its bytes."""
    from app.dyno.pipeline import read
    from app.physics.tables import json_ready

    with open(path, "rb") as f:
        content = f.read()
    log, characterisation = read(content, filename, hints, limits)
    del content  # the parsed arrays replace the bytes: the characterisation's peak is after this
    return {
        "kind": log.kind,
        "samples": log.samples,
        "detected": json_ready(log.detected),
        "metadata": log.metadata,
        "characterisation": characterisation.to_dict() if characterisation else None,
    }


def team_resolver(session: Session, team_id: str, used: dict[str, dict[str, Any]]) -> Resolver:
    """resolve(name_or_id): a preset by name or a saved damper of the team by id (its latest
    version); every damper resolved is recorded in ``used`` so the job runs on exactly those."""
    from app.physics.presets import preset_data, preset_names
    from app.storage import repo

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


def setup_sheet_dampers(
    path: str, filename: str, database_url: str, team_id: str, limits: ReadLimits
) -> tuple[dict[str, dict[str, Any]], int]:
    """Read and validate a setup sheet against the team's dampers as they are now (read through
    this process's own session); (every damper the sheet names, as pinned for the job; setups)."""
    from app.sheets.read import read_setup_sheet
    from app.storage.db import session_scope

    with open(path, "rb") as f:
        content = f.read()
    used: dict[str, dict[str, Any]] = {}
    with session_scope(database_url, write=False) as session:
        sheet = read_setup_sheet(content, filename, team_resolver(session, team_id, used), limits=limits)
    return used, len(sheet.rows)
