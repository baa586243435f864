from enum import StrEnum


class PassageModel(StrEnum):
    ANNULUS = "annulus"
    NONE = "none"
    THESIS = "thesis"

    def __str__(self) -> str:
        return str(self.value)
