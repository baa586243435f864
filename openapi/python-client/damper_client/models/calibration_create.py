from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.calibration_case_in import CalibrationCaseIn
    from ..models.calibration_create_parameters import CalibrationCreateParameters
    from ..models.effects import Effects
    from ..models.inline_damper_ref import InlineDamperRef
    from ..models.preset_ref import PresetRef
    from ..models.saved_damper_ref import SavedDamperRef
    from ..models.solver_options import SolverOptions


T = TypeVar("T", bound="CalibrationCreate")


@_attrs_define
class CalibrationCreate:
    """
    Attributes:
        cases (list[CalibrationCaseIn]):
        damper (InlineDamperRef | PresetRef | SavedDamperRef):
        parameters (CalibrationCreateParameters): Dotted path -> bounds.
        effects (Effects | Unset): Which passage effects of section 4.4 are included (twin tube only), and the effects
            beyond
            the thesis (docs/physics.md 12), each off by default so that the thesis model is the default.
        save_as_new_version (bool | Unset): Save the fitted damper as a new version of a saved damper. Default: True.
        solver (SolverOptions | Unset): Convergence criteria of eqs 4.50-4.51 and the iteration cap.

            ``step_tolerance`` (epsilon, eq 4.50) is relative to the unknown itself and counts only once the
            bracket around the root has closed to the same width; ``residual_tolerance`` (delta, eq 4.51) is
            relative to the flow the piston displaces (plus the passage flow carried over by inertia).
            Deviation: eq 4.51 tests the change of the residual between iterations; here the residual itself
            must fall below delta, because a stalled iteration would otherwise pass.
    """

    cases: list[CalibrationCaseIn]
    damper: InlineDamperRef | PresetRef | SavedDamperRef
    parameters: CalibrationCreateParameters
    effects: Effects | Unset = UNSET
    save_as_new_version: bool | Unset = True
    solver: SolverOptions | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.preset_ref import PresetRef  # noqa: PLC0415
        from ..models.saved_damper_ref import SavedDamperRef  # noqa: PLC0415

        cases = []
        for cases_item_data in self.cases:
            cases_item = cases_item_data.to_dict()
            cases.append(cases_item)

        damper: dict[str, Any]
        if isinstance(self.damper, PresetRef):
            damper = self.damper.to_dict()
        elif isinstance(self.damper, SavedDamperRef):
            damper = self.damper.to_dict()
        else:
            damper = self.damper.to_dict()

        parameters = self.parameters.to_dict()

        effects: dict[str, Any] | Unset = UNSET
        if not isinstance(self.effects, Unset):
            effects = self.effects.to_dict()

        save_as_new_version = self.save_as_new_version

        solver: dict[str, Any] | Unset = UNSET
        if not isinstance(self.solver, Unset):
            solver = self.solver.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "cases": cases,
                "damper": damper,
                "parameters": parameters,
            }
        )
        if effects is not UNSET:
            field_dict["effects"] = effects
        if save_as_new_version is not UNSET:
            field_dict["save_as_new_version"] = save_as_new_version
        if solver is not UNSET:
            field_dict["solver"] = solver

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.calibration_case_in import CalibrationCaseIn  # noqa: PLC0415
        from ..models.calibration_create_parameters import CalibrationCreateParameters  # noqa: PLC0415
        from ..models.effects import Effects  # noqa: PLC0415
        from ..models.inline_damper_ref import InlineDamperRef  # noqa: PLC0415
        from ..models.preset_ref import PresetRef  # noqa: PLC0415
        from ..models.saved_damper_ref import SavedDamperRef  # noqa: PLC0415
        from ..models.solver_options import SolverOptions  # noqa: PLC0415

        d = dict(src_dict)
        cases = []
        _cases = d.pop("cases")
        for cases_item_data in _cases:
            cases_item = CalibrationCaseIn.from_dict(cases_item_data)

            cases.append(cases_item)

        def _parse_damper(data: object) -> InlineDamperRef | PresetRef | SavedDamperRef:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                damper_type_0 = PresetRef.from_dict(data)

                return damper_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                damper_type_1 = SavedDamperRef.from_dict(data)

                return damper_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            damper_type_2 = InlineDamperRef.from_dict(data)

            return damper_type_2

        damper = _parse_damper(d.pop("damper"))

        parameters = CalibrationCreateParameters.from_dict(d.pop("parameters"))

        _effects = d.pop("effects", UNSET)
        effects: Effects | Unset
        if isinstance(_effects, Unset):
            effects = UNSET
        else:
            effects = Effects.from_dict(_effects)

        save_as_new_version = d.pop("save_as_new_version", UNSET)

        _solver = d.pop("solver", UNSET)
        solver: SolverOptions | Unset
        if isinstance(_solver, Unset):
            solver = UNSET
        else:
            solver = SolverOptions.from_dict(_solver)

        calibration_create = cls(
            cases=cases,
            damper=damper,
            parameters=parameters,
            effects=effects,
            save_as_new_version=save_as_new_version,
            solver=solver,
        )

        return calibration_create
