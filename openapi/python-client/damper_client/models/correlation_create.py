from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.adjuster_settings import AdjusterSettings
    from ..models.effects import Effects
    from ..models.inline_damper_ref import InlineDamperRef
    from ..models.preset_ref import PresetRef
    from ..models.saved_damper_ref import SavedDamperRef
    from ..models.solver_options import SolverOptions


T = TypeVar("T", bound="CorrelationCreate")


@_attrs_define
class CorrelationCreate:
    """
    Attributes:
        damper (InlineDamperRef | PresetRef | SavedDamperRef):
        dyno_file_id (str):
        effects (Effects | Unset): Which passage effects of section 4.4 are included (twin tube only), and the effects
            beyond
            the thesis (docs/physics.md 12), each off by default so that the thesis model is the default.
        segment (int | None | Unset): Only this test segment of a multi-speed file [-].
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
        table_amplitude_m (float | Unset): Force-velocity tables only: amplitude of the model's sine test at each point
            [m] (half the dyno's stroke; the frequency follows from the point's peak speed). Default: 0.0125.
        table_setting (None | str | Unset): Force-velocity tables only: the label of the setting to correlate, as the
            upload's detected.table.settings lists it; required when the table holds more than one.
        table_static_force_n (float | Unset): Force-velocity tables only: the static (gas) force the table's forces
            include [N], taken off before comparing; 0 (default): the table is net of it. Default: 0.0.
    """

    damper: InlineDamperRef | PresetRef | SavedDamperRef
    dyno_file_id: str
    effects: Effects | Unset = UNSET
    segment: int | None | Unset = UNSET
    settings: AdjusterSettings | Unset = UNSET
    solver: SolverOptions | Unset = UNSET
    table_amplitude_m: float | Unset = 0.0125
    table_setting: None | str | Unset = UNSET
    table_static_force_n: float | Unset = 0.0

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

        dyno_file_id = self.dyno_file_id

        effects: dict[str, Any] | Unset = UNSET
        if not isinstance(self.effects, Unset):
            effects = self.effects.to_dict()

        segment: int | None | Unset
        if isinstance(self.segment, Unset):
            segment = UNSET
        else:
            segment = self.segment

        settings: dict[str, Any] | Unset = UNSET
        if not isinstance(self.settings, Unset):
            settings = self.settings.to_dict()

        solver: dict[str, Any] | Unset = UNSET
        if not isinstance(self.solver, Unset):
            solver = self.solver.to_dict()

        table_amplitude_m = self.table_amplitude_m

        table_setting: None | str | Unset
        if isinstance(self.table_setting, Unset):
            table_setting = UNSET
        else:
            table_setting = self.table_setting

        table_static_force_n = self.table_static_force_n

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "damper": damper,
                "dyno_file_id": dyno_file_id,
            }
        )
        if effects is not UNSET:
            field_dict["effects"] = effects
        if segment is not UNSET:
            field_dict["segment"] = segment
        if settings is not UNSET:
            field_dict["settings"] = settings
        if solver is not UNSET:
            field_dict["solver"] = solver
        if table_amplitude_m is not UNSET:
            field_dict["table_amplitude_m"] = table_amplitude_m
        if table_setting is not UNSET:
            field_dict["table_setting"] = table_setting
        if table_static_force_n is not UNSET:
            field_dict["table_static_force_n"] = table_static_force_n

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.adjuster_settings import AdjusterSettings  # noqa: PLC0415
        from ..models.effects import Effects  # noqa: PLC0415
        from ..models.inline_damper_ref import InlineDamperRef  # noqa: PLC0415
        from ..models.preset_ref import PresetRef  # noqa: PLC0415
        from ..models.saved_damper_ref import SavedDamperRef  # noqa: PLC0415
        from ..models.solver_options import SolverOptions  # noqa: PLC0415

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

        dyno_file_id = d.pop("dyno_file_id")

        _effects = d.pop("effects", UNSET)
        effects: Effects | Unset
        if isinstance(_effects, Unset):
            effects = UNSET
        else:
            effects = Effects.from_dict(_effects)

        def _parse_segment(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        segment = _parse_segment(d.pop("segment", UNSET))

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

        table_amplitude_m = d.pop("table_amplitude_m", UNSET)

        def _parse_table_setting(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        table_setting = _parse_table_setting(d.pop("table_setting", UNSET))

        table_static_force_n = d.pop("table_static_force_n", UNSET)

        correlation_create = cls(
            damper=damper,
            dyno_file_id=dyno_file_id,
            effects=effects,
            segment=segment,
            settings=settings,
            solver=solver,
            table_amplitude_m=table_amplitude_m,
            table_setting=table_setting,
            table_static_force_n=table_static_force_n,
        )

        return correlation_create
