"""Quarter-car vehicle response (thesis sections 2.1 and 6.5): the 2-DOF model of eqs 2.1-2.2 with a
motion ratio, a linear or characteristic (peak-velocity diagram) damper, force and road inputs, and
metrics. numpy, scipy and pydantic only; no web, SQL or queue imports.

    car = thesis_quarter_car()
    result = simulate_quarter_car(car, LinearDamper(coefficient_n_s_m=1530), StepForce(force_n=200), 1.0)
    result.metrics.settling_time_s, result.series.z_sprung_m

Modules: ``quarter_car`` (the car, signs and the motion-ratio convention), ``dampers``, ``excitations``,
``iso8608`` (road PSD and profile), ``simulation`` (integration), ``modes`` (frequencies, damping
ratio), ``metrics``, ``results``, ``errors``.
"""

from .dampers import CharacteristicDamper, LinearDamper, VehicleDamper
from .errors import VehicleIntegrationError
from .excitations import (
    Excitation,
    ExcitationSignals,
    Iso8608Road,
    RoadBump,
    RoadStep,
    SineRoad,
    StepForce,
    StepTarget,
    UnsprungStepForce,
)
from .iso8608 import (
    CLASS_PSD_AT_N0_M3,
    REFERENCE_SPATIAL_FREQUENCY_CYCLES_M,
    SinusoidProfile,
    road_psd_m3,
    sinusoid_profile,
)
from .metrics import response_metrics, step_response_figures
from .modes import DampingRatios, NaturalFrequencies, critical_damping_n_s_m, natural_frequencies, sprung_damping_ratio
from .quarter_car import LinearStateSpace, QuarterCar, linear_state_space, thesis_quarter_car
from .results import IntegrationStats, QuarterCarResult, QuarterCarSeries, ResponseMetrics
from .simulation import RunEstimate, SimulationOptions, check_run_size, simulate_quarter_car

__all__ = [
    "CLASS_PSD_AT_N0_M3",
    "REFERENCE_SPATIAL_FREQUENCY_CYCLES_M",
    "CharacteristicDamper",
    "DampingRatios",
    "Excitation",
    "ExcitationSignals",
    "IntegrationStats",
    "Iso8608Road",
    "LinearDamper",
    "LinearStateSpace",
    "NaturalFrequencies",
    "QuarterCar",
    "QuarterCarResult",
    "QuarterCarSeries",
    "ResponseMetrics",
    "RoadBump",
    "RoadStep",
    "RunEstimate",
    "SimulationOptions",
    "SineRoad",
    "SinusoidProfile",
    "StepForce",
    "StepTarget",
    "UnsprungStepForce",
    "VehicleDamper",
    "VehicleIntegrationError",
    "check_run_size",
    "critical_damping_n_s_m",
    "linear_state_space",
    "natural_frequencies",
    "response_metrics",
    "road_psd_m3",
    "simulate_quarter_car",
    "sinusoid_profile",
    "sprung_damping_ratio",
    "step_response_figures",
    "thesis_quarter_car",
]
