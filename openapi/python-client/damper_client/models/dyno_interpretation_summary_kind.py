from enum import StrEnum


class DynoInterpretationSummaryKind(StrEnum):
    PEAK_VELOCITY = "peak_velocity"
    TIME_SERIES = "time_series"

    def __str__(self) -> str:
        return str(self.value)
