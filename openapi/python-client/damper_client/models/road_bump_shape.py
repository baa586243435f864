from enum import StrEnum


class RoadBumpShape(StrEnum):
    COSINE = "cosine"
    HALF_SINE = "half_sine"

    def __str__(self) -> str:
        return str(self.value)
