"""The ``damper`` console script: list and show presets, solve one configuration, run sweeps.

Units at this edge: the amplitude is given in millimetres (``--amplitude-mm``) and converted to
metres here; everything else is SI, as the parameter names say.

Exit status: 0 on success, 2 for invalid input (one line ``damper: error: <field>: <expected>
(got <value>)`` on stderr), 1 when the solve does not converge.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import sys
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

import numpy as np
from pydantic import ValidationError

from .budget import run_budget
from .errors import ConvergenceError, DamperInputError
from .motion import SineMotion
from .parameters import AdjusterSettings, DamperParameters, Effects, parse_effects
from .paths import apply_overrides, parse_value
from .presets import load_preset, preset_data, preset_names
from .results import SimulationResult
from .solver import simulate
from .sweep import SweepResult, parse_sweep_spec, run_sweep
from .tables import json_ready, write_arrays_csv

PROG = "damper"
EXIT_INVALID_INPUT = 2
EXIT_NOT_CONVERGED = 1
EXIT_OUTPUT_CLOSED = 1

# Settings field -> (flag, type, metavar, help).
_SETTING_FLAGS = {
    "ls_compression_clicks": (
        "--ls-compression-clicks",
        int,
        "N",
        "low-speed compression [clicks, as the adjuster counts]",
    ),
    "hs_compression_turns": (
        "--hs-compression-turns",
        float,
        "T",
        "high-speed compression [turns, as the adjuster counts]",
    ),
    "ls_rebound_clicks": ("--ls-rebound-clicks", int, "N", "low-speed rebound [clicks, as the adjuster counts]"),
    "hs_rebound_turns": ("--hs-rebound-turns", float, "T", "high-speed rebound [turns, as the adjuster counts]"),
}

_SOLVE_CSV_HELP = (
    "csv: the summary first, as '# key=value' comment lines (spreadsheets can skip lines starting "
    "with '#'), then a header row of the array names and one row per step (booleans as 0/1)"
)


# ---------------------------------------------------------------- parsing


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog=PROG, description="Physical damper model (monotube and twin tube).")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    commands.add_parser("presets", help="list the preset names, one a line")
    show = commands.add_parser("show", help="print a preset's parameters as JSON (the form --damper reads)")
    show.add_argument("preset", metavar="PRESET")

    solve = commands.add_parser(
        "solve",
        help="solve one configuration over a sine motion",
        description="Solve one configuration over a sine motion and print every per-step array and the summary.",
        epilog=_SOLVE_CSV_HELP,
    )
    add_configuration_options(solve)
    _add_motion_options(solve)
    solve.add_argument(
        "--format",
        choices=("json", "csv"),
        default="json",
        help="json: one object of arrays plus 'summary' (default); " + _SOLVE_CSV_HELP,
    )
    _add_output_option(solve)

    sweep = commands.add_parser(
        "sweep",
        help="solve many configurations in one batch and print one summary row each",
        description="Vary parameters by dotted path and print one summary row per configuration.",
    )
    add_configuration_options(sweep)
    sweep.add_argument(
        "--vary",
        action="append",
        required=True,
        metavar="PATH=V1,V2,...",
        help="values of one parameter path (also settings.* and effects.*); repeat for more paths",
    )
    sweep.add_argument(
        "--mode",
        choices=("grid", "one-at-a-time"),
        default="grid",
        help="grid: every combination (default); one-at-a-time: each path alone, the others at the base",
    )
    _add_motion_options(sweep)
    sweep.add_argument(
        "--format",
        choices=("csv", "json"),
        default="csv",
        help="csv: header and one row per configuration (default); json: a list of row objects",
    )
    _add_output_option(sweep)
    return parser


def add_configuration_options(parser: argparse.ArgumentParser) -> None:
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--preset", metavar="NAME", help="a preset name (see 'damper presets')")
    source.add_argument("--damper", metavar="FILE.json", help="parameters as printed by 'damper show'")
    parser.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="PATH=VALUE",
        help="override one parameter by dotted path (also settings.* and effects.*); repeatable, applied last",
    )
    for name, (flag, kind, metavar, text) in _SETTING_FLAGS.items():
        default = AdjusterSettings.model_fields[name].default
        parser.add_argument(flag, dest=name, type=kind, metavar=metavar, help=f"{text}; default {default}")
    parser.add_argument(
        "--architecture",
        choices=("monotube", "twin_tube", "through_rod", "twin_tube_base_valve"),
        help="override the architecture",
    )
    parser.add_argument(
        "--viscous",
        action=argparse.BooleanOptionalAction,
        default=True,
        help="viscous drop in the external passage (twin tube; default on)",
    )
    parser.add_argument(
        "--inertia",
        action=argparse.BooleanOptionalAction,
        default=True,
        help="fluid inertia in the external passage (twin tube; default on)",
    )
    parser.add_argument(
        "--friction",
        choices=("coulomb", "smooth"),
        default="coulomb",
        help="friction law: coulomb (the thesis; default) or smooth through zero velocity (docs/physics.md 12.6)",
    )
    parser.add_argument(
        "--discharge",
        choices=("constant", "reynolds"),
        default="constant",
        help="discharge law of bleeds and valve orifices: constant C_d (the thesis; default) or reynolds, "
        "laminar to turbulent (docs/physics.md 12.3)",
    )
    parser.add_argument(
        "--curtain-discharge",
        choices=("constant", "reynolds"),
        default="constant",
        help="discharge law of the valve curtains: constant C_Dv (the thesis; default) or reynolds, the laminar "
        "gap over the seat land at a small lift (docs/physics.md 12.3.1)",
    )
    parser.add_argument(
        "--seat-leakage",
        action=argparse.BooleanOptionalAction,
        default=False,
        help="laminar leak across each valve seat, beside the valve (docs/physics.md 12.4; default off)",
    )
    parser.add_argument(
        "--preload-spread",
        action=argparse.BooleanOptionalAction,
        default=False,
        help="the valve's seat preload spread over a range, so parts of the seat crack before others and the knee "
        "bends over a range of velocity (docs/physics.md 12.11; default off)",
    )
    parser.add_argument(
        "--valve-dynamics",
        action=argparse.BooleanOptionalAction,
        default=False,
        help="the valve's lift as a state with mass and damping, so the knee spreads over a range of velocity "
        "(docs/physics.md 12.10; default off)",
    )
    parser.add_argument(
        "--compressibility",
        action=argparse.BooleanOptionalAction,
        default=False,
        help="oil compressibility with entrained gas and chamber compliance: pressure lag and hysteresis "
        "(monotube; docs/physics.md 12.8; default off)",
    )
    parser.add_argument(
        "--cavitation",
        choices=("flag", "vapour"),
        default="flag",
        help="flag a pressure below the vapour pressure (the thesis; default) or hold the chamber at it with a "
        "vapour volume that must refill (docs/physics.md 12.9)",
    )


def _add_motion_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--frequency-hz", type=float, required=True, metavar="F", help="sine frequency [Hz]")
    parser.add_argument("--amplitude-mm", type=float, required=True, metavar="A", help="sine amplitude [mm]")
    parser.add_argument("--cycles", type=int, default=1, metavar="C", help="whole cycles (default 1)")
    parser.add_argument(
        "--steps-per-cycle", type=int, default=1000, metavar="S", help="time steps a cycle (default 1000)"
    )


def _add_output_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--output", metavar="FILE", help="write to FILE instead of stdout")


def parse_arguments(argv: list[str] | None) -> argparse.Namespace:
    """Parse the command line (argparse exits with status 2 on a usage error)."""
    return build_parser().parse_args(argv)


# ---------------------------------------------------------------- building inputs


@dataclass(frozen=True)
class Configuration:
    """The base damper (JSON form) with the settings, effects and overrides of the command line."""

    damper_data: dict[str, Any]
    settings: AdjusterSettings
    effects: Effects
    overrides: dict[str, object]


def load_damper_data(args: argparse.Namespace) -> dict[str, Any]:
    """The base damper's JSON form, from --preset or --damper."""
    if args.preset is not None:
        return preset_data(args.preset)
    path = Path(args.damper)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise DamperInputError("--damper", args.damper, f"must be a readable JSON file ({exc.strerror})") from None
    except UnicodeDecodeError:
        raise DamperInputError("--damper", args.damper, "must be a UTF-8 text file of JSON") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise DamperInputError(
            "--damper", args.damper, f"must be valid JSON (line {exc.lineno} column {exc.colno}: {exc.msg})"
        ) from None
    if not isinstance(data, dict):
        raise DamperInputError("--damper", args.damper, "must hold a JSON object, as printed by 'damper show'")
    return data


