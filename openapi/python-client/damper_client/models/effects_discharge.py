from enum import StrEnum


class EffectsDischarge(StrEnum):
    CONSTANT = "constant"
    REYNOLDS = "reynolds"

    def __str__(self) -> str:
        return str(self.value)
