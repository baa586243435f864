from enum import StrEnum


class JobSummaryKind(StrEnum):
    CALIBRATION = "calibration"
    CORRELATION = "correlation"
    DESIGN = "design"
    SERIES_CORRELATION = "series_correlation"
    SETUP_SHEET = "setup_sheet"
    SIMULATION = "simulation"
    SWEEP = "sweep"
    VEHICLE = "vehicle"

    def __str__(self) -> str:
        return str(self.value)
