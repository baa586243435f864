"""FastAPI dependencies: settings, the calling team (from its API key) and the job writer.

They are coroutines on purpose: FastAPI runs a plain function dependency on the thread pool, and
a thread hop per dependency per request was most of a submit's cost under load."""

from __future__ import annotations

import asyncio
import time
from collections.abc import Awaitable, Callable
from typing import Annotated

from fastapi import Depends, Query, Request
from fastapi.concurrency import run_in_threadpool
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from app.core.config import Settings
from app.jobs.writer import JobWriter
from app.services.problems import Unauthorized
from app.storage import repo
from app.storage.db import session_scope

_bearer = HTTPBearer(auto_error=False, description="API key of a team: `Authorization: Bearer KEY`.")
KEY_CACHE_SIZE = 4096
"""Keys a process remembers; past it the memory starts again (a team has a handful of keys)."""
Lookup = Callable[[], Awaitable["str | None"]]


async def get_app_settings(request: Request) -> Settings:
    settings: Settings = request.app.state.settings  # set by create_app
    return settings


async def get_job_writer(request: Request) -> JobWriter:
    writer: JobWriter = request.app.state.job_writer  # set by create_app
    return writer


SettingsDep = Annotated[Settings, Depends(get_app_settings)]
WriterDep = Annotated[JobWriter, Depends(get_job_writer)]


class KeyCache:
    """Team ids of keys checked in the last API_KEY_CACHE_S seconds, by key hash. Only keys that
    were found are kept, so a new key works at once; a revoked one stops within the TTL.

    When an entry expired under load, every request in flight with that key missed at the same
    moment and looked the key up (at a steady 600 submits a second over 50 connections a run of
    requests waited ~100 ms together every API_KEY_CACHE_S; gone with a TTL of 1000 s). So an
    entry past half its TTL is checked again in the background while it is still served, and
    concurrent lookups of one key share one (`team_of`, `refresh_if_due`). A revoked key still
    stops within the TTL: the refresh that finds it gone drops it.
    """

    def __init__(self) -> None:
        self._teams: dict[str, tuple[str, float]] = {}
        self._pending: dict[str, asyncio.Future[str | None]] = {}

    def get(self, key_hash: str, ttl_s: float) -> str | None:
        hit = self._teams.get(key_hash)
        if hit is None or time.monotonic() - hit[1] > ttl_s:
            return None
        return hit[0]

    def put(self, key_hash: str, team_id: str) -> None:
        if len(self._teams) >= KEY_CACHE_SIZE:
            self._teams.clear()
        self._teams[key_hash] = (team_id, time.monotonic())

    def refresh_if_due(self, key_hash: str, ttl_s: float, lookup: Lookup) -> None:
        """Start a background lookup of a cached key past half its TTL (one at a time)."""
        hit = self._teams.get(key_hash)
        if hit is not None and time.monotonic() - hit[1] > ttl_s / 2 and key_hash not in self._pending:
            self._start(key_hash, lookup)

    async def team_of(self, key_hash: str, ttl_s: float, lookup: Lookup) -> str | None:
        """The cached team, else the result of ``lookup()``, run once for all who ask meanwhile."""
        team_id = self.get(key_hash, ttl_s)
        if team_id is not None:
            self.refresh_if_due(key_hash, ttl_s, lookup)
            return team_id
        pending = self._pending.get(key_hash) or self._start(key_hash, lookup)
        return await asyncio.shield(pending)  # one waiter's cancellation does not cancel the others'

    def _start(self, key_hash: str, lookup: Lookup) -> asyncio.Future[str | None]:
        pending = self._pending[key_hash] = asyncio.ensure_future(self._looked_up(key_hash, lookup))
        return pending

    async def _looked_up(self, key_hash: str, lookup: Lookup) -> str | None:
        try:
            team_id = await lookup()
            if team_id is None:
                self._teams.pop(key_hash, None)  # revoked: it stops now
            else:
                self.put(key_hash, team_id)
            return team_id
        finally:
            self._pending.pop(key_hash, None)


def key_lookup(settings: Settings, key: str) -> Lookup:
    return lambda: run_in_threadpool(_team_of_key, settings, key)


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
    key = credentials.credentials
    team_id = await cache.team_of(repo.hash_key(key), settings.api_key_cache_s, key_lookup(settings, key))
    if team_id is None:
        raise Unauthorized("unknown or revoked API key")
    return team_id


TeamDep = Annotated[str, Depends(current_team)]
Limit = Annotated[int, Query(ge=1, le=500, description="Page size [-].")]
IdFilter = Annotated[str | None, Query(max_length=64, description="An id to filter by.")]
"""A list's filter by a stored id (ids are 32 hex characters; longer is no id, and no work)."""
Offset = Annotated[int, Query(ge=0, le=10_000_000, description="Items to skip [-].")]
