"""Test series in the service: made synchronously from the stored summaries of uploaded dyno files
(no file is parsed again), and the job that correlates a series' PVP with the model."""

from __future__ import annotations

from typing import Any

from app.core.config import Settings
from app.core.version import MODEL_VERSION
from app.dyno.pvp_points import MODEL_CYCLES, MODEL_STEPS_PER_CYCLE, MeasuredPoints
from app.dyno.series import MAX_RUNS, Run, SeriesError, points_from_dict, series_pvp
from app.physics.packing import pack
from app.physics.solver import check_reach
from app.schemas.series import SeriesCorrelationCreate, SeriesCreate
from app.services.problems import LimitExceeded, NotFound
from app.services.submissions import configuration, resolve_damper
from app.storage import repo
from app.storage.db import Session, session_scope
from app.storage.models import TestSeries
from app.storage.repo import NewJob


def _runs_of(session: Session, team_id: str, body: SeriesCreate) -> tuple[list[Run], list[dict[str, Any]], list[int]]:
    """Each requested run, a file without ``segment`` becoming one run per segment; what the series
    pins of each (file id, name, hash, segment); and the index of the request's run each came from.
    Errors name ``runs[i]`` of the request."""
    runs: list[Run] = []
    pinned: list[dict[str, Any]] = []
    origin: list[int] = []
    for i, ref in enumerate(body.runs):
        where = f"runs[{i}]"
        row = repo.get_dyno_file(session, team_id, ref.dyno_file_id)
        if row is None:
            raise NotFound(f"{where}: no dyno file {ref.dyno_file_id}", field=f"{where}.dyno_file_id")
        characterisation = row.summary.get("characterisation")
        if row.summary.get("kind") != "time_series" or not isinstance(characterisation, dict):
            raise SeriesError(
                f"{row.filename} is a peak-velocity table, not a log of runs; a series is made of time series", where
            )
        count = len(characterisation.get("segments") or [])
        # a log without segments still makes one run, so that series_pvp says what kind of log it is
        segments = range(max(count, 1)) if ref.segment is None else [ref.segment]
        for k in segments:
            runs.append(Run(f"{row.filename}#segment {k}", characterisation, k, row.id))
            pinned.append(
                {"dyno_file_id": row.id, "filename": row.filename, "content_sha256": row.content_sha256, "segment": k}
            )
            origin.append(i)
            if len(runs) > MAX_RUNS:
                raise SeriesError(f"the runs come to more than {MAX_RUNS} segments in all", "runs")
    return runs, pinned, origin


def _renamed(exc: SeriesError, origin: list[int]) -> SeriesError:
    """An error of expanded run j, named by the request's run it came from."""
    if not exc.field.startswith("runs["):
        return exc
    close = exc.field.index("]")
    return SeriesError(exc.message, f"runs[{origin[int(exc.field[5:close])]}]{exc.field[close + 1 :]}")


def create_series(settings: Settings, team_id: str, body: SeriesCreate) -> TestSeries:
    """Make and store a series; SeriesError naming the request's ``runs[i]`` when it cannot be built."""
    with session_scope(settings.database_url, write=False) as session:
        runs, pinned, origin = _runs_of(session, team_id, body)
    try:
        pvp = series_pvp(runs, body.name)
    except SeriesError as exc:
        raise _renamed(exc, origin) from None
    with session_scope(settings.database_url) as session:
        return repo.create_test_series(session, team_id, body.name, pinned, pvp.to_dict())


def get_series(settings: Settings, team_id: str, series_id: str) -> tuple[TestSeries, list[str]]:
    with session_scope(settings.database_url, write=False) as session:
        row = repo.get_test_series(session, team_id, series_id)
        if row is None:
            raise NotFound(f"no test series {series_id}")
        return row, repo.series_correlation_ids(session, team_id, series_id)


def _check_steps(settings: Settings, points: MeasuredPoints) -> None:
    """The model solves one sine test per distinct (speed, amplitude) of the points, all in one
    batch: refuse a batch beyond MAX_STEPS_PER_SOLVE before it is queued."""
    tests: set[tuple[float, float]] = set()
    for speeds, amplitudes in (
        (points.compression_velocity_m_s, points.compression_amplitude_m),
        (points.rebound_velocity_m_s, points.rebound_amplitude_m),
    ):
        assert amplitudes is not None  # a series' points carry their runs' amplitudes
        tests |= set(zip(speeds.tolist(), amplitudes.tolist(), strict=True))
    steps = len(tests) * MODEL_CYCLES * MODEL_STEPS_PER_CYCLE
    if steps > settings.max_steps_per_solve:
        raise LimitExceeded(
            f"the series' {len(tests)} model tests take {steps} time steps; the limit MAX_STEPS_PER_SOLVE is "
            f"{settings.max_steps_per_solve}",
            limit="MAX_STEPS_PER_SOLVE",
            value=steps,
        )


def prepare_series_correlation(
    settings: Settings, team_id: str, series_id: str, body: SeriesCorrelationCreate
) -> NewJob:
    """The job of a series' correlation; its inputs carry the series' points, so the series may be
    deleted while the job waits."""
    with session_scope(settings.database_url, write=False) as session:
        row = repo.get_test_series(session, team_id, series_id)
        if row is None:
            raise NotFound(f"no test series {series_id}")
        data, provenance = resolve_damper(session, team_id, body.damper)
        damper, adjusters, effects = configuration(body.damper, data, body.settings, body.effects, {})
        pack(damper, adjusters, effects)
        points = points_from_dict(row.pvp, row.name)
        check_reach(damper, max(float(run["amplitude_m"]) for run in row.pvp["runs"]))
        _check_steps(settings, points)
        request = {
            "test_series_id": row.id,
            "name": row.name,
            "runs": row.runs,
            "pvp": row.pvp,
            "damper": damper.model_dump(mode="json"),
            "settings": adjusters.model_dump(mode="json"),
            "effects": effects.model_dump(mode="json"),
            "solver": body.solver.model_dump(mode="json"),
        }
        return NewJob(
            team_id=team_id,
            kind="series_correlation",
            request=request,
            model_version=MODEL_VERSION,
            chunks=[(0, 1)],
            **provenance,
        )
