"""Hostile upload files of issue 10, built here (no binary fixtures): each one is small on the wire
and would cost the reader gigabytes or minutes if it were read as it asks to be.

Used by tests/service/test_upload_bounds.py, tests/dyno/test_parse_bounds.py,
tests/sheets/test_sheet_bounds.py and bench/uploads.py.
"""

from __future__ import annotations

import io
import zipfile
from xml.sax.saxutils import escape

CONTENT_TYPES = """<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">
<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>
<Default Extension="xml" ContentType="application/xml"/>
<Override PartName="/xl/workbook.xml" ContentType="application/vnd.openxmlformats-officedocument.spreadsheetml.sheet.main+xml"/>
<Override PartName="/xl/worksheets/sheet1.xml" ContentType="application/vnd.openxmlformats-officedocument.spreadsheetml.worksheet+xml"/>
{shared_override}</Types>"""
SHARED_OVERRIDE = (
    '<Override PartName="/xl/sharedStrings.xml" '
    'ContentType="application/vnd.openxmlformats-officedocument.spreadsheetml.sharedStrings+xml"/>\n'
)
RELS = """<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">
<Relationship Id="rId1" Type="http://schemas.openxmlformats.org/officeDocument/2006/relationships/officeDocument" Target="xl/workbook.xml"/>
</Relationships>"""
WORKBOOK = """<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<workbook xmlns="http://schemas.openxmlformats.org/spreadsheetml/2006/main"
 xmlns:r="http://schemas.openxmlformats.org/officeDocument/2006/relationships">
<sheets><sheet name="{title}" sheetId="1" r:id="rId1"/></sheets></workbook>"""
WORKBOOK_RELS = """<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">
<Relationship Id="rId1" Type="http://schemas.openxmlformats.org/officeDocument/2006/relationships/worksheet" Target="worksheets/sheet1.xml"/>
{shared_rel}</Relationships>"""
SHARED_REL = (
    '<Relationship Id="rId2" Type="http://schemas.openxmlformats.org/officeDocument/2006/relationships/'
    'sharedStrings" Target="sharedStrings.xml"/>\n'
)
SHEET_HEAD = (
    '<?xml version="1.0" encoding="UTF-8" standalone="yes"?>\n'
    '<worksheet xmlns="http://schemas.openxmlformats.org/spreadsheetml/2006/main">'
    '<dimension ref="{dimension}"/><sheetData>'
)
SHEET_TAIL = "</sheetData></worksheet>"


def column_letters(index: int) -> str:
    """1 -> A, 16384 -> XFD."""
    letters = ""
    while index:
        index, rest = divmod(index - 1, 26)
        letters = chr(65 + rest) + letters
    return letters


def _cell(ref: str, value: object) -> str:
    if isinstance(value, (int, float)):
        return f'<c r="{ref}"><v>{value!r}</v></c>'
    return f'<c r="{ref}" t="inlineStr"><is><t>{escape(str(value))}</t></is></c>'


def sheet_rows_xml(rows: dict[int, dict[int, object]]) -> str:
    """<row> elements of {row number: {column number: value}}."""
    out = []
    for r in sorted(rows):
        cells = "".join(_cell(f"{column_letters(c)}{r}", v) for c, v in sorted(rows[r].items()))
        out.append(f'<row r="{r}">{cells}</row>')
    return "".join(out)


