"""Names of the numpy array types the physics passes around (for annotations only).

Every physical array is float64 (SI values); work-item indices are int64; per-step flags are bool.
An array whose dtype depends on the column (a result's per-step outputs mix the three) is an
``AnyArray``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]
AnyArray = npt.NDArray[Any]

__all__ = ["AnyArray", "BoolArray", "FloatArray", "IntArray"]
