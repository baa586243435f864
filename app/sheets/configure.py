"""From a setup row to a validated (damper, settings, effects): the one place a sheet meets the
physics' validation, used by the reader (to reject a sheet at once) and by the evaluation.

A damper cell names a preset (:func:`app.physics.preset_names`, matched case-insensitively) or a
saved damper, looked up by the caller's ``resolve``. Adjuster ranges, parameter constraints and
the amplitude against the stroke are checked by :mod:`app.physics` itself; its
:class:`~app.physics.DamperInputError` becomes a :class:`.errors.SheetError` at the cell whose
value it names.
"""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from app.physics import (
    AdjusterSettings,
    DamperInputError,
    DamperParameters,
    Effects,
    SineMotion,
    load_preset,
    parse_damper,
    parse_settings,
    preset_names,
)
from app.physics.parameters import check_settings
from app.physics.paths import EFFECTS_PREFIX, apply_overrides
from app.physics.travel import check_travel

from .cells import shown
from .errors import Cell, SheetError
from .layout import DAMPER, SETTING_COLUMNS
from .model import Resolver, SetupRow, SetupSheet

EXCLUDED_PATHS = ("name", "provenance")
"""Leaves of a damper that are not parameters, so not override columns."""


@dataclass(frozen=True)
class Configuration:
    """One setup row ready to pack: the validated damper, settings and effects."""

    damper: DamperParameters
    settings: AdjusterSettings
    effects: Effects


class DamperLookup:
    """Damper cell text -> the damper's JSON form (``model_dump(mode="json")``), cached by text."""

    def __init__(self, resolve: Resolver | None) -> None:
        self._resolve = resolve
        self._presets = {name.lower(): name for name in preset_names()}
        self._found: dict[str, dict[str, Any] | str] = {}  # text -> data, or the message of why not

    def data(self, name: str, cell: Cell) -> dict[str, Any]:
        """The damper ``name`` names, or :class:`.errors.SheetError` at ``cell``."""
        if name not in self._found:
            self._found[name] = self._look_up(name)
        found = self._found[name]
        if isinstance(found, str):
            raise cell.error(found)
        return found

    def _look_up(self, name: str) -> dict[str, Any] | str:
        if not name:
            return "empty cell: give a preset name or a saved damper id"
        preset = self._presets.get(name.lower())
        if preset is not None:
            return load_preset(preset).model_dump(mode="json")
        raw = self._resolve(name) if self._resolve is not None else None
        if raw is None:
            return self._unknown(name)
        try:
            return parse_damper(raw).model_dump(mode="json")
        except DamperInputError as exc:
            return f"saved damper {name!r} is not valid: {exc}"

    def _unknown(self, name: str) -> str:
        presets = ", ".join(preset_names())
        wanted = name.lower()
        close = [p for p in self._presets if wanted in p] or difflib.get_close_matches(
            wanted, list(self._presets), n=1, cutoff=0.5
        )
        hint = f"; did you mean {self._presets[close[0]]!r}?" if close else ""
        if self._resolve is None:
            return f"unknown preset {name!r} (presets: {presets}; saved damper ids need the service's look-up){hint}"
        return f"unknown damper {name!r}: neither a preset ({presets}) nor a saved damper id{hint}"


def override_leaves(damper_data: Mapping[str, Any]) -> dict[str, object]:
    """Every path an override column may name, with its current value: the damper's parameter
    leaves (not ``name`` or ``provenance``), then ``effects.*``."""
    leaves: dict[str, object] = {}

    def walk(node: object, prefix: str) -> None:
        if isinstance(node, Mapping):
            for key, child in node.items():
                walk(child, f"{prefix}{key}.")
        elif isinstance(node, list):
            for index, child in enumerate(node):
                walk(child, f"{prefix}{index}.")
        else:
            leaves[prefix.rstrip(".")] = node

    for key, value in damper_data.items():
        if key not in EXCLUDED_PATHS:
            walk(value, f"{key}.")
    for key, value in Effects().model_dump().items():
        leaves[EFFECTS_PREFIX + key] = value
    return leaves


def configure_row(sheet: SetupSheet, row: SetupRow, lookup: DamperLookup) -> Configuration:
    """Validate one row through :mod:`app.physics` (raises :class:`.errors.SheetError`)."""
    data = lookup.data(row.damper, sheet.cell(row.row, DAMPER))
    try:
        settings = parse_settings(row.settings)
        damper, settings, effects = apply_overrides(data, settings, Effects(), row.overrides)
        check_settings(damper, settings)
    except DamperInputError as exc:
        raise _located(exc, sheet, row) from None
    probe = SineMotion(amplitude_m=sheet.options.amplitude_m, frequency_hz=1.0, steps_per_cycle=8)
    try:
        check_travel(damper, probe.sample())
    except DamperInputError:
        key = "stroke_m" if "stroke_m" in row.overrides else DAMPER
        raise sheet.cell(row.row, key).error(
            f"the amplitude_mm option ({sheet.options.amplitude_mm:g} mm) exceeds half the stroke of this damper "
            f"({damper.stroke_m * 500:g} mm)"
        ) from None
    return Configuration(damper, settings, effects)


def _located(exc: DamperInputError, sheet: SetupSheet, row: SetupRow) -> SheetError:
    """The :class:`SheetError` at the cell whose value ``exc`` is about."""
    field = exc.field
    setting = field.removeprefix("settings.")
    if setting in SETTING_COLUMNS:
        return sheet.cell(row.row, setting).error(f"{exc.constraint} (got {shown(exc.value)})")
    if field in row.overrides:
        return sheet.cell(row.row, field).error(f"{exc.constraint} (got {shown(exc.value)})")
    # A constraint between parameters (rod smaller than piston ...): the damper as a whole.
    return sheet.cell(row.row, DAMPER).error(
        f"damper {row.damper!r} with this row's overrides: {field}: {exc.constraint} (got {shown(exc.value)})"
    )
