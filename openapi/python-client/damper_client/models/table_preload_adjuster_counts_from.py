from enum import StrEnum


class TablePreloadAdjusterCountsFrom(StrEnum):
    SOFT = "soft"
    STIFF = "stiff"

    def __str__(self) -> str:
        return str(self.value)
