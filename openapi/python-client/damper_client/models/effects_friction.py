from enum import StrEnum


class EffectsFriction(StrEnum):
    COULOMB = "coulomb"
    SMOOTH = "smooth"

    def __str__(self) -> str:
        return str(self.value)
