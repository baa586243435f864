"""Dotted paths into the JSON form of a damper, and overrides given by such paths.

The JSON form is ``DamperParameters.model_dump(mode="json")``. A path names one leaf of it:
``valves.compression.orifice_area_m2``, ``passage.model``, list items by index
(``valves.compression.low_speed_adjuster.areas_m2.3``). Besides the damper, an override may
address the adjuster settings (``settings.ls_compression_clicks`` ...) and the effects
(``effects.viscous``, ``effects.inertia``, ``effects.temperature``, ``effects.temperature_k`` ...).
"""

from __future__ import annotations

import copy
import difflib
import json
from collections.abc import Iterable, Mapping
from typing import Any

from .errors import DamperInputError
from .parameters import AdjusterSettings, DamperParameters, Effects, parse_damper, parse_effects, parse_settings

SETTINGS_PREFIX = "settings."
EFFECTS_PREFIX = "effects."
SETTINGS_PATHS = [SETTINGS_PREFIX + name for name in AdjusterSettings.model_fields]
EFFECTS_PATHS = [EFFECTS_PREFIX + name for name in Effects.model_fields]

_Key = str | int


def _leaf_keys(data: object, prefix: str = "") -> dict[str, tuple[_Key, ...]]:
    """Every leaf's dotted path -> the keys that reach it.

    The key tuple is kept because some keys contain dots themselves (``provenance`` is keyed by
    dotted paths), so a dotted path cannot simply be split to walk the data.
    """
    items: Iterable[tuple[_Key, object]]
    if isinstance(data, Mapping):
        items = data.items()
    elif isinstance(data, list):
        items = enumerate(data)
    else:
        return {prefix.rstrip("."): ()}
    leaves: dict[str, tuple[_Key, ...]] = {}
    for key, child in items:
        for path, keys in _leaf_keys(child, f"{prefix}{key}.").items():
            leaves[path] = (key, *keys)
    return leaves


def leaf_paths(data: Mapping[str, Any]) -> list[str]:
    """Dotted paths of every leaf (number, string, bool or null) of ``data``, in document order."""
    return list(_leaf_keys(data))


def known_paths(damper_data: Mapping[str, Any]) -> list[str]:
    """Every path an override may name: the damper's leaves, then settings.* and effects.*."""
    return leaf_paths(damper_data) + SETTINGS_PATHS + EFFECTS_PATHS


def unknown_path_error(path: str, value: object, known: list[str]) -> DamperInputError:
    """The error for a path that names no leaf, suggesting the closest known path."""
    under = [leaf for leaf in known if leaf.startswith(path + ".")]
    if under:
        # A group such as ``valves.compression``: only its leaves can take a value.
        close = difflib.get_close_matches(path, under, n=1, cutoff=0.0)
        return DamperInputError(path, value, f"is a group, not one parameter; did you mean {close[0]!r}?")
    close = difflib.get_close_matches(path, known, n=1)
    hint = f"; did you mean {close[0]!r}?" if close else ""
    return DamperInputError(path, value, f"unknown parameter path{hint}")


def check_path(path: str, value: object, known: list[str]) -> None:
    """Raise :class:`DamperInputError` (reporting ``value``) unless ``path`` is one of ``known``."""
    if path not in known:
        raise unknown_path_error(path, value, known)


def set_paths(data: dict[str, Any], values: Mapping[str, object]) -> dict[str, Any]:
    """A deep copy of ``data`` with the leaf at each dotted path replaced (no new keys)."""
    leaves = _leaf_keys(data)
    updated = copy.deepcopy(data)
    for path, value in values.items():
        if path not in leaves:
            raise unknown_path_error(path, value, list(leaves))
        *parents, last = leaves[path]
        node: Any = updated  # a dict or a list, as the keys to the leaf say
        for key in parents:
            node = node[key]
        node[last] = value
    return updated


def set_path(data: dict[str, Any], path: str, value: object) -> dict[str, Any]:
    """A deep copy of ``data`` with the leaf at the dotted ``path`` replaced by ``value``."""
    return set_paths(data, {path: value})


def parse_value(text: str) -> object:
    """A CLI value: the JSON literal it spells (number, true/false, null ...), else the raw text.

    ``NaN`` and ``Infinity`` stay text: they are JSON extensions, not values a user means.
    """
    try:
        return json.loads(text, parse_constant=_reject_constant)
    except ValueError:
        return text


def _reject_constant(name: str) -> float:
    raise ValueError(name)


def split_overrides(
    overrides: Mapping[str, object],
) -> tuple[dict[str, object], dict[str, object], dict[str, object]]:
    """Split overrides into (damper paths -> value, settings field -> value, effects field -> value).

    Settings and effects are keyed by their bare field name (``ls_compression_clicks``); an
    unknown ``settings.*`` or ``effects.*`` name raises :class:`DamperInputError`.
    """
    damper: dict[str, object] = {}
    settings: dict[str, object] = {}
    effects: dict[str, object] = {}
    for path, value in overrides.items():
        if path.startswith(SETTINGS_PREFIX):
            check_path(path, value, SETTINGS_PATHS)
            settings[path.removeprefix(SETTINGS_PREFIX)] = value
        elif path.startswith(EFFECTS_PREFIX):
            check_path(path, value, EFFECTS_PATHS)
            effects[path.removeprefix(EFFECTS_PREFIX)] = value
        else:
            damper[path] = value
    return damper, settings, effects


def apply_overrides(
    damper_data: dict[str, Any],
    settings: AdjusterSettings,
    effects: Effects,
    overrides: Mapping[str, object],
) -> tuple[DamperParameters, AdjusterSettings, Effects]:
    """Validated (damper, settings, effects) with ``overrides`` (path -> value) applied.

    Raises :class:`DamperInputError` naming the field: an unknown path (with the closest known
    one, over damper, settings and effects paths), or a value the models reject.
    """
    damper_overrides, settings_overrides, effects_overrides = split_overrides(overrides)
    damper = apply_damper_overrides(damper_data, damper_overrides)
    settings, effects = apply_setting_overrides(settings, effects, settings_overrides, effects_overrides)
    return damper, settings, effects


def apply_damper_overrides(damper_data: dict[str, Any], damper_overrides: Mapping[str, object]) -> DamperParameters:
    """The validated damper with damper-path overrides (from :func:`split_overrides`) applied."""
    known = known_paths(damper_data)
    for path, value in damper_overrides.items():
        # Suggest over every overridable path: ``ls_compression_clicks`` means settings.*.
        check_path(path, value, known)
    return parse_damper(set_paths(damper_data, damper_overrides))


def apply_setting_overrides(
    settings: AdjusterSettings,
    effects: Effects,
    settings_overrides: Mapping[str, object],
    effects_overrides: Mapping[str, object],
) -> tuple[AdjusterSettings, Effects]:
    """Validated settings and effects with overrides by bare field name applied."""
    if settings_overrides:
        settings = parse_settings({**settings.model_dump(), **settings_overrides})
    if effects_overrides:
        effects = parse_effects({**effects.model_dump(), **effects_overrides})
    return settings, effects
