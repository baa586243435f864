"""Contains all the data models used in inputs/outputs"""

from .adjuster_search import AdjusterSearch
from .adjuster_settings import AdjusterSettings
from .bounds import Bounds
from .by_length import ByLength
from .by_volume import ByVolume
from .calibration_case_in import CalibrationCaseIn
from .calibration_create import CalibrationCreate
from .calibration_create_parameters import CalibrationCreateParameters
from .calibration_result_out import CalibrationResultOut
from .calibration_result_out_cases_item import CalibrationResultOutCasesItem
from .correlation_create import CorrelationCreate
from .correlation_figure_format import CorrelationFigureFormat
from .correlation_list import CorrelationList
from .correlation_provenance import CorrelationProvenance
from .correlation_provenance_settings import CorrelationProvenanceSettings
from .correlation_result_out import CorrelationResultOut
from .correlation_result_out_by_band import CorrelationResultOutByBand
from .correlation_result_out_model_summary import CorrelationResultOutModelSummary
from .correlation_result_out_series import CorrelationResultOutSeries
from .correlation_summary import CorrelationSummary
from .damper_create import DamperCreate
from .damper_list import DamperList
from .damper_out import DamperOut
from .damper_parameters import DamperParameters
from .damper_parameters_architecture import DamperParametersArchitecture
from .damper_parameters_provenance import DamperParametersProvenance
from .damper_summary import DamperSummary
from .damper_update import DamperUpdate
from .damper_used import DamperUsed
from .design_candidate_out import DesignCandidateOut
from .design_candidate_out_kind import DesignCandidateOutKind
from .design_candidate_out_overrides import DesignCandidateOutOverrides
from .design_create import DesignCreate
from .design_create_valving import DesignCreateValving
from .design_point import DesignPoint
from .design_result_out import DesignResultOut
from .design_result_out_target import DesignResultOutTarget
from .displacement_history import DisplacementHistory
from .displacement_history_scheme import DisplacementHistoryScheme
from .dyno_file_characterisation import DynoFileCharacterisation
from .dyno_file_list import DynoFileList
from .dyno_file_out import DynoFileOut
from .dyno_file_out_detected import DynoFileOutDetected
from .dyno_file_out_kind import DynoFileOutKind
from .dyno_file_out_metadata import DynoFileOutMetadata
from .dyno_file_summary import DynoFileSummary
from .dyno_file_upload import DynoFileUpload
from .dyno_file_upload_force_positive import DynoFileUploadForcePositive
from .dyno_file_upload_force_unit import DynoFileUploadForceUnit
from .dyno_file_upload_position_increases import DynoFileUploadPositionIncreases
from .dyno_file_upload_position_unit import DynoFileUploadPositionUnit
from .dyno_file_upload_sign_convention import DynoFileUploadSignConvention
from .dyno_file_upload_time_unit import DynoFileUploadTimeUnit
from .dyno_file_upload_velocity_unit import DynoFileUploadVelocityUnit
from .effects import Effects
from .error_metrics import ErrorMetrics
from .fitted_parameter_out import FittedParameterOut
from .fluid_properties import FluidProperties
from .get_simulation_characteristic_dpr_force_unit import GetSimulationCharacteristicDprForceUnit
from .get_simulation_characteristic_dpr_length_unit import GetSimulationCharacteristicDprLengthUnit
from .get_simulation_characteristic_dpr_positive_velocity import GetSimulationCharacteristicDprPositiveVelocity
from .health import Health
from .inline_damper_ref import InlineDamperRef
from .iso_8608_road import Iso8608Road
from .iso_8608_road_road_class import Iso8608RoadRoadClass
from .job_error import JobError
from .job_out import JobOut
from .job_out_kind import JobOutKind
from .job_out_links import JobOutLinks
from .job_out_status import JobOutStatus
from .linear_damper_in import LinearDamperIn
from .model_damper_in import ModelDamperIn
from .needle_bleed_adjuster import NeedleBleedAdjuster
from .passage import Passage
from .passage_model import PassageModel
from .peak_velocity_series import PeakVelocitySeries
from .points_damper_in import PointsDamperIn
from .preset_ref import PresetRef
from .preset_summary import PresetSummary
from .problem import Problem
from .quarter_car import QuarterCar
from .readiness import Readiness
from .road_bump import RoadBump
from .road_bump_shape import RoadBumpShape
from .road_step import RoadStep
from .saved_damper_ref import SavedDamperRef
from .saved_version import SavedVersion
from .setup_sheet_result_format import SetupSheetResultFormat
from .setup_sheet_result_out import SetupSheetResultOut
from .setup_sheet_result_out_dampers import SetupSheetResultOutDampers
from .setup_sheet_result_out_dampers_additional_property import SetupSheetResultOutDampersAdditionalProperty
from .setup_sheet_result_out_setups_item import SetupSheetResultOutSetupsItem
from .setup_sheet_upload import SetupSheetUpload
from .simulation_create import SimulationCreate
from .simulation_create_overrides import SimulationCreateOverrides
from .simulation_options import SimulationOptions
from .simulation_options_method import SimulationOptionsMethod
from .simulation_provenance import SimulationProvenance
from .simulation_provenance_inputs import SimulationProvenanceInputs
from .simulation_result_format import SimulationResultFormat
from .simulation_result_out import SimulationResultOut
from .simulation_result_out_arrays import SimulationResultOutArrays
from .simulation_result_out_summary import SimulationResultOutSummary
from .sine_motion import SineMotion
from .sine_road import SineRoad
from .solver_options import SolverOptions
from .step_force import StepForce
from .sweep_create import SweepCreate
from .sweep_create_mode import SweepCreateMode
from .sweep_create_vary import SweepCreateVary
from .sweep_result_format import SweepResultFormat
from .sweep_result_out import SweepResultOut
from .sweep_result_out_mode import SweepResultOutMode
from .sweep_result_out_rows_item import SweepResultOutRowsItem
from .sweep_run_result_format import SweepRunResultFormat
from .sweep_run_result_out import SweepRunResultOut
from .sweep_run_result_out_arrays import SweepRunResultOutArrays
from .sweep_run_result_out_overrides import SweepRunResultOutOverrides
from .sweep_run_result_out_summary import SweepRunResultOutSummary
from .table_bleed_adjuster import TableBleedAdjuster
from .table_correlation_result_out import TableCorrelationResultOut
from .table_correlation_result_out_by_direction import TableCorrelationResultOutByDirection
from .table_correlation_result_out_dropped_points_item import TableCorrelationResultOutDroppedPointsItem
from .table_correlation_result_out_points import TableCorrelationResultOutPoints
from .table_error_metrics import TableErrorMetrics
from .table_point_out import TablePointOut
from .table_preload_adjuster import TablePreloadAdjuster
from .target import Target
from .target_point import TargetPoint
from .thread_preload_adjuster import ThreadPreloadAdjuster
from .unsprung_step_force import UnsprungStepForce
from .validation_issue import ValidationIssue
from .valve_circuit import ValveCircuit
from .valve_circuit_topology import ValveCircuitTopology
from .valves import Valves
from .vehicle_figure_format import VehicleFigureFormat
from .vehicle_result_out import VehicleResultOut
from .vehicle_result_out_damper import VehicleResultOutDamper
from .vehicle_result_out_integration import VehicleResultOutIntegration
from .vehicle_result_out_metrics import VehicleResultOutMetrics
from .vehicle_result_out_series import VehicleResultOutSeries
from .vehicle_simulation_create import VehicleSimulationCreate
from .vehicle_simulation_result_format import VehicleSimulationResultFormat

