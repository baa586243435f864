from __future__ import annotations

from fastapi import APIRouter
from fastapi.responses import JSONResponse
from redis.exceptions import RedisError

from app.api.deps import SettingsDep, TeamDep
from app.api.errors import problem_response, problem_responses
from app.jobs import queue
from app.services.problems import problem
from app.storage.db import DatabaseError, ping

from ..schemas.results import Readiness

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
def ready(settings: SettingsDep, _team: TeamDep) -> JSONResponse:
    checks: dict[str, object] = {}
    try:
        ping(settings.database_url)
        checks["database"] = "ok"
    except DatabaseError as exc:
        checks["database"] = f"unavailable: {type(exc).__name__}"
    try:
        # Presence keys each worker refreshes (app.jobs.queue), not RQ's registration: a Redis restart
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
    return problem_response(
        problem(503, "not-ready", "Not ready", "missing: " + ", ".join(missing), "/v1/ready", checks=checks)
    )
