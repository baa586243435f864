"""Entry point of the dyno file readers: bytes of an uploaded file to a ``DynoLog`` in SI.

    parse_dyno_file(content, filename, hints) -> DynoLog

The pipeline, one module per step:

1. ``xlsx`` (workbooks, told by the zip signature or the .xlsx name; ``xls`` for legacy .xls) or ``encoding`` + ``delimited``
   (text: encoding, separator, decimal mark) give rows of cell texts;
2. ``layout`` finds the preamble (-> metadata), the names row, a units row and the first data row;
3. ``columns`` says which column is which quantity and in which unit (file, hint, else guess);
4. ``datablock`` converts the data rows (vectorised; event and comment rows skipped and listed;
   a bad cell raises naming its line and column), ``timebase`` the time column;
5. ``timeseries`` or ``peak_velocity`` build the ``DynoLog``: SI units, position centred, the
   thesis sign convention (``sign``), temperature in kelvin.

Everything guessed is recorded in ``DynoLog.detected`` so that the user can check and correct it
(with ``ParseHints``). Keys (always present unless noted):

- ``kind``: ``time_series`` or ``peak_velocity``; ``format``: ``delimited``, ``xlsx`` or ``xls``;
- ``mapping`` (with ``ParseHints.columns``): {role -> file column}; ``calibration`` (with
  ``ParseHints.scale``/``offset``): {role -> {"scale", "offset"}};
- ``encoding`` (text): ``utf-8``, ``utf-8-sig`` (with BOM), ``latin-1`` or ``utf-16``;
- ``separator`` (text): ``comma``, ``semicolon``, ``tab``, ``pipe`` or ``whitespace``;
  ``sheet`` (workbooks): the sheet read, ``sheets``: all of them; ``decimal``: ``.`` or ``,``;
- ``header_line`` / ``units_line``: 1-based line of the names row / units row (None if absent);
- ``data_lines``: [first, last] line of the data; ``samples``: rows read; ``blank_lines``;
- ``trailing_separator``: every row ended with a separator (the empty last column is ignored);
- ``columns``: {file column name -> quantity} of the columns used (``column N`` when headerless);
  ``columns_source``: ``header`` or how the columns were inferred; ``ignored_columns``:
  {file column name -> reason} (raw volts, duplicates, unrecognised names);
- ``units``: {quantity -> {"unit", "source"}} with source ``header``, ``units row``, ``hint``,
  ``guessed`` or ``cells`` (date-time time columns); ``hint_ignored`` when the file said otherwise;
- ``skipped_rows``: [{"line", "text"}] of event and comment rows;
- ``time_format`` (time series): ``seconds``, ``milliseconds``, ``date-time``,
  ``date-time (day.month.year)``, ``time of day`` or ``sample rate``; ``time_start``: the first
  time value as in the file; ``sample_rate_hz`` when the time base came from the hint;
- ``position_offset_m`` (time series): the offset removed to centre the position [m];
- ``direction`` (time series): {"signals": {"static_force", "gas_spring", "work"} each with "value",
  "unit", "strength", "threshold", "says"; "position_increases" and "force_positive" each with
  "value" (``compression`` / ``extension``: the file's direction), "source", "evidence", "applied"}
  (see ``direction``);
- ``sign_convention``: {"value", "source" (``hint``, ``detected``, ``undetermined``), "evidence",
  "applied"} (the force part of ``direction`` for a time series); ``velocity_sign`` (when a
  velocity column exists): {"flipped", "evidence"};
- ``rebound_force`` (peak velocity): ``given negative``, ``given as magnitudes: made negative`` or
  ``signed: the sign gives the direction``; ``velocity_note`` when peak velocities were given negative;
- ``table`` (peak velocity): {"shape", "settings": [{"label", "columns", "points", "max_velocity_m_s",
  "sign_convention", "units"}]} (see ``peak_velocity`` and ``fv_tables``);
- ``warnings``: list of notes (hints that were not needed, workbook warnings ...).
"""

from __future__ import annotations

import codecs

from app.core.read_limits import DEFAULT_LIMITS, ReadLimits, too_many_rows

from . import peak_velocity, timeseries
from .columns import from_header, headerless, map_columns, select
from .delimited import TextSource, least_lines
from .encoding import decode
from .layout import Source, locate
from .model import Detected, DynoFormatError, DynoLog, ParseHints
from .xlsx import SheetSource, looks_like_xlsx


def _text_source(content: bytes, limits: ReadLimits) -> tuple[TextSource, str]:
    """Decode and split; the decoded text is dropped on return (only its lines are kept)."""
    if not content.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        count = least_lines(content)  # before decoding: a file of too many lines costs one count
        if count > limits.max_dyno_rows:
            raise too_many_rows(count, limits.max_dyno_rows, "MAX_DYNO_ROWS")
    text, encoding = decode(content)
    return TextSource.from_text(text, limits), encoding


