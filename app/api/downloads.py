"""The Content-Disposition of a download, safe for any stored filename (RFC 6266 with RFC 5987).

A filename is stored exactly as the uploader's client sent it, so it may hold any Unicode, quotes,
semicolons or line breaks. Put into a header as it is, a non-Latin-1 name cannot be encoded (a 500
on every download of that file) and a ``"`` ends the quoted string and lets the rest of the name
add parameters of its own. So the header carries two forms: ``filename*=UTF-8''...``, the exact
name percent-encoded (every byte outside RFC 5987's attr-char set), which current clients prefer,
and ``filename="..."``, a printable-ASCII stand-in for clients that know only the old parameter.
"""

from __future__ import annotations

import re
from urllib.parse import quote

_NOT_PLAIN = re.compile(r'[^\x20-\x7e]|["\\%]')
"""Characters the quoted fallback leaves out: non-ASCII and control characters, and the quote,
backslash and percent sign (some clients decode %XX in the plain parameter too)."""
_ATTR_CHARS = "!#$&+-.^_`|~"
"""RFC 5987 attr-char punctuation, the only characters besides letters and digits left unencoded."""
FALLBACK_NAME = "download"


def ascii_fallback(filename: str) -> str:
    """The filename with every character a quoted header parameter cannot carry safely as ``_``;
    path separators become ``_`` too, so no client takes a folder from it."""
    plain = _NOT_PLAIN.sub("_", filename).replace("/", "_").strip()
    return plain or FALLBACK_NAME


def content_disposition(filename: str, disposition: str = "attachment") -> str:
    """``attachment; filename="<ASCII stand-in>"; filename*=UTF-8''<exact name, percent-encoded>``."""
    name = filename or FALLBACK_NAME
    return f"{disposition}; filename=\"{ascii_fallback(name)}\"; filename*=UTF-8''{quote(name, safe=_ATTR_CHARS)}"
