from enum import StrEnum


class CorrelationSummaryKind(StrEnum):
    CORRELATION = "correlation"
    SERIES_CORRELATION = "series_correlation"

    def __str__(self) -> str:
        return str(self.value)
