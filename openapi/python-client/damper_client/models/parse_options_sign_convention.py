from enum import StrEnum


class ParseOptionsSignConvention(StrEnum):
    AUTO = "auto"
    COMPRESSION_NEGATIVE = "compression_negative"
    COMPRESSION_POSITIVE = "compression_positive"

    def __str__(self) -> str:
        return str(self.value)
