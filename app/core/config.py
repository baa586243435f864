"""Service settings, from the environment, with safe defaults for one machine.

Every setting carries its unit in its name. The defaults run the whole stack on one machine:
a SQLite file under DATA_DIR (the checkout's var/) and a Redis on localhost.
"""

from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path

from pydantic import Field, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from app.core.read_limits import DEFAULT_LIMITS


def default_data_dir() -> Path:
    """Where the service keeps its files when DATA_DIR is not set, as an absolute path: the
    checkout's ``var/`` when the code runs from a source checkout (what ./scripts/serve uses),
    else ``$XDG_DATA_HOME/damper`` (``~/.local/share/damper``). A relative default made every
    command run outside the repository's root open an empty ./var/damper.db of its own."""
    checkout = Path(__file__).resolve().parents[2]  # app/core/config.py
    if (checkout / "pyproject.toml").is_file():
        return checkout / "var"
    return Path(os.environ.get("XDG_DATA_HOME") or Path.home() / ".local" / "share") / "damper"


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="", case_sensitive=False, extra="ignore")

    data_dir: Path = Field(
        default_factory=default_data_dir, description="Folder of the service's own files (the default SQLite database)."
    )
    database_url: str = Field(
        "", description="SQLAlchemy URL of the database; default: the SQLite file DATA_DIR/damper.db."
    )
    redis_url: str = Field("redis://127.0.0.1:6379/0", description="Redis that dispatches work.")
    queue_name: str = Field("damper", description="RQ queue the workers listen on.")
    redis_timeout_s: float = Field(2.0, gt=0, description="Redis connect and socket timeout [s].")

    job_timeout_s: int = Field(600, gt=0, description="Wall-time limit of one task on a worker [s].")
    task_heartbeat_interval_s: float = Field(2.0, gt=0, description="How often a running task reports [s].")
    task_heartbeat_timeout_s: float = Field(30.0, gt=0, description="Silence after which a task is lost [s].")
    task_max_attempts: int = Field(2, ge=1, description="Runs of a task before it ends failed [-].")
    reaper_interval_s: float = Field(5.0, gt=0, description="How often lost tasks are looked for [s].")
    worker_nice: int = Field(
        10,
        ge=0,
        le=19,
        description="Niceness a worker adds to itself [-]: on cores shared with the API, submits are answered first.",
    )
    worker_solver_threads: int = Field(
        1, ge=1, description="Threads of the compiled solver in each worker [-]; scale out with more workers."
    )

    max_steps_per_solve: int = Field(200_000, gt=0, description="Time steps one solve may have [-].")
    max_sweep_configurations: int = Field(100_000, gt=0, description="Configurations one sweep may have [-].")
    max_sweep_step_solves: int = Field(200_000_000, gt=0, description="Configurations x steps of a sweep [-].")
    sweep_chunk_configurations: int = Field(1_000, gt=0, description="Configurations per worker task [-].")
    max_vehicle_run_estimate_s: float = Field(
        300.0,
        gt=0,
        description="Estimated integration time one quarter-car run may take on a worker [s] (steps estimated "
        "from duration, wheel hop and input content, app.vehicle.check_run_size); keep it below JOB_TIMEOUT_S.",
    )
    max_job_dyno_samples: int = Field(
        4_000_000,
        gt=0,
        description="Samples of all the dyno files one correlation or calibration reads [-] (each is parsed "
        "again on the worker).",
    )
    max_body_bytes: int = Field(10_000_000, gt=0, description="Largest request body [bytes].")
    max_upload_bytes: int = Field(100_000_000, gt=0, description="Largest dyno file upload [bytes].")
    parse_workers: int = Field(
        2,
        ge=1,
        description="Reader processes that parse uploaded files, per API process [-] (app.core.bounded_pool).",
    )
    parse_queue_max: int = Field(
        4,
        ge=0,
        description="Uploads that may wait for a busy reader [-]; one more answers 503 with Retry-After.",
    )
    parse_timeout_s: float = Field(
        30.0,
        gt=0,
        description="Wall time one upload's reading may take [s]; beyond, its reader is killed (422).",
    )
    parse_memory_bytes: int = Field(
        2_000_000_000,
        ge=1_000_000_000,
        description="Address space of one reader process [bytes] (RLIMIT_AS; ~0.55 GB are its imports); beyond: 413.",
    )
    max_file_columns: int = Field(
        DEFAULT_LIMITS.max_file_columns,
        ge=8,
        description="Cells one row of an uploaded file may have [-] (422).",
    )
    max_dyno_rows: int = Field(
        DEFAULT_LIMITS.max_dyno_rows,
        ge=1000,
        description="Lines or rows of one dyno file [-] (422).",
    )
    max_sheet_rows: int = Field(
        DEFAULT_LIMITS.max_sheet_rows,
        ge=100,
        description="Rows of one setup sheet's grid [-] (422).",
    )
    max_xlsx_uncompressed_bytes: int = Field(
        DEFAULT_LIMITS.max_xlsx_uncompressed_bytes,
        gt=0,
        description="Declared decompressed size of an uploaded XLSX, per member and in all [bytes] (413).",
    )
    long_poll_max_s: float = Field(60.0, gt=0, description="Longest ?wait= of GET /v1/jobs/{id} [s].")
    api_key_cache_s: float = Field(
        10.0, ge=0, description="How long the API trusts a key it has checked [s]; a revoked key stops within it."
    )
    submit_batch_max: int = Field(256, ge=1, description="Most submits the API writes in one transaction [-].")
    dispatch_bundle_max: int = Field(
        8,
        ge=1,
        description="Most simulation tasks one queue job carries when many arrive at once [-] (app.jobs.queue).",
    )
    access_log: bool = Field(True, description="Log one line per request, with its duration (app.api.access_log).")
    submit_fast_path: bool = Field(
        True, description="Answer plain POST /v1/simulations beside FastAPI's layers (app.api.fast_submit)."
    )

    @model_validator(mode="after")
    def _default_database(self) -> Settings:
        if not self.database_url:
            self.database_url = f"sqlite:///{(self.data_dir / 'damper.db').resolve()}"
        return self


@lru_cache
def get_settings() -> Settings:
    return Settings()
