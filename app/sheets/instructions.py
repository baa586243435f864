"""The text of the Instructions sheet: every column, unit, option and result column, and a
glossary of the override paths of the example preset (from the parameter model's descriptions)."""

from __future__ import annotations

from pydantic import BaseModel

from app.physics import (
    AdjusterSettings,
    DamperParameters,
    Effects,
    load_preset,
    preset_names,
)
from app.physics.paths import EFFECTS_PATHS

from .configure import EXCLUDED_PATHS
from .layout import COMMENT, DAMPER, NOTES, SETTING_COLUMNS, SETUP, WARNINGS
from .options import OPTION_DOCS
from .units import FORCE_UNITS, VELOCITY_UNITS

EXAMPLE_PRESET = "cane-creek-double-barrel"


def _text(*parts: str) -> str:
    return " ".join(parts)


def instruction_rows() -> list[tuple[str, str | None]]:
    """(item, meaning) rows; a meaning of None marks a section title."""
    example = load_preset(EXAMPLE_PRESET)
    comp = example.valves.compression
    clicks, turns = comp.low_speed_adjuster.max_clicks, comp.high_speed_adjuster.max_turns
    ls_c, hs_c, ls_r, hs_r = SETTING_COLUMNS
    setting = {name: field.description for name, field in AdjusterSettings.model_fields.items()}
    rows: list[tuple[str, str | None]] = [
        ("Setup sheet", None),
        (
            "What it does",
            _text(
                "One row per setup (for instance one per corner) on the 'Setups' sheet names a damper, its four",
                "adjuster settings and optional parameter overrides. The result is this workbook with result columns",
                "filled in and a 'Charts' sheet: the damper force at the velocities of the 'Options' sheet, from a",
                "peak-velocity diagram (thesis section 2.3) of that damper at those settings.",
            ),
        ),
        (
            "Layout",
            _text(
                "The first row of 'Setups' that is neither blank nor a comment is the header; every later row is a",
                f"setup. Blank rows and rows whose first cell starts with '{COMMENT}' are skipped. Column order is",
                "free; headers are matched case-insensitively.",
            ),
        ),
        ("Columns", None),
        (SETUP, "Required. Name of the setup (FL, FR, RL, RR ...); unique within the sheet."),
        (DAMPER, f"Required. A preset name ({', '.join(preset_names())}) or the id of a damper saved in the service."),
        (
            ls_c,
            _text(
                f"Required. {setting[ls_c]} A whole number, counted as the damper's adjuster counts it",
                "(its low_speed_adjuster.counts_from: 'closed', 0 = full stiff, or 'open', 0 = full soft).",
                f"The {EXAMPLE_PRESET} preset counts from closed and has 0 to {clicks} clicks.",
            ),
        ),
        (
            hs_c,
            _text(
                f"Required. {setting[hs_c]} Its high_speed_adjuster.counts_from says whether 0 is the softest",
                f"preload ('soft') or the stiffest ('stiff'). The {EXAMPLE_PRESET} preset counts from soft and has",
                f"0 to {turns:g} turns; fractions of a turn are allowed.",
            ),
        ),
        (ls_r, f"Required. {setting[ls_r]} As for compression."),
        (hs_r, f"Required. {setting[hs_r]} As for compression."),
        (NOTES, "Optional free text, kept as it is."),
        (
            "<dotted parameter path>",
            _text(
                "Optional override columns, any number: the header is the dotted path of one damper parameter (for",
                "instance valves.compression.spring_stiffness_n_m), the cell its value for that row. An empty cell",
                "keeps the damper's own value. Values are SI, with the unit in the path name (_m metres, _m2 square",
                "metres, _n newtons, _n_m N/m, _pa_gauge Pa gauge, _kg kilograms ...). effects.viscous and",
                "effects.inertia (TRUE/FALSE) switch the passage effects of a twin tube; effects.friction (coulomb or",
                "smooth) picks the friction law; effects.discharge (constant or reynolds) the discharge law of",
                "the bleeds and valve orifices; effects.seat_leakage (TRUE/FALSE) a leak across each valve seat;",
                "effects.valve_dynamics (TRUE/FALSE) each valve's mass and damping as a state;",
                "effects.preload_spread (TRUE/FALSE) each valve's seat preload spread, so parts crack before others;",
                "effects.compressibility (TRUE/FALSE) the oil's bulk modulus and the tube's compliance, so the",
                "chamber pressures lag (a twin tube with effects.inertia FALSE); effects.cavitation (flag or",
                "vapour) whether a chamber below the vapour pressure opens a vapour volume;",
                "effects.temperature (TRUE/FALSE) with effects.temperature_k",
                "(kelvin) takes the oil and the gas to that temperature. The paths of the preset are",
                "listed at the end of this sheet; a path a row's damper lacks is rejected for that row.",
            ),
        ),
        ("Units", None),
        ("Parameters", "SI in the override columns (unit in each path name); clicks and turns are counts."),
        (
            "Velocities",
            _text(
                "The 'velocities' option and the knee velocities are in the sheet's velocity_unit",
                f"({', '.join(VELOCITY_UNITS)}; 1 in/s = 0.0254 m/s).",
            ),
        ),
        (
            "Forces",
            _text(
                f"Result forces are in the sheet's force_unit ({', '.join(FORCE_UNITS)}; 1 lbf = 4.4482216152605 N,",
                "1 kgf = 9.80665 N): the force without the static gas force, compression positive, rebound negative",
                "(thesis sign convention).",
            ),
        ),
        ("Energy", "Energy per cycle in J, always."),
        ("Options (sheet 'Options': name in column A, value in column B)", None),
        *((name, description) for name, (_, description) in OPTION_DOCS.items()),
        ("In a CSV file", f"Lines '{COMMENT} name=value' above the header, e.g. '{COMMENT} velocity_unit=mm/s'."),
        ("Results (written after your columns)", None),
        (
            "F_comp@<v> <unit> [<force unit>]",
            _text(
                "Force at peak compression velocity v of a sine test of amplitude amplitude_mm and frequency",
                "v / (2 pi A); one column per velocity.",
            ),
        ),
        ("F_reb@<v> <unit> [<force unit>]", "Force at peak rebound velocity v (negative)."),
        (
            "knee_v_comp / knee_v_reb [<unit>]",
            _text(
                "Piston speed at which the compression / rebound valve cracks open (quasi-static), in the velocity",
                "unit.",
            ),
        ),
        (
            "energy@<v> <unit> [J]",
            _text(
                "Energy dissipated in one cycle of the test at the middle velocity (the lower of the two middle ones",
                "for an even count).",
            ),
        ),
        (WARNINGS, "Notes of the solver (cavitation, passage flow beyond the laminar law ...), if any."),
        (
            "Resubmitting",
            _text(
                "A result workbook or CSV can be edited and submitted again: result columns are",
                "ignored when a sheet is read, and written anew.",
            ),
        ),
        (
            "Errors",
            _text(
                "A sheet that cannot be used is rejected with the row and column of the first problem: unknown or",
                "missing columns (with the closest known name), bad numbers, settings outside the damper's adjuster",
                "range, unknown dampers, values the model rejects.",
            ),
        ),
        (f"Override paths of {EXAMPLE_PRESET}", None),
    ]
    for path, description, value in parameter_glossary(example):
        rows.append((path, f"{description} Preset value: {value!r}."))
    for path in EFFECTS_PATHS:
        field = Effects.model_fields[path.split(".", 1)[1]]
        rows.append((path, f"{field.description} Default {_default_text(field.default)}."))
    return rows


def _default_text(default: object) -> str:
    """An effect's default as a sheet's cell shows it (TRUE/FALSE), None as an empty cell."""
    if default is None:
        return "empty (none)"
    return str(default).upper() if isinstance(default, bool) else str(default)


def parameter_glossary(damper: DamperParameters) -> list[tuple[str, str, object]]:
    """(dotted path, description with unit, value) of every parameter leaf of ``damper``."""
    out: list[tuple[str, str, object]] = []

    def walk(model: BaseModel, prefix: str) -> None:
        for name, field in type(model).model_fields.items():
            path = prefix + name
            if path in EXCLUDED_PATHS:
                continue
            value = getattr(model, name)
            if isinstance(value, BaseModel):
                walk(value, path + ".")
            elif isinstance(value, list):
                for index, item in enumerate(value):
                    out.append((f"{path}.{index}", f"{field.description} (item {index})", item))
            elif value is not None:
                out.append((path, field.description or "", value))

    walk(damper, "")
    return out
