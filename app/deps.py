"""FastAPI dependencies: settings and the calling team (from its API key)."""

from __future__ import annotations

from typing import Annotated

from fastapi import Depends, Query, Request
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from .config import Settings
from .errors import Unauthorized
from .storage import repo
from .storage.db import session_scope

_bearer = HTTPBearer(auto_error=False, description="API key of a team: `Authorization: Bearer KEY`.")


def get_app_settings(request: Request) -> Settings:
    return request.app.state.settings


SettingsDep = Annotated[Settings, Depends(get_app_settings)]


def current_team(
    settings: SettingsDep, credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)]
) -> str:
    """The id of the team that owns the presented key."""
    if credentials is None or credentials.scheme.lower() != "bearer" or not credentials.credentials:
        raise Unauthorized("send the team's API key as 'Authorization: Bearer KEY'")
    with session_scope(settings.database_url, write=False) as session:
        team = repo.team_for_key(session, credentials.credentials)
        if team is None:
            raise Unauthorized("unknown or revoked API key")
        return team.id


TeamDep = Annotated[str, Depends(current_team)]
Limit = Annotated[int, Query(ge=1, le=500, description="Page size [-].")]
Offset = Annotated[int, Query(ge=0, le=10_000_000, description="Items to skip [-].")]