def _archive(sheet_xml_parts, title: str, shared_strings: bytes | None = None, *, stream=None) -> bytes:
    """An XLSX of one sheet; ``sheet_xml_parts`` are written one by one (a member of gigabytes is
    deflated as it is written, never held)."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as z:
        extra = shared_strings is not None
        z.writestr("[Content_Types].xml", CONTENT_TYPES.format(shared_override=SHARED_OVERRIDE if extra else ""))
        z.writestr("_rels/.rels", RELS)
        z.writestr("xl/workbook.xml", WORKBOOK.format(title=title))
        z.writestr("xl/_rels/workbook.xml.rels", WORKBOOK_RELS.format(shared_rel=SHARED_REL if extra else ""))
        if extra:
            z.writestr("xl/sharedStrings.xml", shared_strings)
        with z.open("xl/worksheets/sheet1.xml", "w", force_zip64=True) as member:
            for part in sheet_xml_parts:
                member.write(part if isinstance(part, bytes) else part.encode())
    return buffer.getvalue()


def dyno_rows(count: int = 200) -> dict[int, dict[int, object]]:
    """A header and ``count`` samples of a 2 Hz sine (time [s], position [mm], force [N])."""
    import math

    rows: dict[int, dict[int, object]] = {1: {1: "Time [s]", 2: "Position [mm]", 3: "Force [N]"}}
    for i in range(count):
        t = i / 100
        x = 13 * math.sin(2 * math.pi * 2 * t)
        rows[i + 2] = {1: round(t, 4), 2: round(x, 4), 3: round(40 * x, 3)}
    return rows


def setup_rows() -> dict[int, dict[int, object]]:
    """A setups header and one setup of the Cane Creek preset."""
    header = [
        "setup",
        "damper",
        "ls_compression_clicks",
        "hs_compression_turns",
        "ls_rebound_clicks",
        "hs_rebound_turns",
    ]
    return {
        1: dict(enumerate(header, start=1)),
        2: dict(enumerate(["FL", "cane-creek-double-barrel", 12, 2, 12, 2], start=1)),
    }


def declared_dimension_xlsx() -> bytes:
    """~6 KB: a small, real table whose sheet declares ``A1:XFD1048576`` (17 billion cells to pad to)."""
    body = sheet_rows_xml(dyno_rows())
    return _archive([SHEET_HEAD.format(dimension="A1:XFD1048576"), body, SHEET_TAIL], "Setups")


def far_cell_sheet_xlsx() -> bytes:
    """~12 KB setup sheet: a real setups table plus one cell at ``XFD20000``."""
    rows = setup_rows()
    rows.update({r: {1: f"# note {r}", 2: "x" * 20} for r in range(10, 400)})  # bulk, as a real sheet has
    rows[20000] = {16384: "far"}
    return _archive([SHEET_HEAD.format(dimension="A1:XFD20000"), sheet_rows_xml(rows), SHEET_TAIL], "Setups")


def inline_string_bomb_xlsx(string_bytes: int = 2 << 30, chunk_bytes: int = 1 << 20) -> bytes:
    """~2 MB zip bomb: the sheet holds one inline string of ``string_bytes`` (2 GiB) characters."""
    head = SHEET_HEAD.format(dimension="A1:B2") + sheet_rows_xml(setup_rows())[: -len("</row>")]
    chunk = b"a" * chunk_bytes

    def parts():
        yield head + '<c r="G2" t="inlineStr"><is><t>'
        for _ in range(string_bytes // chunk_bytes):
            yield chunk
        yield "</t></is></c></row>" + SHEET_TAIL

    return _archive(parts(), "Setups")


def shared_string_bomb_xlsx(string_bytes: int) -> bytes:
    """The same bomb in the shared-strings table (which openpyxl reads whole when it opens a book)."""
    shared = (
        b'<?xml version="1.0" encoding="UTF-8" standalone="yes"?>\n'
        b'<sst xmlns="http://schemas.openxmlformats.org/spreadsheetml/2006/main" count="1" uniqueCount="1">'
        b"<si><t>" + b"a" * string_bytes + b"</t></si></sst>"
    )
    body = sheet_rows_xml(setup_rows()).replace("</row>", '<c r="G2" t="s"><v>0</v></c></row>', 1)
    return _archive([SHEET_HEAD.format(dimension="A1:G2"), body, SHEET_TAIL], "Setups", shared)


def wide_csv(columns: int, rows: int = 2) -> bytes:
    """A CSV whose rows have ``columns`` cells (1,000,000 for the dyno attack, 18,279 for sheets)."""
    header = ",".join(["setup", "damper"] + [f"c{i}" for i in range(columns - 2)])
    line = ",".join("1" for _ in range(columns))
    return "\n".join([header, *([line] * (rows - 1))]).encode() + b"\n"


def long_dyno_csv(target_bytes: int, tag: str = "") -> bytes:
    """A dyno log of about ``target_bytes`` (94 MB: ~3.1 million rows) in the rig's CSV format;
    ``tag`` goes into a preamble line so that copies differ (no 409 for a duplicate)."""
    import numpy as np

    block_rows = 100_000
    t = np.arange(block_rows) / 1000.0
    x = 13.0 * np.sin(2 * np.pi * 1.6 * t) + 120.0
    out = io.StringIO()
    np.savetxt(out, np.column_stack([t, x, 40.0 * (x - 120.0)]), delimiter=",", fmt=["%.4f", "%.4f", "%.3f"])
    block = out.getvalue().encode()
    head = f"# rig export {tag}\nTime [s],Position [mm],Force [N]\n".encode()
    return head + block * max(1, (target_bytes - len(head)) // len(block))


MULTIPART_BOUNDARY = "damper-attack-boundary"


def streamed_multipart(total_bytes: int, filename: str = "huge.csv", chunk_bytes: int = 1 << 20):
    """A multipart body of about ``total_bytes`` (200 MB for the oversize upload) as an iterator of
    chunks, so neither the sender nor a test holds it: the body of one ``file`` field, a dyno CSV
    whose rows repeat. Sent without a Content-Length (chunked) the server can only count it."""
    head = (
        f'--{MULTIPART_BOUNDARY}\r\nContent-Disposition: form-data; name="file"; filename="{filename}"\r\n'
        "Content-Type: text/csv\r\n\r\nTime [s],Position [mm],Force [N]\r\n"
    ).encode()
    row = b"0.0010,120.0000,40.000\r\n"
    chunk = row * (chunk_bytes // len(row))
    yield head
    sent = len(head)
    while sent < total_bytes:
        yield chunk
        sent += len(chunk)
    yield f"\r\n--{MULTIPART_BOUNDARY}--\r\n".encode()


def multipart_headers() -> dict[str, str]:
    return {"Content-Type": f"multipart/form-data; boundary={MULTIPART_BOUNDARY}"}
