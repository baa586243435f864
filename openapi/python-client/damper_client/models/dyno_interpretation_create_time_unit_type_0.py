from enum import StrEnum


class DynoInterpretationCreateTimeUnitType0(StrEnum):
    MS = "ms"
    S = "s"

    def __str__(self) -> str:
        return str(self.value)
