from enum import StrEnum


class ParseOptionsForcePositive(StrEnum):
    AUTO = "auto"
    COMPRESSION = "compression"
    EXTENSION = "extension"

    def __str__(self) -> str:
        return str(self.value)