__all__ = (
    "AdjusterSearch",
    "AdjusterSettings",
    "Bounds",
    "ByLength",
    "ByVolume",
    "CalibrationCaseIn",
    "CalibrationCreate",
    "CalibrationCreateParameters",
    "CalibrationResultOut",
    "CalibrationResultOutCasesItem",
    "CorrelationCreate",
    "CorrelationFigureFormat",
    "CorrelationList",
    "CorrelationProvenance",
    "CorrelationProvenanceSettings",
    "CorrelationResultOut",
    "CorrelationResultOutByBand",
    "CorrelationResultOutModelSummary",
    "CorrelationResultOutSeries",
    "CorrelationSummary",
    "DamperCreate",
    "DamperList",
    "DamperOut",
    "DamperParameters",
    "DamperParametersArchitecture",
    "DamperParametersProvenance",
    "DamperSummary",
    "DamperUpdate",
    "DamperUsed",
    "DesignCandidateOut",
    "DesignCandidateOutKind",
    "DesignCandidateOutOverrides",
    "DesignCreate",
    "DesignCreateValving",
    "DesignPoint",
    "DesignResultOut",
    "DesignResultOutTarget",
    "DisplacementHistory",
    "DisplacementHistoryScheme",
    "DynoFileCharacterisation",
    "DynoFileList",
    "DynoFileOut",
    "DynoFileOutDetected",
    "DynoFileOutKind",
    "DynoFileOutMetadata",
    "DynoFileSummary",
    "DynoFileUpload",
    "DynoFileUploadForcePositive",
    "DynoFileUploadForceUnit",
    "DynoFileUploadPositionIncreases",
    "DynoFileUploadPositionUnit",
    "DynoFileUploadSignConvention",
    "DynoFileUploadTimeUnit",
    "DynoFileUploadVelocityUnit",
    "Effects",
    "ErrorMetrics",
    "FittedParameterOut",
    "FluidProperties",
    "GetSimulationCharacteristicDprForceUnit",
    "GetSimulationCharacteristicDprLengthUnit",
    "GetSimulationCharacteristicDprPositiveVelocity",
    "Health",
    "InlineDamperRef",
    "Iso8608Road",
    "Iso8608RoadRoadClass",
    "JobError",
    "JobOut",
    "JobOutKind",
    "JobOutLinks",
    "JobOutStatus",
    "LinearDamperIn",
    "ModelDamperIn",
    "NeedleBleedAdjuster",
    "Passage",
    "PassageModel",
    "PeakVelocitySeries",
    "PointsDamperIn",
    "PresetRef",
    "PresetSummary",
    "Problem",
    "QuarterCar",
    "Readiness",
    "RoadBump",
    "RoadBumpShape",
    "RoadStep",
    "SavedDamperRef",
    "SavedVersion",
    "SetupSheetResultFormat",
    "SetupSheetResultOut",
    "SetupSheetResultOutDampers",
    "SetupSheetResultOutDampersAdditionalProperty",
    "SetupSheetResultOutSetupsItem",
    "SetupSheetUpload",
    "SimulationCreate",
    "SimulationCreateOverrides",
    "SimulationOptions",
    "SimulationOptionsMethod",
    "SimulationProvenance",
    "SimulationProvenanceInputs",
    "SimulationResultFormat",
    "SimulationResultOut",
    "SimulationResultOutArrays",
    "SimulationResultOutSummary",
    "SineMotion",
    "SineRoad",
    "SolverOptions",
    "StepForce",
    "SweepCreate",
    "SweepCreateMode",
    "SweepCreateVary",
    "SweepResultFormat",
    "SweepResultOut",
    "SweepResultOutMode",
    "SweepResultOutRowsItem",
    "SweepRunResultFormat",
    "SweepRunResultOut",
    "SweepRunResultOutArrays",
    "SweepRunResultOutOverrides",
    "SweepRunResultOutSummary",
    "TableBleedAdjuster",
    "TableCorrelationResultOut",
    "TableCorrelationResultOutByDirection",
    "TableCorrelationResultOutDroppedPointsItem",
    "TableCorrelationResultOutPoints",
    "TableErrorMetrics",
    "TablePointOut",
    "TablePreloadAdjuster",
    "Target",
    "TargetPoint",
    "ThreadPreloadAdjuster",
    "UnsprungStepForce",
    "ValidationIssue",
    "ValveCircuit",
    "ValveCircuitTopology",
    "Valves",
    "VehicleFigureFormat",
    "VehicleResultOut",
    "VehicleResultOutDamper",
    "VehicleResultOutIntegration",
    "VehicleResultOutMetrics",
    "VehicleResultOutSeries",
    "VehicleSimulationCreate",
    "VehicleSimulationResultFormat",
)
