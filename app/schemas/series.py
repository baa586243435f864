"""The HTTP contract of test series (`app.dyno.series`) and of their correlation."""

from __future__ import annotations

from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, Field, RootModel

from app.dyno.series import MAX_RUNS
from app.physics import AdjusterSettings, Effects, SolverOptions

from .common import Page, Strict
from .jobs import DamperRef
from .results import CorrelationResultOut, PeakVelocityPointOut, PointErrorMetrics, TableCorrelationResultOut

MAX_SEGMENT = 10_000
"""Largest segment index a run may name [-] (a file has far fewer; the stored summary decides)."""


class SeriesRunIn(Strict):
    dyno_file_id: str = Field(min_length=1, max_length=64)
    segment: int | None = Field(
        None, ge=0, le=MAX_SEGMENT, description="Segment of the file [-], from 0; omitted: each segment is a run."
    )


class SeriesCreate(Strict):
    name: str = Field(min_length=1, max_length=200)
    runs: list[SeriesRunIn] = Field(
        min_length=1,
        max_length=MAX_RUNS,
        description=f"Runs of the series; at least 2 and at most {MAX_RUNS} once each file's segments are counted.",
    )


class SeriesRunOut(BaseModel):
    """One run's point of the PVP (thesis section 2.3), forces net of the run's static force."""

    run: str = Field(description="`file name#segment k`.")
    dyno_file_id: str | None
    segment: int = Field(description="Segment of the file [-], from 0.")
    frequency_hz: float = Field(description="Frequency of the run [Hz].")
    stroke_m: float = Field(description="Peak-to-peak stroke of the run [m].")
    amplitude_m: float = Field(description="Amplitude of the model's sine test, stroke / 2 [m].")
    cycle_count: int = Field(description="Steady cycles averaged [-].")
    static_force_n: float = Field(description="Static (gas) force taken off this run's forces [N].")
    static_force_from: Literal["file", "series_median"] = Field(
        description="`file`: the run's file's own; `series_median`: its file had none."
    )
    compression_peak_speed_m_s: float = Field(description="Mean peak compression speed [m/s].")
    compression_force_net_n: float = Field(description="Mean force at peak compression velocity, net [N] (> 0).")
    rebound_peak_speed_m_s: float = Field(description="Mean peak rebound speed, a magnitude [m/s].")
    rebound_force_net_n: float = Field(description="Mean force at peak rebound velocity, net [N] (< 0).")
    flags: list[str] = Field(description="`near_speed_<direction>:runs[j]`: nearly the speed of run j.")


class SeriesOut(BaseModel):
    id: str
    name: str
    created_at: datetime
    static_force_n: float = Field(description="Median of the runs' static forces [N].")
    runs: list[SeriesRunOut]
    warnings: list[str]
    correlations: list[str] = Field(description="Ids of the series' correlations (`/v1/correlations/{id}`).")


class SeriesSummary(BaseModel):
    id: str
    name: str
    created_at: datetime
    run_count: int = Field(description="Runs of the series [-].")


class SeriesList(Page[SeriesSummary]):
    """A page of the team's test series."""


class SeriesCorrelationCreate(Strict):
    """The model and settings to correlate a series' points with (as a file's correlation takes them)."""

    damper: DamperRef
    settings: AdjusterSettings = Field(default_factory=AdjusterSettings)
    effects: Effects = Field(default_factory=Effects)
    solver: SolverOptions = Field(default_factory=SolverOptions)


class SeriesCorrelationProvenance(BaseModel):
    correlation_id: str
    test_series_id: str
    test_series_name: str
    runs: list[dict[str, Any]] = Field(description="The runs: file id, name, SHA-256 and segment.")
    team_id: str
    damper_name: str | None
    damper_id: str = Field(description="Saved damper id, preset name, or `inline`.")
    damper_version: int | None = Field(description="Damper version used [-].")
    settings: dict[str, Any] = Field(description="Adjuster settings of the model run.")
    model_version: str
    created_at: str | None = Field(description="ISO 8601.")
    finished_at: str | None = Field(description="ISO 8601.")


class SeriesCorrelationResultOut(BaseModel):
    """A series' PVP points against the model's force at the same peak velocities."""

    id: str
    kind: Literal["points"]
    provenance: SeriesCorrelationProvenance
    label: str
    static_force_n: float = Field(description="Static force the points were taken net of (the series' median) [N].")
    points: dict[str, list[PeakVelocityPointOut]] = Field(description="Per direction (compression, rebound).")
    by_direction: dict[str, PointErrorMetrics]
    overall: PointErrorMetrics
    series_warnings: list[str] = Field(description="The series' own warnings (near speeds, odd static forces).")


class AnyCorrelationResultOut(RootModel[CorrelationResultOut | TableCorrelationResultOut | SeriesCorrelationResultOut]):
    """A correlation's result: of a time series (metrics by band, series), of a force-velocity
    table (``kind: "table"``, points) or of a test series' points (``kind: "points"``)."""
