from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, model_validator

from app.physics import AdjusterSettings, Effects
from app.vehicle import Excitation, QuarterCar
from app.vehicle.simulation import SimulationOptions

from .common import Strict
from .jobs import DamperRef

MAX_DAMPER_FORCE_N = 1e6
"""Largest force of a characteristic's point [N]: far beyond any damper (a race damper gives ~10 kN)."""
MAX_DAMPER_COEFFICIENT_N_S_M = 1e6
"""Largest linear damping coefficient [N s/m]: race dampers have 1e3-2e4."""


class LinearDamperIn(Strict):
    kind: Literal["linear"] = "linear"
    coefficient_n_s_m: float = Field(
        gt=0.0, le=MAX_DAMPER_COEFFICIENT_N_S_M, description="Damping coefficient [N s/m]; at most 1e6 N s/m."
    )


class PointsDamperIn(Strict):
    """A measured or wanted characteristic: forces at damper speeds per direction (rebound negative)."""

    kind: Literal["points"] = "points"
    velocities_m_s: list[Annotated[float, Field(ge=1e-4, le=20.0)]] = Field(
        min_length=1, max_length=200, description="Damper speeds [m/s]; 1e-4 to 20 m/s."
    )
    compression_forces_n: list[Annotated[float, Field(ge=0.0, le=MAX_DAMPER_FORCE_N)]] = Field(
        min_length=1, max_length=200, description="Forces [N], >= 0; at most 1e6 N."
    )
    rebound_forces_n: list[Annotated[float, Field(ge=-MAX_DAMPER_FORCE_N, le=0.0)]] = Field(
        min_length=1, max_length=200, description="Forces [N], <= 0; at least -1e6 N."
    )

    @model_validator(mode="after")
    def _a_characteristic(self) -> PointsDamperIn:
        from app.vehicle import CharacteristicDamper

        sizes = {len(self.velocities_m_s), len(self.compression_forces_n), len(self.rebound_forces_n)}
        if len(sizes) != 1:
            raise ValueError("velocities_m_s, compression_forces_n and rebound_forces_n need one value per speed")
        CharacteristicDamper.from_points(self.velocities_m_s, self.compression_forces_n, self.rebound_forces_n)
        return self


class ModelDamperIn(Strict):
    """The model's asymmetric characteristic: a peak-velocity diagram solved at these speeds
    (sine tests of the given amplitude), as sections 2.1 and 6.5 do."""

    kind: Literal["model"] = "model"
    damper: DamperRef
    settings: AdjusterSettings = Field(default_factory=AdjusterSettings)
    effects: Effects = Field(default_factory=Effects)
    velocities_m_s: list[Annotated[float, Field(gt=0.0, le=5.0)]] = Field(
        default_factory=lambda: [0.01, 0.02, 0.04, 0.06, 0.08, 0.1, 0.15, 0.2, 0.3, 0.4, 0.6, 0.8],
        min_length=2,
        max_length=40,
        description="Peak speeds of the diagram [m/s].",
    )
    amplitude_m: float = Field(
        0.013, ge=1e-4, le=0.5, description="Amplitude of the sine tests [m]; 0.1 mm to 0.5 m, within half the stroke."
    )


VehicleDamperIn = Annotated[LinearDamperIn | PointsDamperIn | ModelDamperIn, Field(discriminator="kind")]


class VehicleSimulationCreate(Strict):
    car: QuarterCar
    damper: VehicleDamperIn
    excitation: Excitation
    duration_s: Annotated[float, Field(gt=0.0, le=120.0)] = Field(description="Simulated time [s].")
    options: SimulationOptions = Field(default_factory=SimulationOptions)
