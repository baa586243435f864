from enum import StrEnum


class DesignCandidateOutKind(StrEnum):
    ADJUSTERS = "adjusters"
    VALVING = "valving"

    def __str__(self) -> str:
        return str(self.value)
