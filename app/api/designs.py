from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Path, Response, status
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import JSONResponse

from app.api.deps import SettingsDep, TeamDep, WriterDep
from app.api.errors import problem_responses
from app.physics import AdjusterSettings
from app.physics.paths import set_paths, split_overrides
from app.services.problems import Conflict, NotFound

from ..jobs.kinds import KINDS
from ..schemas.dampers import DamperOut
from ..schemas.design import DesignCreate
from ..schemas.jobs import JobOut
from ..schemas.results import DesignResultOut, created_response, queued_response
from ..storage import repo
from .dampers import _out as damper_out
from .formats import json_response
from .job_views import accepted
from .results import finished_job

router = APIRouter(prefix="/v1/designs", tags=["designs"])


@router.post(
    "",
    status_code=status.HTTP_202_ACCEPTED,
    operation_id="createDesign",
    responses={**queued_response(), **problem_responses(400, 401, 404, 413, 422, 503)},
    response_model=JobOut,
    summary="Queue a search for settings and/or valving that give a target peak-velocity curve",
)
async def create_design(body: DesignCreate, team: TeamDep, settings: SettingsDep, writer: WriterDep) -> Response:
    return await accepted(writer, await run_in_threadpool(KINDS["design"].prepare, settings, team, body))


@router.get(
    "/{job_id}",
    operation_id="getDesign",
    response_model=DesignResultOut,
    responses=problem_responses(401, 404, 409, 422),
    summary="Ranked candidates with the error at each target point and their curves",
)
def get_design(job_id: str, team: TeamDep, settings: SettingsDep) -> JSONResponse:
    with finished_job(settings, team, job_id, "design") as (session, job):
        top = job.request["top"]
        candidates = [c.payload for c in repo.best_design_candidates(session, job.id, top)]
        body = {
            "id": job.id,
            "model_version": job.model_version,
            "target": job.request["target"],
            "damper": {"id": job.damper_id, "version": job.damper_version, "preset": job.preset},
            "candidates": [{"rank": i + 1, **c} for i, c in enumerate(candidates)],
        }
    return json_response(body)


@router.post(
    "/{job_id}/candidates/{rank}/save",
    status_code=status.HTTP_201_CREATED,
    operation_id="saveDesign",
    responses={**created_response("damper version"), **problem_responses(401, 404, 409, 422)},
    summary="Save a candidate as a new version of the design's saved damper",
)
def save_candidate(
    job_id: str,
    rank: Annotated[int, Path(description="Rank of the candidate, from 1 [-].")],
    team: TeamDep,
    settings: SettingsDep,
    response: Response,
) -> DamperOut:
    with finished_job(settings, team, job_id, "design") as (session, job):
        candidates = repo.best_design_candidates(session, job.id, job.request["top"])
        if not 1 <= rank <= len(candidates):
            raise NotFound(f"design {job_id} has candidates 1 to {len(candidates)}, not {rank}")
        if job.damper_id is None or (damper := repo.get_damper(session, team, job.damper_id)) is None:
            raise Conflict("only a design of a saved damper can be saved as a new version of it")
        candidate = candidates[rank - 1].payload
        damper_overrides, settings_overrides, _ = split_overrides(candidate["overrides"])
        parameters = set_paths(job.request["damper"], damper_overrides)
        chosen = AdjusterSettings(**{**job.request["settings"], **settings_overrides})
        note = f"design {job_id} rank {rank}: settings " + ", ".join(f"{k}={v}" for k, v in chosen.model_dump().items())
        parameters["provenance"] = {**parameters.get("provenance", {}), f"design.{job_id}": note}
        version = repo.add_damper_version(session, damper, parameters, None)
        session.flush()
        response.headers["Location"] = f"/v1/dampers/{damper.id}"
        return damper_out(damper, version)
