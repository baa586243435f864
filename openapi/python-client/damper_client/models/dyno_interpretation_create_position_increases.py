from enum import StrEnum


class DynoInterpretationCreatePositionIncreases(StrEnum):
    AUTO = "auto"
    COMPRESSION = "compression"
    EXTENSION = "extension"

    def __str__(self) -> str:
        return str(self.value)
