"""Parameter sweeps: many configurations of one damper over one motion, solved as one batch.

Each configuration is a set of overrides by dotted path (see :mod:`.paths`); every configuration
is validated and packed first, then the rows go in chunks to the compiled, parallel ``solve_rows``.
"""

from __future__ import annotations

import itertools
import json
import math
import os
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Annotated, Any, Final, Literal, TextIO

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from . import kernel
from .arrays import FloatArray
from .errors import ConvergenceError, DamperInputError
from .motion import MotionArrays, SineMotion
from .packing import ROW_SIZE, pack_base, pack_settings
from .parameters import AdjusterSettings, DamperParameters, Effects, SolverOptions
from .paths import apply_damper_overrides, apply_setting_overrides, check_path, known_paths, split_overrides
from .results import Summary, summary_from_row
from .solver import Monitor, check_travel, solve_rows
from .tables import write_rows_csv

GRID: Final = "grid"
ONE_AT_A_TIME: Final = "one-at-a-time"


class SweepSpec(BaseModel):
    """What to vary: ``vary`` maps a dotted path to its values (order kept).

    ``grid``: every combination (cartesian product, first path slowest). ``one-at-a-time``: each
    value of each path in turn, every other path left at the base value.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    vary: Annotated[dict[str, Annotated[list[Any], Field(min_length=1)]], Field(min_length=1)]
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
        combinations: Iterator[tuple[Any, ...]] = itertools.product(*spec.vary.values())
        if indices is not None:
            combinations = itertools.islice(combinations, *indices.indices(configuration_count(spec)))
        return [dict(zip(paths, combination, strict=True)) for combination in combinations]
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
    summaries: list[Summary]
    solve_time_s: float

    def rows(self) -> list[dict[str, object]]:
        """Per configuration: the varied paths (None where left at the base value), then the summary."""
        return [
            {**{path: overrides.get(path) for path in self.paths}, **summary}
            for overrides, summary in zip(self.configurations, self.summaries, strict=True)
        ]

    def to_csv(self, file: TextIO | str | os.PathLike[str]) -> None:
        """Write a header and one line per configuration (None as empty, booleans as 0/1)."""
        if isinstance(file, (str, os.PathLike)):
            with open(file, "w", newline="") as stream:
                self.to_csv(stream)
            return
        write_rows_csv(self.rows(), file)


SWEEP_CHUNK_STEP_SOLVES = 250_000
"""Step-solves of one chunk of configurations between two calls of a sweep's monitor [-]: ~50 ms
of one core (bench/physics.py e: 1.3 s of CPU for the 10,000 x 500 sweep), while a chunk's
launch costs ~0.1 ms."""

PACKING_COST_STEP_SOLVES = 100
"""Validating and packing one configuration takes about as long as this many step-solves [-]
(bench/physics.py (b): ~25 us against ~0.2 us); weighs packing against solving in the fraction
a sweep's monitor is given."""

PACK_MONITOR_CONFIGURATIONS = 2000
"""Configurations packed between two calls of a sweep's monitor [-] (~50 ms)."""


