"""The ASGI app: ``app.main:app``. ``create_app`` builds one with given settings (tests do)."""

from __future__ import annotations

import gc
import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from fastapi import FastAPI

from app.api import access_log, errors
from app.api.body_limit import BodySizeLimit
from app.api.deps import KeyCache
from app.api.fast_submit import SubmitFastPath
from app.core.config import Settings, get_settings
from app.core.version import MODEL_VERSION
from app.jobs.events import JobEvents
from app.jobs.reaper import Reaper
from app.jobs.writer import JobWriter
from app.services.uploads import make_pool

from .api import (
    calibrations,
    correlations,
    dampers,
    designs,
    dyno_files,
    exports,
    health,
    jobs,
    presets,
    setup_sheets,
    simulations,
    sweeps,
    test_series,
    vehicle,
)
from .storage.db import start_checkpointer

API_VERSION = "1.0.0"


def create_app(settings: Settings | None = None, *, run_reaper: bool = True) -> FastAPI:
    settings = settings or get_settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        reaper = Reaper(settings) if run_reaper else None
        if reaper:
            reaper.start()
        checkpointer = start_checkpointer(settings.database_url)
        app.state.job_events.start()
        access_log.install()
        app.state.access_log.start()
        app.state.parse_pool.start()
        # Everything built so far (routes, models, the physics) lives as long as the process; frozen,
        # the collector stops re-scanning it, which cut the slowest submits under load by half.
        gc.freeze()
        yield
        await app.state.job_events.stop()
        app.state.job_writer.stop()
        app.state.access_log.stop()
        app.state.parse_pool.stop()
        if checkpointer:
            checkpointer.stop()
        if reaper:
            reaper.stop()

    app = FastAPI(
        title="Damper modeling service",
        version=API_VERSION,
        summary=f"Physical damper models (model {MODEL_VERSION}) shared by a race team over HTTP.",
        description=(
            "Solve dampers over dyno motions, sweep parameters and keep every result with the inputs "
            "that made it. Every endpoint but /v1/health needs `Authorization: Bearer KEY`. SI units "
            "everywhere; each field names its unit. Errors are RFC 9457 problem details."
        ),
        lifespan=lifespan,
        responses=errors.PROBLEM_RESPONSES,
    )
    app.state.settings = settings
    app.state.job_writer = JobWriter(settings)
    app.state.key_cache = KeyCache()
    app.state.job_events = JobEvents(settings)
    app.state.access_log = access_log.AccessLogWriter()
    app.state.parse_pool = make_pool(settings)  # uploads are parsed in these processes (app.services.uploads)
    app.state.fast_submits = 0  # how many submits app.api.fast_submit answered
    errors.install(app)
    for module in (
        health,
        presets,
        dampers,
        simulations,
        sweeps,
        jobs,
        dyno_files,
        correlations,
        test_series,
        calibrations,
        designs,
        setup_sheets,
        vehicle,
        exports,
    ):
        app.include_router(module.router)
    app.add_middleware(
        BodySizeLimit,
        max_body_bytes=settings.max_body_bytes,
        upload_paths=("/v1/dyno-files",),
        max_upload_bytes=settings.max_upload_bytes,
    )
    if settings.submit_fast_path:
        app.add_middleware(SubmitFastPath, state=app.state)
    if settings.access_log:
        app.add_middleware(access_log.AccessLog, sink=app.state.access_log)  # added last: outermost
    return app


logging.basicConfig(level=logging.INFO)
app = create_app()
