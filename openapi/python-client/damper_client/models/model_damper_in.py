from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.adjuster_settings import AdjusterSettings
    from ..models.effects import Effects
    from ..models.inline_damper_ref import InlineDamperRef
    from ..models.preset_ref import PresetRef
    from ..models.saved_damper_ref import SavedDamperRef


T = TypeVar("T", bound="ModelDamperIn")


@_attrs_define
class ModelDamperIn:
    """The model's asymmetric characteristic: a peak-velocity diagram solved at these speeds
    (sine tests of the given amplitude), as sections 2.1 and 6.5 do.

        Attributes:
            damper (InlineDamperRef | PresetRef | SavedDamperRef):
            kind (Literal['model']):  Default: 'model'.
            amplitude_m (float | Unset): Amplitude of the sine tests [m]; 0.1 mm to 0.5 m, within half the stroke. Default:
                0.013.
            effects (Effects | Unset): Which passage effects of section 4.4 are included (twin tube only), and the effects
                beyond
                the thesis (docs/physics.md 12), each off by default so that the thesis model is the default.
            settings (AdjusterSettings | Unset): The four external adjusters (section 5.2), each as its maker counts it:
                from the end its
                adjuster's ``counts_from`` names (the Cane Creek's clicks count out from full stiff, its turns
                in from the softest preload). The physics converts them (``clicks_from_closed``,
                ``turns_from_soft``).
            velocities_m_s (list[float] | Unset): Peak speeds of the diagram [m/s].
    """

    damper: InlineDamperRef | PresetRef | SavedDamperRef
    kind: Literal["model"] = "model"
    amplitude_m: float | Unset = 0.013
    effects: Effects | Unset = UNSET
    settings: AdjusterSettings | Unset = UNSET
    velocities_m_s: list[float] | Unset = UNSET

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

        kind = self.kind

        amplitude_m = self.amplitude_m

        effects: dict[str, Any] | Unset = UNSET
        if not isinstance(self.effects, Unset):
            effects = self.effects.to_dict()

        settings: dict[str, Any] | Unset = UNSET
        if not isinstance(self.settings, Unset):
            settings = self.settings.to_dict()

        velocities_m_s: list[float] | Unset = UNSET
        if not isinstance(self.velocities_m_s, Unset):
            velocities_m_s = self.velocities_m_s

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "damper": damper,
                "kind": kind,
            }
        )
        if amplitude_m is not UNSET:
            field_dict["amplitude_m"] = amplitude_m
        if effects is not UNSET:
            field_dict["effects"] = effects
        if settings is not UNSET:
            field_dict["settings"] = settings
        if velocities_m_s is not UNSET:
            field_dict["velocities_m_s"] = velocities_m_s

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.adjuster_settings import AdjusterSettings  # noqa: PLC0415
        from ..models.effects import Effects  # noqa: PLC0415
        from ..models.inline_damper_ref import InlineDamperRef  # noqa: PLC0415
        from ..models.preset_ref import PresetRef  # noqa: PLC0415
        from ..models.saved_damper_ref import SavedDamperRef  # noqa: PLC0415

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

        kind = cast(Literal["model"], d.pop("kind"))
        if kind != "model":
            raise ValueError(f"kind must match const 'model', got '{kind}'")

        amplitude_m = d.pop("amplitude_m", UNSET)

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

        velocities_m_s = cast(list[float], d.pop("velocities_m_s", UNSET))

        model_damper_in = cls(
            damper=damper,
            kind=kind,
            amplitude_m=amplitude_m,
            effects=effects,
            settings=settings,
            velocities_m_s=velocities_m_s,
        )

        return model_damper_in
