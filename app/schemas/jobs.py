from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, ClassVar, Literal

from pydantic import BaseModel, Discriminator, Field, Tag, ValidationError, WrapValidator
from pydantic_core import InitErrorDetails, PydanticCustomError

from app.physics import AdjusterSettings, DamperParameters, Effects, SolverOptions
from app.physics.motion import Motion, SineMotion

from .common import Page, Strict

JobStatus = Literal["queued", "running", "succeeded", "failed", "canceled"]


class PresetRef(Strict):
    """A named preset (``GET /v1/presets``)."""

    preset: str = Field(description="Preset name, e.g. cane-creek-double-barrel.")

    # The other choices' names, so that code holding any DamperRef can ask which one it is.
    id: ClassVar[None] = None
    version: ClassVar[None] = None
    parameters: ClassVar[None] = None


class SavedDamperRef(Strict):
    """A damper the team saved, at a version (the latest when omitted)."""

    id: str = Field(description="Id of the saved damper.")
    version: int | None = Field(None, ge=1, description="Saved damper version [-]; latest when omitted.")

    preset: ClassVar[None] = None
    parameters: ClassVar[None] = None


class InlineDamperRef(Strict):
    """A damper's full parameters, given with the request."""

    parameters: DamperParameters

    preset: ClassVar[None] = None
    id: ClassVar[None] = None
    version: ClassVar[None] = None


_DAMPER_CHOICES = ("preset", "id", "parameters")
_DAMPER_CLASSES: dict[type[BaseModel], str] = {PresetRef: "preset", SavedDamperRef: "id", InlineDamperRef: "parameters"}


def _damper_choice(value: Any) -> str | None:
    """The choice a damper reference makes: the one of preset, id and parameters it names."""
    if isinstance(value, dict):
        given = [name for name in _DAMPER_CHOICES if name in value]
        return given[0] if len(given) == 1 else None
    return _DAMPER_CLASSES.get(type(value))


def _without_choice_in_paths(value: Any, handler: Any) -> Any:
    """Errors inside a choice keep the field paths of the wire format (``damper.parameters.x``):
    pydantic puts the union member's tag in the path (``damper.parameters.parameters.x``)."""
    try:
        return handler(value)
    except ValidationError as exc:
        raise ValidationError.from_exception_data(
            "DamperRef",
            [
                InitErrorDetails(
                    type=PydanticCustomError(e["type"], e["msg"]),
                    loc=e["loc"][1:] if e["loc"] and e["loc"][0] in _DAMPER_CHOICES else e["loc"],
                    input=e["input"],
                )
                for e in exc.errors()
            ],
        ) from None


DamperRef = Annotated[
    Annotated[PresetRef, Tag("preset")]
    | Annotated[SavedDamperRef, Tag("id")]
    | Annotated[InlineDamperRef, Tag("parameters")],
    Discriminator(
        _damper_choice,
        custom_error_type="damper_choice",
        custom_error_message="give exactly one of preset, id (with an optional version) or parameters",
    ),
    WrapValidator(_without_choice_in_paths),
]
"""Which damper: exactly one of a preset name, a saved damper (id, optional version) or inline
parameters; in the OpenAPI document a ``oneOf`` of the three, each refusing the others' fields."""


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


JobKindName = Literal[
    "simulation", "sweep", "correlation", "series_correlation", "calibration", "design", "setup_sheet", "vehicle"
]


class JobOut(BaseModel):
    id: str
    kind: JobKindName
    status: JobStatus
    progress: float = Field(
        description="Fraction done [-], 0 to 1: finished tasks and what the running ones "
        "reported at their last heartbeat."
    )
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None
    elapsed_s: float | None = Field(
        None,
        description="Time since the job started running, or that it ran for "
        "when it has ended [s]; null before it started.",
    )
    eta_s: float | None = Field(
        None,
        description="Estimated time left [s], from the elapsed time and the progress "
        "so far; 0 once succeeded; null when unknown (not running, or no "
        "progress reported yet).",
    )
    error: dict[str, Any] | None = Field(None, description="Problem details (RFC 9457) of a failed job.")
    damper: DamperUsed
    model_version: str
    tasks: int = Field(description="Worker tasks the job was split into [-].")
    attempts: int = Field(description="Most runs any one task needed [-]; above 1 after a lost worker.")
    links: dict[str, str]


class JobSummary(BaseModel):
    """A job in a list: what it is, how it stands and where its result is (``GET /v1/jobs/{id}``
    adds the progress, timing and attempts)."""

    id: str
    kind: JobKindName
    status: JobStatus
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None
    damper: DamperUsed
    model_version: str
    error_title: str | None = Field(None, description="Title of a failed job's problem.")
    links: dict[str, str]


class JobList(Page[JobSummary]):
    """A page of the team's jobs, oldest first."""