def parse_assignment(option: str, text: str) -> tuple[str, str]:
    """``PATH=VALUE`` -> (path, value text)."""
    path, equals, value = text.partition("=")
    path = path.strip()
    if not equals or not path:
        raise DamperInputError(option, text, "must be PATH=VALUE")
    return path, value


def parse_set_options(texts: list[str]) -> dict[str, object]:
    """--set PATH=VALUE ... -> path -> value (a later one wins)."""
    return {path: parse_value(value) for path, value in (parse_assignment("--set", text) for text in texts)}


def parse_vary_options(texts: list[str]) -> dict[str, list[object]]:
    """--vary PATH=V1,V2,... -> path -> values, in the order given."""
    vary: dict[str, list[object]] = {}
    for text in texts:
        path, values = parse_assignment("--vary", text)
        items = [item.strip() for item in values.split(",")]
        if not all(items):
            raise DamperInputError("--vary", text, "must be PATH=V1,V2,... with no empty value")
        if path in vary:
            raise DamperInputError("--vary", text, f"must name each path once ({path!r} given twice)")
        vary[path] = [parse_value(item) for item in items]
    return vary


def build_configuration(args: argparse.Namespace) -> Configuration:
    """Base damper, settings and effects, and the overrides (--architecture, then --set)."""
    damper_data = load_damper_data(args)
    given = {name: getattr(args, name) for name in _SETTING_FLAGS if getattr(args, name) is not None}
    settings, effects = (
        AdjusterSettings(),
        # parse_effects, so that flags that do not go together are refused naming the field.
        parse_effects(
            {
                "viscous": args.viscous,
                "inertia": args.inertia,
                "friction": args.friction,
                "discharge": args.discharge,
                "curtain_discharge": args.curtain_discharge,
                "seat_leakage": args.seat_leakage,
                "preload_spread": args.preload_spread,
                "valve_dynamics": args.valve_dynamics,
                "compressibility": args.compressibility,
                "cavitation": args.cavitation,
            }
        ),
    )
    overrides: dict[str, object] = {"architecture": args.architecture} if args.architecture else {}
    overrides.update({f"settings.{name}": value for name, value in given.items()})
    overrides.update(parse_set_options(args.set))
    return Configuration(damper_data, settings, effects, overrides)


