"""A target peak-velocity curve: (velocity, force, weight) points per direction, thesis signs
(compression velocity and force positive, rebound negative)."""

from __future__ import annotations

from typing import Annotated

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field, model_validator


class TargetPoint(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    velocity_m_s: Annotated[float, Field(gt=0.0, le=20.0)] = Field(description="Damper speed [m/s].")
    force_n: float = Field(description="Wanted force at that speed, static force removed [N].")
    weight: Annotated[float, Field(gt=0.0)] = Field(1.0, description="Relative weight of the point [-].")


class Target(BaseModel):
    """Points per direction: compression forces > 0, rebound forces < 0 (speeds are positive)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    compression: list[TargetPoint] = Field(default_factory=list, max_length=50)
    rebound: list[TargetPoint] = Field(default_factory=list, max_length=50)

    @model_validator(mode="after")
    def _signs(self) -> Target:
        if not self.compression and not self.rebound:
            raise ValueError("give at least one target point")
        if any(p.force_n <= 0 for p in self.compression):
            raise ValueError("compression target forces must be positive (thesis sign convention)")
        if any(p.force_n >= 0 for p in self.rebound):
            raise ValueError("rebound target forces must be negative (thesis sign convention)")
        return self

    def velocities_m_s(self) -> npt.NDArray[np.float64]:
        """Signed speeds of every point, compression first [m/s]."""
        return np.array([p.velocity_m_s for p in self.compression] + [-p.velocity_m_s for p in self.rebound])

    def forces_n(self) -> npt.NDArray[np.float64]:
        return np.array([p.force_n for p in self.compression] + [p.force_n for p in self.rebound])

    def weights(self) -> npt.NDArray[np.float64]:
        return np.array([p.weight for p in self.compression] + [p.weight for p in self.rebound])
