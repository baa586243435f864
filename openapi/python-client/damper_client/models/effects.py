from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.effects_cavitation import EffectsCavitation
from ..models.effects_curtain_discharge import EffectsCurtainDischarge
from ..models.effects_discharge import EffectsDischarge
from ..models.effects_friction import EffectsFriction
from ..types import UNSET, Unset

T = TypeVar("T", bound="Effects")


@_attrs_define
class Effects:
    """Which passage effects of section 4.4 are included (twin tube only), and the effects beyond
    the thesis (docs/physics.md 12), each off by default so that the thesis model is the default.

        Attributes:
            cavitation (EffectsCavitation | Unset): 'flag' (the thesis): a node below the vapour pressure is flagged only.
                'vapour' (docs/physics.md 12.9): a monotube's rebound chamber holds the vapour pressure and a vapour volume
                opens instead, which the flow must refill before pressure builds again. Default: EffectsCavitation.FLAG.
            compressibility (bool | Unset): Oil compressibility with entrained gas and chamber compliance (docs/physics.md
                12.8): the solved chamber's pressure becomes a state, so force lags velocity (hysteresis). The fluid's
                bulk_modulus_pa, entrained_gas_fraction and entrained_gas_polytropic_exponent and the damper's
                chamber_compliance_m3_pa and chamber lengths. A twin tube's two chambers both become states, each draining
                through its circuit and the passage (with its fluid inertia) and refilling through its check valve. Not yet for
                a twin_tube_base_valve damper. Default: False.
            curtain_discharge (EffectsCurtainDischarge | Unset): Discharge law of the valve curtains: 'constant' C_Dv (the
                thesis, eq 4.17) or 'reynolds' (the laminar gap law over the seat land in series with eq 4.17, s = 12 mu L Q /
                (pi D_v y^3) + Q^2 / (C_v y)^2, the circuits' seat_land_length_m; docs/physics.md 12.3.1); the bleeds and
                orifices follow discharge. Not yet with seat_leakage. Default: EffectsCurtainDischarge.CONSTANT.
            discharge (EffectsDischarge | Unset): Discharge law of the bleeds and valve orifices: 'constant' C_d (the
                thesis, eq 4.12) or 'reynolds' (laminar plus turbulent drop, C_d = (1/C_d^2 + 1/(delta^2 Re))^-1/2, the
                circuits' bleed_laminar_flow_coefficient and orifice_laminar_flow_coefficient; docs/physics.md 12.3). Default:
                EffectsDischarge.CONSTANT.
            friction (EffectsFriction | Unset): Friction law of eq 4.3: 'coulomb' (the thesis; steps by F_fc + F_fr at a
                reversal) or 'smooth' (tanh through zero velocity with an optional Stribeck peak; the damper's
                friction_velocity_m_s, friction_breakaway_ratio and friction_stribeck_velocity_m_s; docs/physics.md 12.6).
                Default: EffectsFriction.COULOMB.
            inertia (bool | Unset): Fluid inertia in the external passage (eqs 4.38-4.39). Default: True.
            preload_spread (bool | Unset): The valve's seat preload spread uniformly over F_p (1 - w) to F_p (1 + w), so
                that parts of the seat lift before others (the circuits' preload_spread w; docs/physics.md 12.11): the knee
                bends over a range of velocity instead of breaking at one crack. Default: False.
            seat_leakage (bool | Unset): A laminar leak across each valve's seat, beside the valve, G = pi D_v h^3 / (12 mu
                L) (the circuits' seat_leakage_gap_m and seat_land_length_m; docs/physics.md 12.4): the knee bends instead of
                breaking. Not yet with discharge or curtain_discharge 'reynolds'. Default: False.
            temperature (bool | Unset): Take the oil's viscosity and density and the gas charge to temperature_k
                (docs/physics.md 12.5); needs the fluid's oil data. Default: False.
            temperature_k (float | list[float] | None | Unset): Oil and gas temperature of the run [K]: one value, or one
                per time step of the motion (a series, solved in windows of nearly constant viscosity; docs/physics.md 12.5);
                with temperature on, None = the fluid's reference temperature.
            valve_dynamics (bool | Unset): The valve's lift becomes a state, m y'' + c y' + F_spring = s A_v + F_momentum
                (the circuits' valve_mass_kg and valve_damping_n_s_m; docs/physics.md 12.10): the valve lags the flow, so the
                knee spreads over a range of velocity with hysteresis. Not yet with compressibility, cavitation 'vapour' or a
                twin_tube_base_valve damper. Default: False.
            viscous (bool | Unset): Viscous pressure drop in the external passage (eq 4.44/4.45). Default: True.
    """

    cavitation: EffectsCavitation | Unset = EffectsCavitation.FLAG
    compressibility: bool | Unset = False
    curtain_discharge: EffectsCurtainDischarge | Unset = EffectsCurtainDischarge.CONSTANT
    discharge: EffectsDischarge | Unset = EffectsDischarge.CONSTANT
    friction: EffectsFriction | Unset = EffectsFriction.COULOMB
    inertia: bool | Unset = True
    preload_spread: bool | Unset = False
    seat_leakage: bool | Unset = False
    temperature: bool | Unset = False
    temperature_k: float | list[float] | None | Unset = UNSET
    valve_dynamics: bool | Unset = False
    viscous: bool | Unset = True

    def to_dict(self) -> dict[str, Any]:
        cavitation: str | Unset = UNSET
        if not isinstance(self.cavitation, Unset):
            cavitation = self.cavitation.value

        compressibility = self.compressibility

        curtain_discharge: str | Unset = UNSET
        if not isinstance(self.curtain_discharge, Unset):
            curtain_discharge = self.curtain_discharge.value

        discharge: str | Unset = UNSET
        if not isinstance(self.discharge, Unset):
            discharge = self.discharge.value

        friction: str | Unset = UNSET
        if not isinstance(self.friction, Unset):
            friction = self.friction.value

        inertia = self.inertia

        preload_spread = self.preload_spread

        seat_leakage = self.seat_leakage

        temperature = self.temperature

        temperature_k: float | list[float] | None | Unset
        if isinstance(self.temperature_k, Unset):
            temperature_k = UNSET
        elif isinstance(self.temperature_k, list):
            temperature_k = self.temperature_k

        else:
            temperature_k = self.temperature_k

        valve_dynamics = self.valve_dynamics

        viscous = self.viscous

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if cavitation is not UNSET:
            field_dict["cavitation"] = cavitation
        if compressibility is not UNSET:
            field_dict["compressibility"] = compressibility
        if curtain_discharge is not UNSET:
            field_dict["curtain_discharge"] = curtain_discharge
        if discharge is not UNSET:
            field_dict["discharge"] = discharge
        if friction is not UNSET:
            field_dict["friction"] = friction
        if inertia is not UNSET:
            field_dict["inertia"] = inertia
        if preload_spread is not UNSET:
            field_dict["preload_spread"] = preload_spread
        if seat_leakage is not UNSET:
            field_dict["seat_leakage"] = seat_leakage
        if temperature is not UNSET:
            field_dict["temperature"] = temperature
        if temperature_k is not UNSET:
            field_dict["temperature_k"] = temperature_k
        if valve_dynamics is not UNSET:
            field_dict["valve_dynamics"] = valve_dynamics
        if viscous is not UNSET:
            field_dict["viscous"] = viscous

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        _cavitation = d.pop("cavitation", UNSET)
        cavitation: EffectsCavitation | Unset
        if isinstance(_cavitation, Unset):
            cavitation = UNSET
        else:
            cavitation = EffectsCavitation(_cavitation)

        compressibility = d.pop("compressibility", UNSET)

        _curtain_discharge = d.pop("curtain_discharge", UNSET)
        curtain_discharge: EffectsCurtainDischarge | Unset
        if isinstance(_curtain_discharge, Unset):
            curtain_discharge = UNSET
        else:
            curtain_discharge = EffectsCurtainDischarge(_curtain_discharge)

        _discharge = d.pop("discharge", UNSET)
        discharge: EffectsDischarge | Unset
        if isinstance(_discharge, Unset):
            discharge = UNSET
        else:
            discharge = EffectsDischarge(_discharge)

        _friction = d.pop("friction", UNSET)
        friction: EffectsFriction | Unset
        if isinstance(_friction, Unset):
            friction = UNSET
        else:
            friction = EffectsFriction(_friction)

        inertia = d.pop("inertia", UNSET)

        preload_spread = d.pop("preload_spread", UNSET)

        seat_leakage = d.pop("seat_leakage", UNSET)

        temperature = d.pop("temperature", UNSET)

        def _parse_temperature_k(data: object) -> float | list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                temperature_k_type_1 = cast(list[float], data)

                return temperature_k_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | list[float] | None | Unset, data)

        temperature_k = _parse_temperature_k(d.pop("temperature_k", UNSET))

        valve_dynamics = d.pop("valve_dynamics", UNSET)

        viscous = d.pop("viscous", UNSET)

        effects = cls(
            cavitation=cavitation,
            compressibility=compressibility,
            curtain_discharge=curtain_discharge,
            discharge=discharge,
            friction=friction,
            inertia=inertia,
            preload_spread=preload_spread,
            seat_leakage=seat_leakage,
            temperature=temperature,
            temperature_k=temperature_k,
            valve_dynamics=valve_dynamics,
            viscous=viscous,
        )

        return effects
