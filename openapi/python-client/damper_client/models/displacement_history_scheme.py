from enum import StrEnum


class DisplacementHistoryScheme(StrEnum):
    CENTRAL = "central"
    SPLINE = "spline"

    def __str__(self) -> str:
        return str(self.value)
