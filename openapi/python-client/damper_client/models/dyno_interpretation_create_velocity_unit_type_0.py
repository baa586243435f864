from enum import StrEnum


class DynoInterpretationCreateVelocityUnitType0(StrEnum):
    INS = "in/s"
    MMS = "mm/s"
    MS = "m/s"

    def __str__(self) -> str:
        return str(self.value)
