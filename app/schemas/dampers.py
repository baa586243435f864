from __future__ import annotations

from datetime import datetime

from pydantic import BaseModel, Field, model_validator

from app.physics import DamperParameters

from .common import Page, Strict


class DamperCreate(Strict):
    name: str = Field(min_length=1, max_length=200)
    parameters: DamperParameters


class DamperUpdate(Strict):
    """A new version: new parameters, a new name, or both."""

    name: str | None = Field(None, min_length=1, max_length=200)
    parameters: DamperParameters | None = None

    @model_validator(mode="after")
    def _something(self) -> DamperUpdate:
        if self.name is None and self.parameters is None:
            raise ValueError("give a new name, new parameters or both")
        return self


class DamperOut(BaseModel):
    id: str
    name: str
    version: int = Field(description="Version these parameters are [-]; every update adds one.")
    latest_version: int = Field(description="Newest version of this damper [-].")
    created_at: datetime
    updated_at: datetime
    parameters: DamperParameters


class DamperSummary(BaseModel):
    id: str
    name: str
    latest_version: int = Field(description="Newest version [-].")
    created_at: datetime
    updated_at: datetime


class DamperList(Page[DamperSummary]):
    """A page of the team's dampers."""


class PresetSummary(BaseModel):
    name: str
    title: str
    architecture: str
