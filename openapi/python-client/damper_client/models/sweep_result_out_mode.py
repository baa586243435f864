from enum import StrEnum


class SweepResultOutMode(StrEnum):
    GRID = "grid"
    ONE_AT_A_TIME = "one-at-a-time"

    def __str__(self) -> str:
        return str(self.value)
