"""The vocabulary of a setup sheet: worksheet names, the fixed columns and the result columns.

A setups table has one header row, then one row per setup:

==========================  ========  ==========================================================
column                      required  meaning
==========================  ========  ==========================================================
setup                       yes       name of the setup (FL, FR, RL, RR ...), unique in the sheet
damper                      yes       preset name or saved damper id
ls_compression_clicks       yes       low-speed compression [clicks, as the adjuster counts]
hs_compression_turns        yes       high-speed compression [turns, as the adjuster counts]
ls_rebound_clicks           yes       low-speed rebound [clicks]
hs_rebound_turns            yes       high-speed rebound [turns]
notes                       no        free text, kept as it is
<dotted path>               no        override of one damper parameter (SI, unit in the name) or
                                      of an effect (``effects.inertia``); an empty cell keeps
                                      the damper's value
==========================  ========  ==========================================================

Result columns (see :func:`result_headers`) are written after them; a sheet read back ignores
them, so a result can be edited and submitted again.
"""

from __future__ import annotations

from app.physics import AdjusterSettings

SETUPS_SHEET = "Setups"
OPTIONS_SHEET = "Options"
INSTRUCTIONS_SHEET = "Instructions"
CHARTS_SHEET = "Charts"
AUXILIARY_SHEETS = (OPTIONS_SHEET, INSTRUCTIONS_SHEET, CHARTS_SHEET)

SETUP = "setup"
DAMPER = "damper"
NOTES = "notes"
SETTING_COLUMNS: tuple[str, ...] = tuple(AdjusterSettings.model_fields)
"""ls_compression_clicks, hs_compression_turns, ls_rebound_clicks, hs_rebound_turns."""
REQUIRED_COLUMNS: tuple[str, ...] = (SETUP, DAMPER, *SETTING_COLUMNS)
FIXED_COLUMNS: tuple[str, ...] = (*REQUIRED_COLUMNS, NOTES)

CLICK_COLUMNS = tuple(name for name in SETTING_COLUMNS if name.endswith("_clicks"))

COMMENT = "#"
"""A row whose first cell starts with this is a comment; above the header, ``# key=value`` is an option."""

WARNINGS = "warnings"
_RESULT_PREFIXES = ("f_comp@", "f_reb@", "knee_v_", "energy@")


def force_header(direction: str, velocity: float, velocity_unit: str, force_unit: str) -> str:
    """``F_comp@0.05 m/s [N]`` / ``F_reb@0.05 m/s [N]``."""
    short = {"compression": "comp", "rebound": "reb"}[direction]
    return f"F_{short}@{velocity:g} {velocity_unit} [{force_unit}]"


def knee_header(direction: str, velocity_unit: str) -> str:
    """``knee_v_comp [m/s]`` / ``knee_v_reb [m/s]``."""
    short = {"compression": "comp", "rebound": "reb"}[direction]
    return f"knee_v_{short} [{velocity_unit}]"


def energy_header(velocity: float, velocity_unit: str) -> str:
    """``energy@0.1 m/s [J]``."""
    return f"energy@{velocity:g} {velocity_unit} [J]"


def is_result_header(key: str) -> bool:
    """Whether a (lower-cased) header is one this package writes as a result."""
    return key.startswith(_RESULT_PREFIXES) or key == WARNINGS