def run_sweep(
    damper_data: dict[str, Any],
    settings: AdjusterSettings,
    effects: Effects,
    motion: SineMotion,
    spec: SweepSpec,
    options: SolverOptions | None = None,
    *,
    max_configurations: int = 100_000,
    indices: slice | None = None,
    monitor: Monitor | None = None,
) -> SweepResult:
    """Solve every configuration of ``spec`` over ``motion`` in one batched compiled solve.

    Every configuration is validated and packed before any is solved; the rows are then solved in
    chunks of about SWEEP_CHUNK_STEP_SOLVES step-solves. A configuration's summary is the same bits
    whatever the chunking, the thread count or the configurations beside it, and equals
    :func:`.solver.simulate` of it alone.

    Parameters
    ----------
    damper_data : dict
        The JSON form of the base damper (``DamperParameters.model_dump(mode="json")``, SI fields).
    settings : AdjusterSettings
        The base for ``settings.*`` paths [clicks out, turns in].
    effects : Effects
        The base for ``effects.*`` paths.
    motion : SineMotion
        The sine every configuration runs: amplitude [m], frequency [Hz].
    spec : SweepSpec
        The values of each dotted path to vary, and the mode (grid or one at a time).
    options : SolverOptions, optional
        Tolerances [-] and iteration limit [-] of every step (eqs 4.50-4.51).
    max_configurations : int, default 100_000
        Most configurations [-] the spec may give; more are refused before any is built.
    indices : slice, optional
        Only these configurations of the sweep's order (a worker's chunk); their summaries are
        those of the whole sweep.
    monitor : callable, optional
        Called with the fraction done [-] in [0, 1] (packing weighed as PACKING_COST_STEP_SOLVES
        step-solves a configuration) every PACK_MONITOR_CONFIGURATIONS configurations packed and
        after every chunk solved, ending with 1.0; whatever it raises stops the sweep and
        propagates unchanged.

    Returns
    -------
    SweepResult
        The varied paths, each configuration's overrides and its summary (peak forces without the
        static gas force [N], knee velocities [m/s], energy per cycle [J] ...), and the wall time
        of the batched solve [s].

    Raises
    ------
    DamperInputError
        Unknown paths or too many configurations name the path / ``sweep.vary``; a configuration
        that fails validation names it as ``configuration i: <field>``.
    ConvergenceError
        From the solve, naming the configuration's index among this call's configurations.

    Examples
    --------
    The compression high-speed adjuster at 0, 2 and 4 turns over the test of thesis section 6.2
    (3.2 Hz, 13 mm), and the peak compression force of each [N]:

    >>> from app.physics import AdjusterSettings, Effects, SineMotion, preset_data
    >>> spec = parse_sweep_spec({"vary": {"settings.hs_compression_turns": [0.0, 2.0, 4.0]}})
    >>> sine = SineMotion(amplitude_m=0.013, frequency_hz=3.2)
    >>> result = run_sweep(preset_data("cane-creek-double-barrel"), AdjusterSettings(), Effects(), sine, spec)
    >>> print(", ".join(f"{s['peak_compression_force_n']:.1f}" for s in result.summaries))
    236.7, 370.2, 507.7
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
    n_cfg, n_steps = len(configurations), arrays.steps
    pack_cost = PACKING_COST_STEP_SOLVES * n_cfg
    total_cost = max(pack_cost + n_cfg * n_steps, 1)
    pack_monitor: Monitor | None = (
        None if monitor is None else (lambda fraction: monitor(fraction * pack_cost / total_cost))
    )
    rows = pack_configurations(
        damper_data, settings, effects, configurations, arrays, first_index=first, monitor=pack_monitor
    )
    chunk = max(1, SWEEP_CHUNK_STEP_SOLVES // max(n_steps, 1))
    summary = np.empty((n_cfg, kernel.N_SUM))
    solve_time_s = 0.0
    for a in range(0, n_cfg, chunk):
        b = min(a + chunk, n_cfg)
        try:
            solution = solve_rows(rows[a:b], arrays, store_steps=False, options=options)
        except ConvergenceError as exc:
            raise exc.shifted(a) from None
        summary[a:b] = solution.summary
        solve_time_s += solution.solve_time_s
        if monitor is not None:
            monitor((pack_cost + b * n_steps) / total_cost)
    summaries = [summary_from_row(summary[index], rows[index], arrays, solve_time_s) for index in range(n_cfg)]
    return SweepResult(list(spec.vary), configurations, summaries, solve_time_s)


def pack_configurations(
    damper_data: dict[str, Any],
    settings: AdjusterSettings,
    effects: Effects,
    configurations: Sequence[Mapping[str, object]],
    motion: MotionArrays,
    *,
    first_index: int = 0,
    monitor: Monitor | None = None,
) -> FloatArray:
    """Validated, packed rows (N, ROW_SIZE) of every configuration (overrides by dotted path);
    an invalid one raises DamperInputError naming ``configuration i: <field>``.

    ``monitor``, when given, is called with the fraction packed [-] every
    PACK_MONITOR_CONFIGURATIONS configurations and at the end; what it raises propagates."""
    rows = np.empty((len(configurations), ROW_SIZE))
    dampers: dict[str, DamperParameters] = {}
    bases: dict[tuple[str, str], FloatArray] = {}
    for index, overrides in enumerate(configurations):
        rows[index] = _pack_configuration(
            first_index + index, damper_data, settings, effects, motion, overrides, dampers, bases
        )
        if monitor is not None and (index + 1) % PACK_MONITOR_CONFIGURATIONS == 0:
            monitor((index + 1) / len(configurations))
    if monitor is not None:
        monitor(1.0)
    return rows


def _pack_configuration(
    index: int,
    damper_data: dict[str, Any],
    settings: AdjusterSettings,
    effects: Effects,
    motion: MotionArrays,
    overrides: Mapping[str, object],
    dampers: dict[str, DamperParameters],
    bases: dict[tuple[str, str], FloatArray],
) -> FloatArray:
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