def build_motion(args: argparse.Namespace) -> SineMotion:
    """The sine motion of the command line (amplitude mm -> m)."""
    try:
        return SineMotion(
            amplitude_m=args.amplitude_mm / 1000.0,
            frequency_hz=args.frequency_hz,
            cycles=args.cycles,
            steps_per_cycle=args.steps_per_cycle,
        )
    except ValidationError as exc:
        error = exc.errors(include_url=False)[0]
        field = ".".join(["motion", *(str(part) for part in error["loc"])])
        raise DamperInputError(field, error.get("input"), error["msg"]) from None


def build_solve_inputs(args: argparse.Namespace) -> tuple[DamperParameters, AdjusterSettings, Effects, SineMotion]:
    configuration = build_configuration(args)
    damper, settings, effects = apply_overrides(
        configuration.damper_data, configuration.settings, configuration.effects, configuration.overrides
    )
    return damper, settings, effects, build_motion(args)


# ---------------------------------------------------------------- output


@contextlib.contextmanager
def output_stream(path: str | None) -> Iterator[TextIO]:
    """stdout, or the --output file (opened only once there is something to write)."""
    if path is None:
        yield sys.stdout
        return
    try:
        stream = open(path, "w", newline="")  # noqa: SIM115 (opened apart so an unwritable path is a named input error)
    except OSError as exc:
        raise DamperInputError("--output", path, f"must be a writable file ({exc.strerror})") from None
    with stream:
        yield stream


