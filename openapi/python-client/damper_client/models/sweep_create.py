from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..models.sweep_create_mode import SweepCreateMode
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.adjuster_settings import AdjusterSettings
    from ..models.effects import Effects
    from ..models.inline_damper_ref import InlineDamperRef
    from ..models.preset_ref import PresetRef
    from ..models.saved_damper_ref import SavedDamperRef
    from ..models.sine_motion import SineMotion
    from ..models.solver_options import SolverOptions
    from ..models.sweep_create_vary import SweepCreateVary


T = TypeVar("T", bound="SweepCreate")


@_attrs_define
class SweepCreate:
    """
    Attributes:
        damper (InlineDamperRef | PresetRef | SavedDamperRef):
        motion (SineMotion): Sinusoidal dyno test, x = A sin(2 pi f t), sampled at steps_per_cycle points a cycle.
        vary (SweepCreateVary): Dotted path -> values to sweep (at least one each).
        effects (Effects | Unset): Which passage effects of section 4.4 are included (twin tube only), and the effects
            beyond
            the thesis (docs/physics.md 12), each off by default so that the thesis model is the default.
        mode (SweepCreateMode | Unset):  Default: SweepCreateMode.GRID.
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
    """

    damper: InlineDamperRef | PresetRef | SavedDamperRef
    motion: SineMotion
    vary: SweepCreateVary
    effects: Effects | Unset = UNSET
    mode: SweepCreateMode | Unset = SweepCreateMode.GRID
    settings: AdjusterSettings | Unset = UNSET
    solver: SolverOptions | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.preset_ref import PresetRef  # noqa: PLC0415
        from ..models.saved_damper_ref import SavedDamperRef  # noqa: PLC0415

        damper: dict[str, Any]
        if isinstance(self.damper, PresetRef):
            damper = self.damper.to_dict()
        elif isinstance(self.damper, SavedDamperRef):
            damper = self.damper.to_dict()
        else:
            damper = self.damper.to_dict()

        motion = self.motion.to_dict()

        vary = self.vary.to_dict()

        effects: dict[str, Any] | Unset = UNSET
        if not isinstance(self.effects, Unset):
            effects = self.effects.to_dict()

        mode: str | Unset = UNSET
        if not isinstance(self.mode, Unset):
            mode = self.mode.value

        settings: dict[str, Any] | Unset = UNSET
        if not isinstance(self.settings, Unset):
            settings = self.settings.to_dict()

        solver: dict[str, Any] | Unset = UNSET
        if not isinstance(self.solver, Unset):
            solver = self.solver.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "damper": damper,
                "motion": motion,
                "vary": vary,
            }
        )
        if effects is not UNSET:
            field_dict["effects"] = effects
        if mode is not UNSET:
            field_dict["mode"] = mode
        if settings is not UNSET:
            field_dict["settings"] = settings
        if solver is not UNSET:
            field_dict["solver"] = solver

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.adjuster_settings import AdjusterSettings  # noqa: PLC0415
        from ..models.effects import Effects  # noqa: PLC0415
        from ..models.inline_damper_ref import InlineDamperRef  # noqa: PLC0415
        from ..models.preset_ref import PresetRef  # noqa: PLC0415
        from ..models.saved_damper_ref import SavedDamperRef  # noqa: PLC0415
        from ..models.sine_motion import SineMotion  # noqa: PLC0415
        from ..models.solver_options import SolverOptions  # noqa: PLC0415
        from ..models.sweep_create_vary import SweepCreateVary  # noqa: PLC0415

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

        motion = SineMotion.from_dict(d.pop("motion"))

        vary = SweepCreateVary.from_dict(d.pop("vary"))

        _effects = d.pop("effects", UNSET)
        effects: Effects | Unset
        if isinstance(_effects, Unset):
            effects = UNSET
        else:
            effects = Effects.from_dict(_effects)

        _mode = d.pop("mode", UNSET)
        mode: SweepCreateMode | Unset
        if isinstance(_mode, Unset):
            mode = UNSET
        else:
            mode = SweepCreateMode(_mode)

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

        sweep_create = cls(
            damper=damper,
            motion=motion,
            vary=vary,
            effects=effects,
            mode=mode,
            settings=settings,
            solver=solver,
        )

        return sweep_create
