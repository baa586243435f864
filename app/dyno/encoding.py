"""Bytes of a text export to text: UTF-16 when it starts with its byte-order mark, else UTF-8 (with or
without BOM), else Latin-1 (which never fails; Windows exports with a degree sign are typical)."""

from __future__ import annotations

import codecs

from .model import DynoFormatError


def decode(content: bytes) -> tuple[str, str]:
    """(text, encoding name as recorded in ``detected["encoding"]``)."""
    if content.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        try:
            return content.decode("utf-16"), "utf-16"
        except UnicodeDecodeError as exc:
            raise DynoFormatError(
                f"the file starts with a UTF-16 byte-order mark but is not UTF-16: {exc.reason}"
            ) from None
    if b"\x00" in content[:4096]:
        raise DynoFormatError("binary file: expected a delimited text export (CSV, TSV, TXT) or an XLSX workbook")
    if content.startswith(codecs.BOM_UTF8):
        try:
            return content[len(codecs.BOM_UTF8) :].decode("utf-8"), "utf-8-sig"
        except UnicodeDecodeError:
            return content[len(codecs.BOM_UTF8) :].decode("latin-1"), "latin-1"
    try:
        return content.decode("utf-8"), "utf-8"
    except UnicodeDecodeError:
        return content.decode("latin-1"), "latin-1"
