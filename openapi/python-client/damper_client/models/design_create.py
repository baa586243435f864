from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.adjuster_search import AdjusterSearch
    from ..models.adjuster_settings import AdjusterSettings
    from ..models.design_create_valving import DesignCreateValving
    from ..models.effects import Effects
    from ..models.inline_damper_ref import InlineDamperRef
    from ..models.preset_ref import PresetRef
    from ..models.saved_damper_ref import SavedDamperRef
    from ..models.solver_options import SolverOptions
    from ..models.target import Target


T = TypeVar("T", bound="DesignCreate")


@_attrs_define
class DesignCreate:
    """
    Attributes:
        damper (InlineDamperRef | PresetRef | SavedDamperRef):
        target (Target): Points per direction: compression forces > 0, rebound forces < 0 (speeds are positive).
        adjusters (AdjusterSearch | None | Unset): Search the adjuster grid (null: do not).
        effects (Effects | Unset): Which passage effects of section 4.4 are included (twin tube only), and the effects
            beyond
            the thesis (docs/physics.md 12), each off by default so that the thesis model is the default.
        settings (AdjusterSettings | Unset): The four external adjusters (section 5.2), each as its maker counts it:
            from the end its
            adjuster's ``counts_from`` names (the Cane Creek's clicks count out from full stiff, its turns
            in from the softest preload). The physics converts them (``clicks_from_closed``,
            ``turns_from_soft``).
        solver (SolverOptions | Unset): Convergence criteria of eqs 4.50-4.51 and the iteration cap.

            ``step_tolerance`` (epsilon, eq 4.50) is relative to the unknown itself and counts only once the
            bracket around the root has closed to the same width; ``residual_tolerance`` (delta, eq 4.51) is
            relative to the flow the piston displaces (plus the passage flow carried over by inertia).
            Deviation: eq 4.51 tests the change of the residual between iterations; here the residual itself
            must fall below delta, because a stalled iteration would otherwise pass.
        top (int | Unset): Candidates kept [-]. Default: 10.
        valving (DesignCreateValving | Unset): Valving parameters to optimise: dotted path -> bounds.
    """

    damper: InlineDamperRef | PresetRef | SavedDamperRef
    target: Target
    adjusters: AdjusterSearch | None | Unset = UNSET
    effects: Effects | Unset = UNSET
    settings: AdjusterSettings | Unset = UNSET
    solver: SolverOptions | Unset = UNSET
    top: int | Unset = 10
    valving: DesignCreateValving | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.adjuster_search import AdjusterSearch  # noqa: PLC0415
        from ..models.preset_ref import PresetRef  # noqa: PLC0415
        from ..models.saved_damper_ref import SavedDamperRef  # noqa: PLC0415

        damper: dict[str, Any]
        if isinstance(self.damper, PresetRef):
            damper = self.damper.to_dict()
        elif isinstance(self.damper, SavedDamperRef):
            damper = self.damper.to_dict()
        else:
            damper = self.damper.to_dict()

        target = self.target.to_dict()

        adjusters: dict[str, Any] | None | Unset
        if isinstance(self.adjusters, Unset):
            adjusters = UNSET
        elif isinstance(self.adjusters, AdjusterSearch):
            adjusters = self.adjusters.to_dict()
        else:
            adjusters = self.adjusters

        effects: dict[str, Any] | Unset = UNSET
        if not isinstance(self.effects, Unset):
            effects = self.effects.to_dict()

        settings: dict[str, Any] | Unset = UNSET
        if not isinstance(self.settings, Unset):
            settings = self.settings.to_dict()

        solver: dict[str, Any] | Unset = UNSET
        if not isinstance(self.solver, Unset):
            solver = self.solver.to_dict()

        top = self.top

        valving: dict[str, Any] | Unset = UNSET
        if not isinstance(self.valving, Unset):
            valving = self.valving.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "damper": damper,
                "target": target,
            }
        )
        if adjusters is not UNSET:
            field_dict["adjusters"] = adjusters
        if effects is not UNSET:
            field_dict["effects"] = effects
        if settings is not UNSET:
            field_dict["settings"] = settings
        if solver is not UNSET:
            field_dict["solver"] = solver
        if top is not UNSET:
            field_dict["top"] = top
        if valving is not UNSET:
            field_dict["valving"] = valving

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.adjuster_search import AdjusterSearch  # noqa: PLC0415
        from ..models.adjuster_settings import AdjusterSettings  # noqa: PLC0415
        from ..models.design_create_valving import DesignCreateValving  # noqa: PLC0415
        from ..models.effects import Effects  # noqa: PLC0415
        from ..models.inline_damper_ref import InlineDamperRef  # noqa: PLC0415
        from ..models.preset_ref import PresetRef  # noqa: PLC0415
        from ..models.saved_damper_ref import SavedDamperRef  # noqa: PLC0415
        from ..models.solver_options import SolverOptions  # noqa: PLC0415
        from ..models.target import Target  # noqa: PLC0415

        d = dict(src_dict)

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

        target = Target.from_dict(d.pop("target"))

        def _parse_adjusters(data: object) -> AdjusterSearch | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                adjusters_type_0 = AdjusterSearch.from_dict(data)

                return adjusters_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AdjusterSearch | None | Unset, data)

        adjusters = _parse_adjusters(d.pop("adjusters", UNSET))

        _effects = d.pop("effects", UNSET)
        effects: Effects | Unset
        if isinstance(_effects, Unset):
            effects = UNSET
        else:
            effects = Effects.from_dict(_effects)

        _settings = d.pop("settings", UNSET)
        settings: AdjusterSettings | Unset
        if isinstance(_settings, Unset):
            settings = UNSET
        else:
            settings = AdjusterSettings.from_dict(_settings)

        _solver = d.pop("solver", UNSET)
        solver: SolverOptions | Unset
        if isinstance(_solver, Unset):
            solver = UNSET
        else:
            solver = SolverOptions.from_dict(_solver)

        top = d.pop("top", UNSET)

        _valving = d.pop("valving", UNSET)
        valving: DesignCreateValving | Unset
        if isinstance(_valving, Unset):
            valving = UNSET
        else:
            valving = DesignCreateValving.from_dict(_valving)

        design_create = cls(
            damper=damper,
            target=target,
            adjusters=adjusters,
            effects=effects,
            settings=settings,
            solver=solver,
            top=top,
            valving=valving,
        )

        return design_create
