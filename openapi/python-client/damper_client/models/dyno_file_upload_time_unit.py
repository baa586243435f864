from enum import StrEnum


class DynoFileUploadTimeUnit(StrEnum):
    MS = "ms"
    S = "s"

    def __str__(self) -> str:
        return str(self.value)
