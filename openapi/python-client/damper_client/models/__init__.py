"""Contains all the data models used in inputs/outputs"""

from .adjuster_search import AdjusterSearch
from .adjuster_settings import AdjusterSettings
from .band_error_metrics import BandErrorMetrics
from .base_valve import BaseValve
from .base_valve_topology import BaseValveTopology
from .base_valve_valve_kind import BaseValveValveKind
from .bounds import Bounds
from .by_length import ByLength
from .by_volume import ByVolume
from .calibration_case_in import CalibrationCaseIn
from .calibration_case_result import CalibrationCaseResult
from .calibration_case_result_per_case_values import CalibrationCaseResultPerCaseValues
from .calibration_case_result_role import CalibrationCaseResultRole
from .calibration_case_result_settings import CalibrationCaseResultSettings
from .calibration_create import CalibrationCreate
from .calibration_create_parameters_type_0 import CalibrationCreateParametersType0
from .calibration_create_per_case import CalibrationCreatePerCase
from .calibration_create_shared_type_0 import CalibrationCreateSharedType0
from .calibration_list import CalibrationList
from .calibration_result_out import CalibrationResultOut
from .calibration_result_out_cases_item import CalibrationResultOutCasesItem
from .calibration_result_out_temperature_sources_type_0_item import CalibrationResultOutTemperatureSourcesType0Item
from .calibration_summary import CalibrationSummary
from .case_figures import CaseFigures
from .case_figures_band_edges_ms import CaseFiguresBandEdgesMS
from .case_figures_by_band import CaseFiguresByBand
from .case_figures_by_knee_band import CaseFiguresByKneeBand
from .case_figures_peak_force import CaseFiguresPeakForce
from .case_figures_peak_velocity_points import CaseFiguresPeakVelocityPoints
from .case_figures_series import CaseFiguresSeries
from .check_valve import CheckValve
from .click_table_preload_adjuster import ClickTablePreloadAdjuster
from .click_table_preload_adjuster_counts_from import ClickTablePreloadAdjusterCountsFrom
from .correlation_create import CorrelationCreate
from .correlation_figure_format import CorrelationFigureFormat
from .correlation_list import CorrelationList
from .correlation_matrix_out import CorrelationMatrixOut
from .correlation_provenance import CorrelationProvenance
from .correlation_provenance_settings import CorrelationProvenanceSettings
from .correlation_result_out import CorrelationResultOut
from .correlation_result_out_band_edges_ms_type_0 import CorrelationResultOutBandEdgesMSType0
from .correlation_result_out_by_band import CorrelationResultOutByBand
from .correlation_result_out_by_knee_band_type_0 import CorrelationResultOutByKneeBandType0
from .correlation_result_out_model_summary import CorrelationResultOutModelSummary
from .correlation_result_out_peak_velocity_points_type_0 import CorrelationResultOutPeakVelocityPointsType0
from .correlation_result_out_series import CorrelationResultOutSeries
from .correlation_summary import CorrelationSummary
from .correlation_summary_kind import CorrelationSummaryKind
from .damper_create import DamperCreate
from .damper_list import DamperList
from .damper_out import DamperOut
from .damper_out_provenance_by_kind import DamperOutProvenanceByKind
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
from .dish_preload import DishPreload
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
from .dyno_interpretation_create import DynoInterpretationCreate
from .dyno_interpretation_create_columns_type_0 import DynoInterpretationCreateColumnsType0
from .dyno_interpretation_create_force_positive import DynoInterpretationCreateForcePositive
from .dyno_interpretation_create_force_unit_type_0 import DynoInterpretationCreateForceUnitType0
from .dyno_interpretation_create_offset_type_0 import DynoInterpretationCreateOffsetType0
from .dyno_interpretation_create_position_increases import DynoInterpretationCreatePositionIncreases
from .dyno_interpretation_create_position_unit_type_0 import DynoInterpretationCreatePositionUnitType0
from .dyno_interpretation_create_scale_type_0 import DynoInterpretationCreateScaleType0
from .dyno_interpretation_create_sign_convention import DynoInterpretationCreateSignConvention
from .dyno_interpretation_create_time_unit_type_0 import DynoInterpretationCreateTimeUnitType0
from .dyno_interpretation_create_units_type_0 import DynoInterpretationCreateUnitsType0
from .dyno_interpretation_create_velocity_unit_type_0 import DynoInterpretationCreateVelocityUnitType0
from .dyno_interpretation_list import DynoInterpretationList
from .dyno_interpretation_summary import DynoInterpretationSummary
from .dyno_interpretation_summary_kind import DynoInterpretationSummaryKind
from .effects import Effects
from .effects_cavitation import EffectsCavitation
from .effects_curtain_discharge import EffectsCurtainDischarge
from .effects_discharge import EffectsDischarge
from .effects_friction import EffectsFriction
from .error_metrics import ErrorMetrics
from .fitted_parameter_out import FittedParameterOut
from .fitted_parameter_out_scope import FittedParameterOutScope
from .fixed_bleed_adjuster import FixedBleedAdjuster
from .fixed_preload_adjuster import FixedPreloadAdjuster
from .fluid_properties import FluidProperties
from .get_calibration_figure_fmt import GetCalibrationFigureFmt
from .get_calibration_figure_when import GetCalibrationFigureWhen
from .get_simulation_characteristic_dpr_force_unit import GetSimulationCharacteristicDprForceUnit
from .get_simulation_characteristic_dpr_length_unit import GetSimulationCharacteristicDprLengthUnit
from .get_simulation_characteristic_dpr_positive_velocity import GetSimulationCharacteristicDprPositiveVelocity
from .health import Health
from .inline_damper_ref import InlineDamperRef
from .iso_8608_road import Iso8608Road
from .iso_8608_road_road_class import Iso8608RoadRoadClass
from .job_error import JobError
from .job_list import JobList
from .job_out import JobOut
from .job_out_kind import JobOutKind
from .job_out_links import JobOutLinks
from .job_out_status import JobOutStatus
from .job_summary import JobSummary
from .job_summary_kind import JobSummaryKind
from .job_summary_links import JobSummaryLinks
from .job_summary_status import JobSummaryStatus
from .linear_damper_in import LinearDamperIn
from .list_calibrations_status_type_0 import ListCalibrationsStatusType0
from .list_jobs_kind_type_0 import ListJobsKindType0
from .list_jobs_status_type_0 import ListJobsStatusType0
from .log_pressure_budget_out import LogPressureBudgetOut
from .log_pressure_budget_out_compression_item import LogPressureBudgetOutCompressionItem
from .log_pressure_budget_out_rebound_item import LogPressureBudgetOutReboundItem
from .model_damper_in import ModelDamperIn
from .needle_bleed_adjuster import NeedleBleedAdjuster
from .needle_bleed_adjuster_counts_from import NeedleBleedAdjusterCountsFrom
from .parse_options import ParseOptions
from .parse_options_columns_type_0 import ParseOptionsColumnsType0
from .parse_options_force_positive import ParseOptionsForcePositive
from .parse_options_force_unit_type_0 import ParseOptionsForceUnitType0
from .parse_options_offset_type_0 import ParseOptionsOffsetType0
from .parse_options_position_increases import ParseOptionsPositionIncreases
from .parse_options_position_unit_type_0 import ParseOptionsPositionUnitType0
from .parse_options_scale_type_0 import ParseOptionsScaleType0
from .parse_options_sign_convention import ParseOptionsSignConvention
from .parse_options_time_unit_type_0 import ParseOptionsTimeUnitType0
from .parse_options_units_type_0 import ParseOptionsUnitsType0
from .parse_options_velocity_unit_type_0 import ParseOptionsVelocityUnitType0
from .passage import Passage
from .passage_model import PassageModel
from .peak_force_error import PeakForceError
from .peak_velocity_point_out import PeakVelocityPointOut
from .peak_velocity_series import PeakVelocitySeries
from .point_error_metrics import PointErrorMetrics
from .points_damper_in import PointsDamperIn
from .preset_ref import PresetRef
from .preset_summary import PresetSummary
from .pressure_budget_out import PressureBudgetOut
from .pressure_budget_out_compression_item import PressureBudgetOutCompressionItem
from .pressure_budget_out_rebound_item import PressureBudgetOutReboundItem
from .problem import Problem
from .quarter_car import QuarterCar
from .readiness import Readiness
from .ring_preload import RingPreload
from .road_bump import RoadBump
from .road_bump_shape import RoadBumpShape
from .road_step import RoadStep
from .run_peak_velocity_point import RunPeakVelocityPoint
from .run_temperature_out import RunTemperatureOut
from .run_temperature_out_source import RunTemperatureOutSource
from .saved_damper_ref import SavedDamperRef
from .saved_version import SavedVersion
from .series_correlation_create import SeriesCorrelationCreate
from .series_correlation_provenance import SeriesCorrelationProvenance
from .series_correlation_provenance_runs_item import SeriesCorrelationProvenanceRunsItem
from .series_correlation_provenance_settings import SeriesCorrelationProvenanceSettings
from .series_correlation_result_out import SeriesCorrelationResultOut
from .series_correlation_result_out_by_direction import SeriesCorrelationResultOutByDirection
from .series_correlation_result_out_points import SeriesCorrelationResultOutPoints
from .series_create import SeriesCreate
from .series_list import SeriesList
from .series_out import SeriesOut
from .series_run_in import SeriesRunIn
from .series_run_out import SeriesRunOut
from .series_run_out_static_force_from import SeriesRunOutStaticForceFrom
from .series_summary import SeriesSummary
from .setup_sheet_result_format import SetupSheetResultFormat
from .setup_sheet_result_out import SetupSheetResultOut
from .setup_sheet_result_out_dampers import SetupSheetResultOutDampers
from .setup_sheet_result_out_dampers_additional_property import SetupSheetResultOutDampersAdditionalProperty
from .setup_sheet_result_out_setups_item import SetupSheetResultOutSetupsItem
from .setup_sheet_upload import SetupSheetUpload
from .shim import Shim
from .shim_ports import ShimPorts
from .shim_stack import ShimStack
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
from .table_bleed_adjuster_counts_from import TableBleedAdjusterCountsFrom
from .table_correlation_result_out import TableCorrelationResultOut
from .table_correlation_result_out_by_direction import TableCorrelationResultOutByDirection
from .table_correlation_result_out_dropped_points_item import TableCorrelationResultOutDroppedPointsItem
from .table_correlation_result_out_points import TableCorrelationResultOutPoints
from .table_preload_adjuster import TablePreloadAdjuster
from .table_preload_adjuster_counts_from import TablePreloadAdjusterCountsFrom
from .target import Target
from .target_point import TargetPoint
from .thread_preload_adjuster import ThreadPreloadAdjuster
from .thread_preload_adjuster_counts_from import ThreadPreloadAdjusterCountsFrom
from .unsprung_step_force import UnsprungStepForce
from .validation_issue import ValidationIssue
from .valve_circuit import ValveCircuit
from .valve_circuit_topology import ValveCircuitTopology
from .valve_circuit_valve_kind import ValveCircuitValveKind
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
    "BandErrorMetrics",
    "BaseValve",
    "BaseValveTopology",
    "BaseValveValveKind",
    "Bounds",
    "ByLength",
    "ByVolume",
    "CalibrationCaseIn",
    "CalibrationCaseResult",
    "CalibrationCaseResultPerCaseValues",
    "CalibrationCaseResultRole",
    "CalibrationCaseResultSettings",
    "CalibrationCreate",
    "CalibrationCreateParametersType0",
    "CalibrationCreatePerCase",
    "CalibrationCreateSharedType0",
    "CalibrationList",
    "CalibrationResultOut",
    "CalibrationResultOutCasesItem",
    "CalibrationResultOutTemperatureSourcesType0Item",
    "CalibrationSummary",
    "CaseFigures",
    "CaseFiguresBandEdgesMS",
    "CaseFiguresByBand",
    "CaseFiguresByKneeBand",
    "CaseFiguresPeakForce",
    "CaseFiguresPeakVelocityPoints",
    "CaseFiguresSeries",
    "CheckValve",
    "ClickTablePreloadAdjuster",
    "ClickTablePreloadAdjusterCountsFrom",
    "CorrelationCreate",
    "CorrelationFigureFormat",
    "CorrelationList",
    "CorrelationMatrixOut",
    "CorrelationProvenance",
    "CorrelationProvenanceSettings",
    "CorrelationResultOut",
    "CorrelationResultOutBandEdgesMSType0",
    "CorrelationResultOutByBand",
    "CorrelationResultOutByKneeBandType0",
    "CorrelationResultOutModelSummary",
    "CorrelationResultOutPeakVelocityPointsType0",
    "CorrelationResultOutSeries",
    "CorrelationSummary",
    "CorrelationSummaryKind",
    "DamperCreate",
    "DamperList",
    "DamperOut",
    "DamperOutProvenanceByKind",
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
    "DishPreload",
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
    "DynoInterpretationCreate",
    "DynoInterpretationCreateColumnsType0",
    "DynoInterpretationCreateForcePositive",
    "DynoInterpretationCreateForceUnitType0",
    "DynoInterpretationCreateOffsetType0",
    "DynoInterpretationCreatePositionIncreases",
    "DynoInterpretationCreatePositionUnitType0",
    "DynoInterpretationCreateScaleType0",
    "DynoInterpretationCreateSignConvention",
    "DynoInterpretationCreateTimeUnitType0",
    "DynoInterpretationCreateUnitsType0",
    "DynoInterpretationCreateVelocityUnitType0",
    "DynoInterpretationList",
    "DynoInterpretationSummary",
    "DynoInterpretationSummaryKind",
    "Effects",
    "EffectsCavitation",
    "EffectsCurtainDischarge",
    "EffectsDischarge",
    "EffectsFriction",
    "ErrorMetrics",
    "FittedParameterOut",
    "FittedParameterOutScope",
    "FixedBleedAdjuster",
    "FixedPreloadAdjuster",
    "FluidProperties",
    "GetCalibrationFigureFmt",
    "GetCalibrationFigureWhen",
    "GetSimulationCharacteristicDprForceUnit",
    "GetSimulationCharacteristicDprLengthUnit",
    "GetSimulationCharacteristicDprPositiveVelocity",
    "Health",
    "InlineDamperRef",
    "Iso8608Road",
    "Iso8608RoadRoadClass",
    "JobError",
    "JobList",
    "JobOut",
    "JobOutKind",
    "JobOutLinks",
    "JobOutStatus",
    "JobSummary",
    "JobSummaryKind",
    "JobSummaryLinks",
    "JobSummaryStatus",
    "LinearDamperIn",
    "ListCalibrationsStatusType0",
    "ListJobsKindType0",
    "ListJobsStatusType0",
    "LogPressureBudgetOut",
    "LogPressureBudgetOutCompressionItem",
    "LogPressureBudgetOutReboundItem",
    "ModelDamperIn",
    "NeedleBleedAdjuster",
    "NeedleBleedAdjusterCountsFrom",
    "ParseOptions",
    "ParseOptionsColumnsType0",
    "ParseOptionsForcePositive",
    "ParseOptionsForceUnitType0",
    "ParseOptionsOffsetType0",
    "ParseOptionsPositionIncreases",
    "ParseOptionsPositionUnitType0",
    "ParseOptionsScaleType0",
    "ParseOptionsSignConvention",
    "ParseOptionsTimeUnitType0",
    "ParseOptionsUnitsType0",
    "ParseOptionsVelocityUnitType0",
    "Passage",
    "PassageModel",
    "PeakForceError",
    "PeakVelocityPointOut",
    "PeakVelocitySeries",
    "PointErrorMetrics",
    "PointsDamperIn",
    "PresetRef",
    "PresetSummary",
    "PressureBudgetOut",
    "PressureBudgetOutCompressionItem",
    "PressureBudgetOutReboundItem",
    "Problem",
    "QuarterCar",
    "Readiness",
    "RingPreload",
    "RoadBump",
    "RoadBumpShape",
    "RoadStep",
    "RunPeakVelocityPoint",
    "RunTemperatureOut",
    "RunTemperatureOutSource",
    "SavedDamperRef",
    "SavedVersion",
    "SeriesCorrelationCreate",
    "SeriesCorrelationProvenance",
    "SeriesCorrelationProvenanceRunsItem",
    "SeriesCorrelationProvenanceSettings",
    "SeriesCorrelationResultOut",
    "SeriesCorrelationResultOutByDirection",
    "SeriesCorrelationResultOutPoints",
    "SeriesCreate",
    "SeriesList",
    "SeriesOut",
    "SeriesRunIn",
    "SeriesRunOut",
    "SeriesRunOutStaticForceFrom",
    "SeriesSummary",
    "SetupSheetResultFormat",
    "SetupSheetResultOut",
    "SetupSheetResultOutDampers",
    "SetupSheetResultOutDampersAdditionalProperty",
    "SetupSheetResultOutSetupsItem",
    "SetupSheetUpload",
    "Shim",
    "ShimPorts",
    "ShimStack",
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
    "TableBleedAdjusterCountsFrom",
    "TableCorrelationResultOut",
    "TableCorrelationResultOutByDirection",
    "TableCorrelationResultOutDroppedPointsItem",
    "TableCorrelationResultOutPoints",
    "TablePreloadAdjuster",
    "TablePreloadAdjusterCountsFrom",
    "Target",
    "TargetPoint",
    "ThreadPreloadAdjuster",
    "ThreadPreloadAdjusterCountsFrom",
    "UnsprungStepForce",
    "ValidationIssue",
    "ValveCircuit",
    "ValveCircuitTopology",
    "ValveCircuitValveKind",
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
