from enum import StrEnum


class EffectsCurtainDischarge(StrEnum):
    CONSTANT = "constant"
    REYNOLDS = "reynolds"

    def __str__(self) -> str:
        return str(self.value)
