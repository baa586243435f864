from enum import StrEnum


class ValveCircuitTopology(StrEnum):
    PARALLEL = "parallel"
    SERIES = "series"

    def __str__(self) -> str:
        return str(self.value)
