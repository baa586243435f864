from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, PositiveFloat, model_validator

from app.physics import AdjusterSettings, Effects
from app.vehicle import Excitation, QuarterCar
from app.vehicle.simulation import SimulationOptions

from .common import Strict
from .jobs import DamperRef


class LinearDamperIn(Strict):
    kind: Literal["linear"] = "linear"
    coefficient_n_s_m: PositiveFloat = Field(description="Damping coefficient [N s/m].")


class PointsDamperIn(Strict):
    """A measured or wanted characteristic: forces at damper speeds per direction (rebound negative)."""

    kind: Literal["points"] = "points"
    velocities_m_s: list[PositiveFloat] = Field(min_length=1, max_length=200, description="Damper speeds [m/s].")
    compression_forces_n: list[float] = Field(min_length=1, max_length=200, description="Forces [N], >= 0.")
    rebound_forces_n: list[float] = Field(min_length=1, max_length=200, description="Forces [N], <= 0.")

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
        min_length=2, max_length=40, description="Peak speeds of the diagram [m/s].")
    amplitude_m: PositiveFloat = Field(0.013, description="Amplitude of the sine tests [m].")


VehicleDamperIn = Annotated[LinearDamperIn | PointsDamperIn | ModelDamperIn, Field(discriminator="kind")]


class VehicleSimulationCreate(Strict):
    car: QuarterCar
    damper: VehicleDamperIn
    excitation: Excitation
    duration_s: Annotated[float, Field(gt=0.0, le=120.0)] = Field(description="Simulated time [s].")
    options: SimulationOptions = Field(default_factory=SimulationOptions)
