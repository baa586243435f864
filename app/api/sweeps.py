from __future__ import annotations

import threading

from typing import Annotated

from fastapi import APIRouter, Path, Request, status
from fastapi.concurrency import run_in_threadpool

from app.physics import SineMotion, SolverOptions, simulate
from app.physics.parameters import AdjusterSettings, Effects
from app.physics.paths import apply_overrides

from ..deps import SettingsDep, TeamDep, WriterDep
from ..errors import NotFound
from ..errors import problem_responses
from ..schemas.jobs import JobOut, SweepCreate
from ..schemas.results import SweepResultOut, SweepRunResultOut, csv_too
from ..storage import repo
from ..submissions import prepare_sweep
from .formats import FormatQuery, arrays_csv, json_response, rows_csv, wants_csv
from .jobs import accepted
from .results import finished_job

router = APIRouter(prefix="/v1/sweeps", tags=["sweeps"])
_solve_lock = threading.Lock()


@router.post("", status_code=status.HTTP_202_ACCEPTED, operation_id="createSweep", responses=problem_responses(400, 401, 404, 413, 422, 503), response_model=JobOut,
             summary="Queue a sweep (grid or one-at-a-time over dotted paths), fanned out over the workers")
async def create_sweep(body: SweepCreate, team: TeamDep, settings: SettingsDep,
                       writer: WriterDep):
    return await accepted(writer, await run_in_threadpool(prepare_sweep, settings, team, body))


@router.get("/{job_id}/result", operation_id="getSweepResult", response_model=SweepResultOut,
            responses={**csv_too(), **problem_responses(401, 404, 409, 422)},
            summary="One summary row per configuration (JSON or CSV)")
def get_sweep_result(job_id: str, team: TeamDep, settings: SettingsDep, request: Request, format: FormatQuery = None):
    with finished_job(settings, team, job_id, "sweep") as (session, job):
        paths = list(job.request["vary"])
        rows = [
            {"index": run.index, **{p: run.overrides.get(p) for p in paths}, **run.summary}
            for run in repo.sweep_runs(session, job.id)
        ]
    if wants_csv(request, format):
        return rows_csv(rows)
    return json_response({"job_id": job_id, "paths": paths, "mode": job.request["mode"], "rows": rows})


@router.get("/{job_id}/runs/{index}/result", operation_id="getSweepRunResult", response_model=SweepRunResultOut,
            responses={**csv_too(), **problem_responses(401, 404, 409, 422)},
            summary="Per-step arrays of one configuration of a finished sweep (JSON or CSV)")
def get_sweep_run_result(job_id: str,
                         index: Annotated[int, Path(description="Index of the configuration in the sweep [-], from 0.")],
                         team: TeamDep, settings: SettingsDep, request: Request,
                         format: FormatQuery = None):
    with finished_job(settings, team, job_id, "sweep") as (session, job):
        run = repo.sweep_run(session, job.id, index)
        if run is None:
            raise NotFound(f"sweep {job_id} has no configuration {index}")
        inputs, overrides = job.request, run.overrides
    # The arrays of one configuration are solved again from its stored inputs: the solve is
    # deterministic, so this equals what the worker computed, at a fraction of the storage.
    damper, adjusters, effects = apply_overrides(
        inputs["damper"], AdjusterSettings(**inputs["settings"]), Effects(**inputs["effects"]), overrides
    )
    with _solve_lock:  # the compiled solver's default thread pool must not be entered twice at once
        result = simulate(damper, adjusters, SineMotion(**inputs["motion"]), effects,
                          SolverOptions(**inputs["solver"]))
    if wants_csv(request, format):
        return arrays_csv(result.arrays, result.summary)
    return json_response({"job_id": job_id, "index": index, "overrides": overrides, "summary": result.summary,
                          "arrays": result.arrays})
