from __future__ import annotations

from fastapi import APIRouter
from fastapi.responses import JSONResponse
from redis.exceptions import RedisError
from sqlalchemy import text
from sqlalchemy.exc import SQLAlchemyError

from .. import queue
from ..deps import SettingsDep, TeamDep
from ..errors import problem, problem_response, problem_responses
from ..schemas.results import Readiness
from ..storage.db import session_scope

router = APIRouter(prefix="/v1", tags=["health"])


@router.get("/health", operation_id="getHealth", summary="Liveness (no authentication)")
def health() -> dict[str, str]:
    return {"status": "ok"}


@router.get(
    "/ready",
    operation_id="getReadiness",
    summary="Readiness: database, Redis and at least one live worker",
    response_model=Readiness,
    responses=problem_responses(401, 503),
)
def ready(settings: SettingsDep, _team: TeamDep):
    checks: dict[str, object] = {}
    try:
        with session_scope(settings.database_url, write=False) as session:
            session.execute(text("SELECT 1"))
        checks["database"] = "ok"
    except SQLAlchemyError as exc:
        checks["database"] = f"unavailable: {type(exc).__name__}"
    try:
        # Presence keys each worker refreshes (app.queue), not RQ's registration: a Redis restart
        # erases them for one refresh at most, where RQ's stayed gone for good.
        checks["workers"] = queue.live_workers(settings)
        checks["redis"] = "ok"
    except RedisError as exc:
        checks["redis"], checks["workers"] = f"unavailable: {type(exc).__name__}", 0
    if checks["database"] == "ok" and checks["redis"] == "ok" and checks["workers"]:
        return JSONResponse({"status": "ready", **checks})
    missing = [name for name in ("database", "redis") if checks[name] != "ok"] + (
        [] if checks["workers"] else ["a live worker"]
    )
    return problem_response(problem(503, "not-ready", "Not ready", "missing: " + ", ".join(missing), "/v1/ready",
                                    checks=checks))
