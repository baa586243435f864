from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="SolverOptions")


@_attrs_define
class SolverOptions:
    """Convergence criteria of eqs 4.50-4.51 and the iteration cap.

    ``step_tolerance`` (epsilon, eq 4.50) is relative to the unknown itself and counts only once the
    bracket around the root has closed to the same width; ``residual_tolerance`` (delta, eq 4.51) is
    relative to the flow the piston displaces (plus the passage flow carried over by inertia).
    Deviation: eq 4.51 tests the change of the residual between iterations; here the residual itself
    must fall below delta, because a stalled iteration would otherwise pass.

        Attributes:
            max_iterations (int | Unset): Newton iterations a step may take [-]; twice as many for a root decades below its
                bracket (a second, geometric pass: docs/physics.md 12.7). Default: 100.
            residual_tolerance (float | Unset): delta of eq 4.51, relative to the displaced flow [-]. Default: 1e-11.
            step_tolerance (float | Unset): epsilon of eq 4.50, relative to the unknown [-]. Default: 1e-13.
    """

    max_iterations: int | Unset = 100
    residual_tolerance: float | Unset = 1e-11
    step_tolerance: float | Unset = 1e-13

    def to_dict(self) -> dict[str, Any]:
        max_iterations = self.max_iterations

        residual_tolerance = self.residual_tolerance

        step_tolerance = self.step_tolerance

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if max_iterations is not UNSET:
            field_dict["max_iterations"] = max_iterations
        if residual_tolerance is not UNSET:
            field_dict["residual_tolerance"] = residual_tolerance
        if step_tolerance is not UNSET:
            field_dict["step_tolerance"] = step_tolerance

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        max_iterations = d.pop("max_iterations", UNSET)

        residual_tolerance = d.pop("residual_tolerance", UNSET)

        step_tolerance = d.pop("step_tolerance", UNSET)

        solver_options = cls(
            max_iterations=max_iterations,
            residual_tolerance=residual_tolerance,
            step_tolerance=step_tolerance,
        )

        return solver_options