def solve_result_data(result: SimulationResult) -> dict[str, Any]:
    """The JSON object of ``damper solve``: every per-step array (the solve's, then the
    pressure-drop budget's, docs/physics.md 15), then ``summary`` and ``pressure_budget``."""
    columns, budget = run_budget(result)
    arrays = {**result.arrays, **columns}
    data: dict[str, Any] = {name: values.tolist() for name, values in arrays.items()}
    for name, values in arrays.items():
        if values.dtype.kind == "f" and not np.all(np.isfinite(values)):
            data[name] = json_ready(data[name])
    data["summary"] = json_ready(dict(result.summary))
    data["pressure_budget"] = json_ready(budget)
    return data


def write_solve_json(result: SimulationResult, stream: TextIO) -> None:
    json.dump(solve_result_data(result), stream, allow_nan=False)
    stream.write("\n")


def write_solve_csv(result: SimulationResult, stream: TextIO) -> None:
    columns, _ = run_budget(result)
    write_arrays_csv({**result.arrays, **columns}, result.summary, stream)


def write_sweep(result: SweepResult, output_format: str, stream: TextIO) -> None:
    if output_format == "csv":
        result.to_csv(stream)
        return
    json.dump(json_ready(result.rows()), stream, indent=2, allow_nan=False)
    stream.write("\n")


# ---------------------------------------------------------------- commands


def run_presets(args: argparse.Namespace) -> None:
    for name in preset_names():
        print(name)


def run_show(args: argparse.Namespace) -> None:
    print(json.dumps(load_preset(args.preset).model_dump(mode="json"), indent=2))


def run_solve(args: argparse.Namespace) -> None:
    damper, settings, effects, motion = build_solve_inputs(args)
    result = simulate(damper, settings, motion, effects)
    with output_stream(args.output) as stream:
        if args.format == "csv":
            write_solve_csv(result, stream)
        else:
            write_solve_json(result, stream)


def run_sweep_command(args: argparse.Namespace) -> None:
    configuration = build_configuration(args)
    spec = parse_sweep_spec({"vary": parse_vary_options(args.vary), "mode": args.mode})
    # The command-line overrides become the base every configuration varies from.
    damper, settings, effects = apply_overrides(
        configuration.damper_data, configuration.settings, configuration.effects, configuration.overrides
    )
    result = run_sweep(damper.model_dump(mode="json"), settings, effects, build_motion(args), spec)
    with output_stream(args.output) as stream:
        write_sweep(result, args.format, stream)


_COMMANDS = {"presets": run_presets, "show": run_show, "solve": run_solve, "sweep": run_sweep_command}


def report_error(message: str, status: int) -> int:
    """One line on stderr (newlines folded, so scripts can rely on it) and the exit status."""
    print(f"{PROG}: error: {' '.join(message.splitlines())}", file=sys.stderr)
    return status


def main(argv: list[str] | None = None) -> int:
    """Run the ``damper`` command line; returns the exit status."""
    args = parse_arguments(argv)
    try:
        _COMMANDS[args.command](args)
    except DamperInputError as exc:
        return report_error(str(exc), EXIT_INVALID_INPUT)
    except ConvergenceError as exc:
        return report_error(str(exc), EXIT_NOT_CONVERGED)
    except BrokenPipeError:
        # The reader (``damper solve ... | head``) left early; silence the flush at exit.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_OUTPUT_CLOSED
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
