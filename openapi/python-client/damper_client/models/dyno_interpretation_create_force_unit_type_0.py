from enum import StrEnum


class DynoInterpretationCreateForceUnitType0(StrEnum):
    KGF = "kgf"
    KN = "kN"
    LBF = "lbf"
    N = "N"

    def __str__(self) -> str:
        return str(self.value)
