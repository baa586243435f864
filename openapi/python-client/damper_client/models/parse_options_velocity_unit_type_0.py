from enum import StrEnum


class ParseOptionsVelocityUnitType0(StrEnum):
    INS = "in/s"
    MMS = "mm/s"
    MS = "m/s"

    def __str__(self) -> str:
        return str(self.value)
