from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, Field, model_validator

from app.physics import AdjusterSettings, DamperParameters, Effects, SolverOptions
from app.physics.motion import Motion, SineMotion

from .common import Strict

JobStatus = Literal["queued", "running", "succeeded", "failed", "canceled"]


class DamperRef(Strict):
    """Which damper: exactly one of a preset name, a saved damper (id, optional version; the
    latest when omitted) or inline parameters."""

    preset: str | None = None
    id: str | None = None
    version: int | None = Field(None, ge=1, description="Saved damper version [-]; latest when omitted.")
    parameters: DamperParameters | None = None

    @model_validator(mode="after")
    def _exactly_one(self) -> DamperRef:
        given = [name for name in ("preset", "id", "parameters") if getattr(self, name) is not None]
        if len(given) != 1:
            raise ValueError("give exactly one of preset, id or parameters")
        if self.version is not None and self.id is None:
            raise ValueError("version goes with id")
        return self


class SimulationCreate(Strict):
    damper: DamperRef
    settings: AdjusterSettings = Field(default_factory=AdjusterSettings)
    motion: Motion
    effects: Effects = Field(default_factory=Effects)
    overrides: dict[str, Any] = Field(
        default_factory=dict, description="Parameter overrides by dotted path (settings.* and effects.* too)."
    )
    solver: SolverOptions = Field(default_factory=SolverOptions)


class SweepCreate(Strict):
    damper: DamperRef
    settings: AdjusterSettings = Field(default_factory=AdjusterSettings)
    motion: SineMotion
    effects: Effects = Field(default_factory=Effects)
    vary: dict[str, Annotated[list[Any], Field(min_length=1)]] = Field(
        min_length=1, description="Dotted path -> values to sweep (at least one each)."
    )
    mode: Literal["grid", "one-at-a-time"] = "grid"
    solver: SolverOptions = Field(default_factory=SolverOptions)


class DamperUsed(BaseModel):
    id: str | None = None
    version: int | None = Field(None, description="Damper version the result used [-].")
    preset: str | None = None


class JobOut(BaseModel):
    id: str
    kind: Literal["simulation", "sweep", "correlation", "calibration", "design", "setup_sheet", "vehicle"]
    status: JobStatus
    progress: float = Field(description="Fraction done [-], 0 to 1.")
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None
    error: dict[str, Any] | None = Field(None, description="Problem details (RFC 9457) of a failed job.")
    damper: DamperUsed
    model_version: str
    tasks: int = Field(description="Worker tasks the job was split into [-].")
    attempts: int = Field(description="Most runs any one task needed [-]; above 1 after a lost worker.")
    links: dict[str, str]