def parse_dyno_file(
    content: bytes, filename: str, hints: ParseHints | None = None, limits: ReadLimits = DEFAULT_LIMITS
) -> DynoLog:
    """Parse an uploaded dyno file (delimited text or XLSX) into SI arrays.

    Parameters
    ----------
    content : bytes
        The file as uploaded.
    filename : str
        Its name; only the extension is used (``.xlsx``/``.xlsm`` read as a workbook).
    hints : ParseHints, optional
        Units, sign convention and sampling rate [Hz] the user states instead of letting the
        parser guess (a unit in the file itself wins over a hinted one; see ``columns.unit_of``).
    limits : ReadLimits, optional
        Rows, columns and (XLSX) decompressed bytes the file may have.

    Returns
    -------
    DynoLog
        A time series (t_s [s], x_m [m] centred on midstroke, force_n [N], v_m_s [m/s] and
        temperature_k [K] when the file has them) or a peak-velocity table (pv_velocity_m_s
        [m/s], pv_compression_force_n and pv_rebound_force_n [N], rebound negative), with the
        thesis signs, and ``detected``: every guess the parser made, for the user to check.

    Raises
    ------
    DynoFormatError
        A file that cannot be read, with the 1-based ``line`` and ``column`` of the first problem.
    ReadLimitExceeded
        A file past one of ``limits`` (:mod:`app.core.read_limits`), naming the bound it passes.

    Examples
    --------
    A peak-velocity table with semicolons and decimal commas, from the sample files:

    >>> from pathlib import Path
    >>> import app
    >>> sample = Path(app.__file__).parents[1] / "tests" / "data" / "dyno" / "peak_velocity_si.csv"
    >>> log = parse_dyno_file(sample.read_bytes(), sample.name)
    >>> log.kind, log.detected["separator"], log.detected["decimal"]
    ('peak_velocity', 'semicolon', ',')
    >>> log.pv_velocity_m_s.tolist()
    [0.025, 0.05, 0.1, 0.13, 0.2, 0.3]
    >>> log.pv_rebound_force_n.tolist()
    [-80.0, -140.2, -215.0, -250.0, -301.7, -355.0]
    """
    hints = hints or ParseHints()
    if not content or content.isspace():  # isspace stops at the first other byte; strip would copy the file
        raise DynoFormatError("empty file: expected a table of dyno samples")
    detected: Detected = {}
    source: Source
    if looks_like_xlsx(content, filename):
        sheet = SheetSource.from_bytes(content, limits, hints.sheet)
        detected.update({"format": "xls" if sheet.format == "xls" else "xlsx", "sheet": sheet.sheet})
        detected["sheets"] = list(sheet.sheets)
        warnings = list(sheet.warnings)
        source = sheet
    else:
        text, encoding = _text_source(content, limits)
        detected.update({"format": "delimited", "encoding": encoding, "separator": text.separator_name})
        warnings = []
        source = text
        if hints.sheet is not None:
            warnings.append("ParseHints.sheet ignored: the file is delimited text, not a workbook")
    detected["decimal"] = "," if source.decimal_comma else "."
    layout = locate(source)
    detected.update(
        {
            "header_line": layout.header_line,
            "units_line": layout.units_line,
            "trailing_separator": layout.trailing_separator,
            "skipped_rows": list(layout.skipped),
        }
    )
    if layout.names is not None:
        columns = from_header(layout.names, layout.units, layout.header_line, layout.units_line)
        detected["columns_source"] = "header"
    elif hints.columns:
        columns = headerless(layout.ncols, layout.data_start + 1, hints)
        detected["columns_source"] = "mapping"
    else:
        columns = headerless(layout.ncols, layout.data_start + 1)
        detected["columns_source"] = f"inferred: {layout.ncols} columns without a names row read as " + ", ".join(
            c.quantity or ""
            for c in columns  # headerless columns all have a quantity
        )
    if hints.columns:
        columns = map_columns(columns, hints, layout.header_line)
        detected["mapping"] = {c.quantity or "": c.name for c in columns if c.mapped}
        if layout.names is not None:
            detected["columns_source"] = "header and mapping"
    selection = select(columns)
    detected["kind"] = selection.kind
    detected["ignored_columns"] = dict(selection.ignored)
    detected["warnings"] = warnings
    names = {c.index: c.name for c in columns}
    builder = peak_velocity.build if selection.kind == "peak_velocity" else timeseries.build
    log = peak_velocity.name_settings(builder(source, layout, selection, hints, detected, names), filename)
    _unused_hints(hints, log.detected)
    return log


def _unused_hints(hints: ParseHints, detected: Detected) -> None:
    """A unit, scale or offset given for a role the log has no column of is noted, not silently dropped."""
    read = set(detected.get("units", {}))
    if detected.get("kind") == "peak_velocity":
        read = {"velocity", "force"}  # a table's units are recorded per column; these roles it has
    for name, given in (("units", hints.units), ("scale", hints.scale), ("offset", hints.offset)):
        for role in given or {}:
            if role not in read:
                detected["warnings"].append(f"ParseHints.{name}[{role!r}] ignored: the log has no {role} column")
