"""FastAPI dependencies: settings, the calling team (from its API key) and the job writer.

They are coroutines on purpose: FastAPI runs a plain function dependency on the thread pool, and
a thread hop per dependency per request was most of a submit's cost under load."""

from __future__ import annotations

import time
from typing import Annotated

from fastapi import Depends, Query, Request
from fastapi.concurrency import run_in_threadpool
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from .config import Settings
from .errors import Unauthorized
from .job_writer import JobWriter
from .storage import repo
from .storage.db import session_scope

_bearer = HTTPBearer(auto_error=False, description="API key of a team: `Authorization: Bearer KEY`.")
KEY_CACHE_SIZE = 4096
"""Keys a process remembers; past it the memory starts again (a team has a handful of keys)."""


async def get_app_settings(request: Request) -> Settings:
    return request.app.state.settings


async def get_job_writer(request: Request) -> JobWriter:
    return request.app.state.job_writer


SettingsDep = Annotated[Settings, Depends(get_app_settings)]
WriterDep = Annotated[JobWriter, Depends(get_job_writer)]


class KeyCache:
    """Team ids of keys checked in the last API_KEY_CACHE_S seconds, by key hash. Only keys that
    were found are kept, so a new key works at once; a revoked one stops within the TTL."""

    def __init__(self) -> None:
        self._teams: dict[str, tuple[str, float]] = {}

    def get(self, key_hash: str, ttl_s: float) -> str | None:
        hit = self._teams.get(key_hash)
        if hit is None or time.monotonic() - hit[1] > ttl_s:
            return None
        return hit[0]

    def put(self, key_hash: str, team_id: str) -> None:
        if len(self._teams) >= KEY_CACHE_SIZE:
            self._teams.clear()
        self._teams[key_hash] = (team_id, time.monotonic())


def _team_of_key(settings: Settings, key: str) -> str | None:
    with session_scope(settings.database_url, write=False) as session:
        team = repo.team_for_key(session, key)
        return None if team is None else team.id


async def current_team(
    request: Request,
    settings: SettingsDep,
    credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)],
) -> str:
    """The id of the team that owns the presented key."""
    if credentials is None or credentials.scheme.lower() != "bearer" or not credentials.credentials:
        raise Unauthorized("send the team's API key as 'Authorization: Bearer KEY'")
    cache: KeyCache = request.app.state.key_cache
    key_hash = repo.hash_key(credentials.credentials)
    team_id = cache.get(key_hash, settings.api_key_cache_s)
    if team_id is None:
        team_id = await run_in_threadpool(_team_of_key, settings, credentials.credentials)
        if team_id is None:
            raise Unauthorized("unknown or revoked API key")
        cache.put(key_hash, team_id)
    return team_id


TeamDep = Annotated[str, Depends(current_team)]
Limit = Annotated[int, Query(ge=1, le=500, description="Page size [-].")]
Offset = Annotated[int, Query(ge=0, le=10_000_000, description="Items to skip [-].")]
