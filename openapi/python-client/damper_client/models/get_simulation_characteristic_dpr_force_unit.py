from enum import StrEnum


class GetSimulationCharacteristicDprForceUnit(StrEnum):
    KG_FORCE = "kg_force"
    KNEWTON = "knewton"
    NEWTON = "newton"
    POUND_FORCE = "pound_force"

    def __str__(self) -> str:
        return str(self.value)
