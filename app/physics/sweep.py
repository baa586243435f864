"""Parameter sweeps: many configurations of one damper over one motion, solved as one batch.

Each configuration is a set of overrides by dotted path (see :mod:`.paths`); every configuration
is validated and packed first, then all rows go to one compiled, parallel ``solve_rows`` call.
"""

from __future__ import annotations

import itertools
import json
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Annotated, Literal, TextIO

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from .errors import DamperInputError
from .motion import SineMotion
from .packing import ROW_SIZE, pack_base, pack_settings
from .parameters import AdjusterSettings, DamperParameters, Effects, SolverOptions
from .paths import apply_damper_overrides, apply_setting_overrides, check_path, known_paths, split_overrides
from .results import summary_from_row
from .motion import MotionArrays
from .solver import check_travel, solve_rows
from .tables import write_rows_csv

GRID = "grid"
ONE_AT_A_TIME = "one-at-a-time"


class SweepSpec(BaseModel):
    """What to vary: ``vary`` maps a dotted path to its values (order kept).

    ``grid``: every combination (cartesian product, first path slowest). ``one-at-a-time``: each
    value of each path in turn, every other path left at the base value.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    vary: Annotated[dict[str, Annotated[list, Field(min_length=1)]], Field(min_length=1)]
    mode: Literal["grid", "one-at-a-time"] = GRID


def parse_sweep_spec(data: object) -> SweepSpec:
    """Validate a sweep spec, raising :class:`DamperInputError` naming the field (``sweep.*``)."""
    try:
        return SweepSpec.model_validate(data)
    except ValidationError as exc:
        error = exc.errors(include_url=False)[0]
        field = ".".join(["sweep", *(str(part) for part in error["loc"])])
        raise DamperInputError(field, error.get("input"), error["msg"]) from None


def configuration_count(spec: SweepSpec) -> int:
    """How many configurations :func:`expand` gives, without building them."""
    sizes = [len(values) for values in spec.vary.values()]
    return math.prod(sizes) if spec.mode == GRID else sum(sizes)


def expand(spec: SweepSpec, indices: slice | None = None) -> list[dict[str, object]]:
    """The overrides (path -> value) of every configuration, in sweep order; only those of
    ``indices`` when given (a worker's chunk need not build the whole sweep)."""
    if spec.mode == GRID:
        paths = list(spec.vary)
        combinations = itertools.product(*spec.vary.values())
        if indices is not None:
            combinations = itertools.islice(combinations, *indices.indices(configuration_count(spec)))
        return [dict(zip(paths, combination)) for combination in combinations]
    every = [{path: value} for path, values in spec.vary.items() for value in values]
    return every if indices is None else every[indices]


@dataclass(frozen=True)
class SweepResult:
    """One summary per configuration.

    ``paths`` are the varied paths; ``configurations[i]`` the overrides of configuration i (in
    one-at-a-time mode only the one path it varies); ``summaries[i]`` its summary (see
    :func:`.results.summary_from_row`); ``solve_time_s`` the wall time of the batched solve [s].
    """

    paths: list[str]
    configurations: list[dict[str, object]]
    summaries: list[dict[str, object]]
    solve_time_s: float

    def rows(self) -> list[dict[str, object]]:
        """Per configuration: the varied paths (None where left at the base value), then the summary."""
        return [
            {**{path: overrides.get(path) for path in self.paths}, **summary}
            for overrides, summary in zip(self.configurations, self.summaries)
        ]

    def to_csv(self, file: TextIO | str | os.PathLike) -> None:
        """Write a header and one line per configuration (None as empty, booleans as 0/1)."""
        if isinstance(file, (str, os.PathLike)):
            with open(file, "w", newline="") as stream:
                self.to_csv(stream)
            return
        write_rows_csv(self.rows(), file)


def run_sweep(
    damper_data: dict,
    settings: AdjusterSettings,
    effects: Effects,
    motion: SineMotion,
    spec: SweepSpec,
    options: SolverOptions | None = None,
    *,
    max_configurations: int = 100_000,
    indices: slice | None = None,
) -> SweepResult:
    """Solve every configuration of ``spec`` over ``motion`` in one batched compiled solve.

    ``damper_data`` is the JSON form of the base damper; ``settings`` and ``effects`` are the base
    for ``settings.*`` and ``effects.*`` paths. Raises :class:`DamperInputError`: unknown paths or
    too many configurations name the path / ``sweep.vary``; a configuration that fails validation
    names it as ``configuration i: <field>``. Raises :class:`.errors.ConvergenceError` from the solve.
    """
    count = configuration_count(spec)
    if count > max_configurations:
        raise DamperInputError("sweep.vary", count, f"must give at most {max_configurations} configurations")
    known = known_paths(damper_data)
    for path, values in spec.vary.items():
        check_path(path, values, known)
    configurations = expand(spec, indices)
    first = range(count)[indices].start if (indices is not None and count) else 0  # a worker's chunk
    arrays = motion.sample()
    rows = pack_configurations(damper_data, settings, effects, configurations, arrays, first_index=first)
    solution = solve_rows(rows, arrays, store_steps=False, options=options)
    summaries = [
        summary_from_row(solution.summary[index], rows[index], arrays, solution.solve_time_s)
        for index in range(len(configurations))
    ]
    return SweepResult(list(spec.vary), configurations, summaries, solution.solve_time_s)


def pack_configurations(
    damper_data: dict,
    settings: AdjusterSettings,
    effects: Effects,
    configurations: list[Mapping[str, object]],
    motion: MotionArrays,
    *,
    first_index: int = 0,
) -> np.ndarray:
    """Validated, packed rows (N, ROW_SIZE) of every configuration (overrides by dotted path);
    an invalid one raises DamperInputError naming ``configuration i: <field>``."""
    rows = np.empty((len(configurations), ROW_SIZE))
    dampers: dict[str, DamperParameters] = {}
    bases: dict[tuple[str, str], np.ndarray] = {}
    for index, overrides in enumerate(configurations):
        rows[index] = _pack_configuration(first_index + index, damper_data, settings, effects, motion, overrides,
                                          dampers, bases)
    return rows


def _pack_configuration(
    index: int,
    damper_data: dict,
    settings: AdjusterSettings,
    effects: Effects,
    motion: MotionArrays,
    overrides: Mapping[str, object],
    dampers: dict[str, DamperParameters],
    bases: dict[tuple[str, str], np.ndarray],
) -> np.ndarray:
    """Validate and pack one configuration; ``dampers`` caches validated dampers by their
    damper-path overrides, since a settings-only sweep shares one damper across all rows, and
    ``bases`` their settings-independent rows by damper and effects."""
    try:
        damper_overrides, settings_overrides, effects_overrides = split_overrides(overrides)
        key = json.dumps(damper_overrides, sort_keys=True, default=repr)
        if key not in dampers:
            dampers[key] = apply_damper_overrides(damper_data, damper_overrides)
            check_travel(dampers[key], motion)
        settings, effects = apply_setting_overrides(settings, effects, settings_overrides, effects_overrides)
        base_key = (key, effects.model_dump_json())
        if base_key not in bases:
            bases[base_key] = pack_base(dampers[key], effects)
        row = bases[base_key].copy()
        pack_settings(row, dampers[key], settings)
        return row
    except DamperInputError as exc:
        raise DamperInputError(f"configuration {index}: {exc.field}", exc.value, exc.constraint) from exc
