"""Downloads of stored files keep any filename safe in Content-Disposition (RFC 6266 / RFC 5987)."""

from __future__ import annotations

import re
from urllib.parse import unquote

import pytest

from app.api.downloads import ascii_fallback, content_disposition
from app.physics import AdjusterSettings, preset_data

from .test_dyno_api import PRESET, slider_crank_log

TOKEN = r"[!#$%&'*+\-.^_`|~0-9A-Za-z]+"
PARAM = re.compile(rf';\s*({TOKEN})=("(?:[^"\\]|\\.)*"|{TOKEN})')
HEADER = re.compile(rf"attachment(?:{PARAM.pattern})*")


def params(header: str) -> list[tuple[str, str]]:
    """The parameters of a Content-Disposition as RFC 6266's grammar reads them; the whole header
    must be that grammar (a quote that ended the string early would leave text outside it)."""
    assert HEADER.fullmatch(header), header
    return PARAM.findall(header)


def filename_of(header: str) -> str:
    """What a current client saves the download as: ``filename*`` (RFC 5987) over ``filename``."""
    values = dict(params(header))
    charset, _, encoded = values["filename*"].partition("''")
    assert charset == "UTF-8"
    return unquote(encoded, encoding="utf-8", errors="strict")


NAMES = [
    "run 1.csv",
    "Dämpfer Prüfstand 減衰 №7.csv",
    'a"; size=1; x="y.csv',
    "line\r\nSet-Cookie: x=1.csv",
    "100% rebound; 'clicks'.csv",
    "../../etc/passwd",
    "",
]


@pytest.mark.parametrize("name", NAMES)
def test_the_exact_name_comes_back_and_no_parameter_is_injected(name):
    """Guards against a `"` in a filename ending the quoted string and adding parameters of its own,
    and against a header that cannot be encoded (a non-Latin-1 name made every download a 500)."""
    header = content_disposition(name)
    header.encode("ascii")  # the whole header is ASCII, whatever the name
    assert "\r" not in header and "\n" not in header
    assert [k for k, _ in params(header)] == ["filename", "filename*"]
    assert filename_of(header) == (name or "download")
    assert dict(params(header))["filename"] == f'"{ascii_fallback(name or "download")}"'


def test_the_fallback_is_printable_ascii_without_quotes_or_folders():
    fallback = ascii_fallback('Dämpfer "7"\\..\\/x%41.csv')
    assert fallback == "D_mpfer _7__..__x_41.csv"
    assert ascii_fallback("減衰") == "__"
    assert ascii_fallback("   ") == "download"


def _multipart(filename_param: bytes, content: bytes) -> tuple[bytes, str]:
    """A multipart body written by hand, so the filename reaches the server exactly as some
    clients send it (httpx would percent-encode the quote)."""
    boundary = "damper-test-boundary"
    body = (
        b"--"
        + boundary.encode()
        + b'\r\nContent-Disposition: form-data; name="file"; filename="'
        + filename_param
        + b'"\r\nContent-Type: text/csv\r\n\r\n'
        + content
        + b"\r\n--"
        + boundary.encode()
        + b"--\r\n"
    )
    return body, f"multipart/form-data; boundary={boundary}"


@pytest.mark.parametrize(
    "sent,stored",
    [
        ("Dämpfer 減衰.csv".encode(), "Dämpfer 減衰.csv"),
        (b'a\\"; size=1; x=\\"y.csv', 'a"; size=1; x="y.csv'),
    ],
)
def test_a_stored_file_downloads_under_its_own_name(stack, sent, stored):
    """Guards against the permanent 500 of a non-Latin-1 filename's content download and against a
    quote in the filename injecting parameters into Content-Disposition."""
    content = slider_crank_log(preset_data(PRESET), AdjusterSettings(), 0.8, cycles=5, seed=len(sent))
    body, content_type = _multipart(sent, content)
    with stack.client("downloads") as client:
        created = client.post("/v1/dyno-files", content=body, headers={"Content-Type": content_type})
        assert created.status_code == 201, created.text
        file_id = created.json()["id"]
        assert created.json()["filename"] == stored
        try:
            download = client.get(f"/v1/dyno-files/{file_id}/content")
            assert download.status_code == 200
            assert download.content == content
            header = download.headers["content-disposition"]
            assert [k for k, _ in params(header)] == ["filename", "filename*"]
            assert filename_of(header) == stored
        finally:
            client.delete(f"/v1/dyno-files/{file_id}")
