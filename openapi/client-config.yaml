# openapi-python-client's settings for the Python client in openapi/python-client/ (scripts/client
# regenerates it; tests/service/test_python_client.py checks the committed tree is what they make).
project_name_override: damper-client
package_name_override: damper_client

# The figures, the setup-sheet template and the dyno file's content are binary bodies; the generator
# reads only application/octet-stream as bytes and would otherwise leave these operations without a
# parsed 200. The server still sends (and the document still names) the real media types.
content_type_overrides:
  image/png: application/octet-stream
  image/svg+xml: application/octet-stream
  application/vnd.openxmlformats-officedocument.spreadsheetml.sheet: application/octet-stream

# Names the generator would derive from FastAPI's own titles (Body_<operationId>, Response <Name>) or
# from a position inside an anyOf (..._type_0): they would change with a reordered union or a renamed
# form, so the public names are fixed here (the enums of a form's fields follow their form's name:
# DynoFileUploadPositionUnit ...).
class_overrides:
  BodyUploadDynoFile: {class_name: DynoFileUpload, module_name: dyno_file_upload}
  BodyCreateSetupSheet: {class_name: SetupSheetUpload, module_name: setup_sheet_upload}
  GetHealthResponseGethealth: {class_name: Health, module_name: health}
  JobOutErrorType0: {class_name: JobError, module_name: job_error}
  DynoFileOutCharacterisationType0: {class_name: DynoFileCharacterisation, module_name: dyno_file_characterisation}
  GetSimulationResultFormatType0: {class_name: SimulationResultFormat, module_name: simulation_result_format}
  GetSweepResultFormatType0: {class_name: SweepResultFormat, module_name: sweep_result_format}
  GetSweepRunResultFormatType0: {class_name: SweepRunResultFormat, module_name: sweep_run_result_format}
  GetSetupSheetResultFormatType0: {class_name: SetupSheetResultFormat, module_name: setup_sheet_result_format}
  GetVehicleSimulationResultFormatType0: {class_name: VehicleSimulationResultFormat, module_name: vehicle_simulation_result_format}
  GetCorrelationFigureFmt: {class_name: CorrelationFigureFormat, module_name: correlation_figure_format}
  GetVehicleSimulationFigureFmt: {class_name: VehicleFigureFormat, module_name: vehicle_figure_format}

# ruff tidies the templates' output; without a cache so that no .ruff_cache lands in the tree. The
# formatting depends on ruff's version, which is why pyproject.toml pins it beside the generator.
post_hooks:
  - ruff check --no-cache --fix-only .
  - ruff format --no-cache .
