"""``damper export adams|csv``: a damper's peak-velocity characteristic per setting, to a file.

The damper and its settings are given as to ``damper solve`` (--preset or --damper, --set, the four
adjuster flags, --architecture, --viscous/--inertia, --friction, --discharge); each ``--setting``
adds one curve, its settings changed from those. Units at this edge: the amplitude in millimetres;
velocities in m/s.

Exit status as ``damper solve``: 0 on success, 2 for invalid input or work beyond a bound (one line
naming the option or the bound), 1 when a solve does not converge.
"""

from __future__ import annotations

import argparse
import difflib
import os
import sys
from pathlib import Path

import numpy as np
from pydantic import ValidationError

from app.physics import AdjusterSettings, ConvergenceError, DamperInputError
from app.physics.cli import (
    EXIT_INVALID_INPUT,
    EXIT_NOT_CONVERGED,
    EXIT_OUTPUT_CLOSED,
    add_configuration_options,
    build_configuration,
    output_stream,
    report_error,
)
from app.physics.paths import apply_overrides, parse_value

from .adams import FORCE_UNITS, LENGTH_UNITS, write_dpr
from .characteristic import DEFAULT_AMPLITUDE_M, DEFAULT_STEPS_PER_CYCLE, ExportLimits, solve_characteristic
from .errors import ExportError
from .tables import write_characteristic_csv

PROG = "damper export"
DEFAULT_VELOCITY_COUNT = 20
SETTING_NAMES = tuple(AdjusterSettings.model_fields)

_FORMATS = {
    "adams": (
        (
            "an MSC Adams/Car damper property file (.dpr, TeimOrbit): [MDI_HEADER], [UNITS], one [CURVE] "
            "{ vel force } per setting"
        ),
        "give one --setting per file for Adams/Car, which takes one curve a file",
    ),
    "csv": (
        (
            "one CSV table in SI units: a setting column, then direction, velocity_m_s, force_n, amplitude_m, "
            "frequency_hz; '# key=value' lines first say what made it"
        ),
        "",
    ),
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog=PROG,
        description="Export a damper's force-velocity characteristic (peak-velocity diagram, thesis "
        "section 2.3), one curve per setting; compression positive.",
    )
    formats = parser.add_subparsers(dest="format", required=True, metavar="FORMAT")
    for name, (text, note) in _FORMATS.items():
        sub = formats.add_parser(name, help=text, description=f"Write {text}.", epilog=note or None)
        add_configuration_options(sub)
        sub.add_argument(
            "--setting",
            action="append",
            default=[],
            metavar="NAME=VALUE,...",
            help=f"one curve at these settings ({', '.join(SETTING_NAMES)}), the others as the flags above; "
            f"repeat for more curves (default: one curve at the flags' settings)",
        )
        velocities = sub.add_mutually_exclusive_group(required=True)
        velocities.add_argument("--velocities-m-s", metavar="V1,V2,...", help="peak velocities of the tests [m/s]")
        velocities.add_argument(
            "--max-velocity-m-s",
            type=float,
            metavar="V",
            help="with --velocity-count N: the velocities V/N, 2V/N, ..., V [m/s]",
        )
        sub.add_argument(
            "--velocity-count",
            type=int,
            metavar="N",
            help=f"velocities up to --max-velocity-m-s (default {DEFAULT_VELOCITY_COUNT})",
        )
        sub.add_argument(
            "--amplitude-mm",
            type=float,
            default=DEFAULT_AMPLITUDE_M * 1e3,
            metavar="A",
            help=f"sine amplitude of every test [mm] (default {DEFAULT_AMPLITUDE_M * 1e3:g})",
        )
        sub.add_argument(
            "--cycles",
            type=int,
            default=1,
            metavar="C",
            help="whole cycles per test; the force is read in the last (default 1)",
        )
        sub.add_argument(
            "--steps-per-cycle",
            type=int,
            default=DEFAULT_STEPS_PER_CYCLE,
            metavar="S",
            help=f"time steps a cycle, even (default {DEFAULT_STEPS_PER_CYCLE})",
        )
        if name == "adams":
            sub.add_argument(
                "--length-unit",
                choices=tuple(LENGTH_UNITS),
                default="mm",
                help="LENGTH of [UNITS]; velocity is LENGTH/second (default mm)",
            )
            sub.add_argument(
                "--force-unit", choices=tuple(FORCE_UNITS), default="newton", help="FORCE of [UNITS] (default newton)"
            )
            sub.add_argument(
                "--positive-velocity",
                choices=("extension", "compression"),
                default="extension",
                help="the direction the file's velocity and force are positive in: extension (rebound, as "
                "Adams/Car reads a damper's velocity; default) or compression (the thesis's sign)",
            )
        sub.add_argument("-o", "--output", metavar="FILE", help="write to FILE instead of stdout")
    return parser


