from enum import StrEnum


class GetSimulationCharacteristicDprLengthUnit(StrEnum):
    CM = "cm"
    INCH = "inch"
    METER = "meter"
    MM = "mm"

    def __str__(self) -> str:
        return str(self.value)
