from enum import StrEnum


class SeriesRunOutStaticForceFrom(StrEnum):
    FILE = "file"
    SERIES_MEDIAN = "series_median"

    def __str__(self) -> str:
        return str(self.value)