def parse_velocities(args: argparse.Namespace) -> list[float]:
    """The test velocities of the command line [m/s] (checked again, with the bounds, by the solve)."""
    if args.velocities_m_s is not None:
        if args.velocity_count is not None:
            raise ExportError("--velocity-count", args.velocity_count, "goes with --max-velocity-m-s only")
        items = [item.strip() for item in args.velocities_m_s.split(",")]
        try:
            return [float(item) for item in items]
        except ValueError:
            raise ExportError(
                "--velocities-m-s", args.velocities_m_s, "must be numbers in m/s separated by commas"
            ) from None
    count = DEFAULT_VELOCITY_COUNT if args.velocity_count is None else args.velocity_count
    if count < 1:
        raise ExportError("--velocity-count", count, "must be at least 1")
    limit = ExportLimits().max_velocities
    if count > limit:  # refused before an array of that size is made
        raise ExportError("--velocity-count", count, f"must be at most {limit} (ExportLimits.max_velocities)")
    return [float(v) for v in args.max_velocity_m_s * np.arange(1, count + 1) / count]


def parse_setting(text: str, base: AdjusterSettings) -> AdjusterSettings:
    """``NAME=VALUE,...`` -> the base settings with those changed."""
    changes: dict[str, object] = {}
    for item in text.split(","):
        name, equals, value = (part.strip() for part in item.partition("="))
        if not equals or not name or not value:
            raise DamperInputError("--setting", text, "must be NAME=VALUE[,NAME=VALUE...]")
        if name.startswith("settings."):
            name = name.removeprefix("settings.")
        if name not in SETTING_NAMES:
            close = difflib.get_close_matches(name, SETTING_NAMES, n=1)
            hint = f"did you mean {close[0]!r}?" if close else f"settings are {', '.join(SETTING_NAMES)}"
            raise DamperInputError("--setting", text, f"unknown setting {name!r}; {hint}")
        changes[name] = parse_value(value)
    try:
        return AdjusterSettings(**{**base.model_dump(), **changes})
    except ValidationError as exc:
        error = exc.errors(include_url=False)[0]
        field = ".".join(str(part) for part in error["loc"])
        raise DamperInputError("--setting", text, f"{field}: {error['msg']}") from None


def damper_source(args: argparse.Namespace) -> str:
    return f"preset {args.preset}" if args.preset is not None else f"file {Path(args.damper).name}"


def run_export(args: argparse.Namespace, model_version: str) -> None:
    velocities = parse_velocities(args)
    configuration = build_configuration(args)
    damper, base, effects = apply_overrides(
        configuration.damper_data, configuration.settings, configuration.effects, configuration.overrides
    )
    settings = [parse_setting(text, base) for text in args.setting] or [base]
    characteristic = solve_characteristic(
        damper,
        settings,
        velocities,
        damper_source=damper_source(args),
        model_version=model_version,
        amplitude_m=args.amplitude_mm / 1000.0,
        cycles=args.cycles,
        steps_per_cycle=args.steps_per_cycle,
        effects=effects,
    )
    with output_stream(args.output) as stream:
        if args.format == "adams":
            write_dpr(
                characteristic,
                stream,
                length_unit=args.length_unit,
                force_unit=args.force_unit,
                positive_velocity=args.positive_velocity,
            )
        else:
            write_characteristic_csv(characteristic, stream)


def main(argv: list[str] | None, *, model_version: str) -> int:
    """Run ``damper export``; ``model_version`` is recorded in the file. Returns the exit status."""
    args = build_parser().parse_args(argv)
    try:
        run_export(args, model_version)
    except (DamperInputError, ExportError) as exc:
        return report_error(str(exc), EXIT_INVALID_INPUT)
    except ConvergenceError as exc:
        return report_error(str(exc), EXIT_NOT_CONVERGED)
    except BrokenPipeError:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_OUTPUT_CLOSED
    return 0
