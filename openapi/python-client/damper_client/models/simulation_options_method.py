from enum import StrEnum


class SimulationOptionsMethod(StrEnum):
    BDF = "BDF"
    DOP853 = "DOP853"
    LSODA = "LSODA"
    RADAU = "Radau"
    RK45 = "RK45"

    def __str__(self) -> str:
        return str(self.value)
