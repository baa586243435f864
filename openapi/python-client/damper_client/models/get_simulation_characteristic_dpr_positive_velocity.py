from enum import StrEnum


class GetSimulationCharacteristicDprPositiveVelocity(StrEnum):
    COMPRESSION = "compression"
    EXTENSION = "extension"

    def __str__(self) -> str:
        return str(self.value)
