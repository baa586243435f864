from __future__ import annotations

from pydantic import Field

from app.design.target import Target
from app.physics import AdjusterSettings, Effects, SolverOptions

from .common import Strict
from .dyno import Bounds
from .jobs import DamperRef


class AdjusterSearch(Strict):
    """Search every click of the low-speed adjusters and every ``turn_step`` of the high-speed ones."""

    turn_step: float = Field(1.0, gt=0.0, le=4.0, description="Step of the high-speed adjusters searched [turns].")


class DesignCreate(Strict):
    damper: DamperRef
    target: Target
    settings: AdjusterSettings = Field(
        default_factory=AdjusterSettings, description="Settings for the valving search (and the base of the grid)."
    )
    effects: Effects = Field(default_factory=Effects)
    adjusters: AdjusterSearch | None = Field(
        default_factory=AdjusterSearch, description="Search the adjuster grid (null: do not)."
    )
    valving: dict[str, Bounds] = Field(
        default_factory=dict, max_length=12, description="Valving parameters to optimise: dotted path -> bounds."
    )
    top: int = Field(10, ge=1, le=100, description="Candidates kept [-].")
    solver: SolverOptions = Field(default_factory=SolverOptions)
