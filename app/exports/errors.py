"""Errors of the exports.

ExportError              a characteristic that cannot be exported as asked: names the field,
│                        the value and what was expected
└── ExportLimitExceeded  the work asked for is beyond a bound of :class:`~.ExportLimits`,
                         named in ``limit``
"""

from __future__ import annotations


class ExportError(ValueError):
    """Input an export cannot take.

    Attributes
    ----------
    field : str
        What is wrong: an option (``--velocities-m-s``) or a stored field (``motion.kind``).
    value : object
        The value that was given.
    constraint : str
        What was expected, in words.
    """

    def __init__(self, field: str, value: object, constraint: str) -> None:
        self.field = field
        self.value = value
        self.constraint = constraint
        super().__init__(f"{field}: {constraint} (got {value!r})")


class ExportLimitExceeded(ExportError):
    """Work beyond a bound, checked before any solve; ``limit`` names the bound, ``maximum`` its value."""

    def __init__(self, field: str, value: int, limit: str, maximum: int, what: str) -> None:
        self.limit = limit
        self.maximum = maximum
        super().__init__(field, value, f"{what}; at most {maximum} ({limit})")
