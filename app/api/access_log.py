"""One line per HTTP request (time, client, request line, status, duration), written off the
event loop.

uvicorn's own access log formats and writes each line through `logging` on the event loop, with
a flush per line: a tenth of a submit's time under load (py-spy, 50 concurrent submitters). Here
the event loop only appends a tuple; a thread turns what gathered into lines every FLUSH_S
(0.25 s) and hands them to the `damper.access` logger as one record, and the line says
how long the request took, which uvicorn's does not. `install` replaces uvicorn's access log
with this one (ACCESS_LOG=false turns both off).
"""

from __future__ import annotations

import collections
import logging
import sys
import threading
import time
from datetime import UTC, datetime

from starlette.types import ASGIApp, Message, Receive, Scope, Send

LOGGER = "damper.access"
FLUSH_S = 0.25

Entry = tuple[float, "tuple[str, int] | None", str, str, bytes, str, int, float]
"""One request: (time [s since the epoch], client (host, port), method, path, query string,
HTTP version, status, duration [s])."""


class AccessLog:
    """ASGI middleware that records each HTTP request once its response body is complete."""

    def __init__(self, app: ASGIApp, sink: AccessLogWriter) -> None:
        self.app = app
        self.sink = sink

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        start = time.perf_counter()
        status = 0

        async def recorded(message: Message) -> None:
            nonlocal status
            kind = message["type"]
            if kind == "http.response.start":
                status = message["status"]
            elif kind == "http.response.body" and not message.get("more_body", False):
                self.sink.entries.append(
                    (
                        time.time(),
                        scope.get("client"),
                        scope["method"],
                        scope["path"],
                        scope.get("query_string", b""),
                        scope.get("http_version", "1.1"),
                        status,
                        time.perf_counter() - start,
                    )
                )
            await send(message)

        await self.app(scope, receive, recorded)


class AccessLogWriter:
    """Writes the gathered entries every `flush_s` from a thread of its own, and once more when
    stopped (an app's lifespan may run more than once: tests start and stop it)."""

    def __init__(self, flush_s: float = FLUSH_S) -> None:
        self.entries: collections.deque[Entry] = collections.deque()  # appends from the loop, pops here: thread-safe
        self.flush_s = flush_s
        self.log = logging.getLogger(LOGGER)
        self._stopping = threading.Event()
        self._thread: threading.Thread | None = None

    def start(self) -> None:
        self._stopping = threading.Event()
        self._thread = threading.Thread(target=self._run, args=(self._stopping,), name="damper-access-log", daemon=True)
        self._thread.start()

    def stop(self, timeout_s: float = 5.0) -> None:
        self._stopping.set()
        if self._thread is not None:
            self._thread.join(timeout_s)
            self._thread = None

    def _run(self, stopping: threading.Event) -> None:
        while not stopping.wait(self.flush_s):
            self.flush()
        self.flush()

    def flush(self) -> None:
        lines = []
        while self.entries:
            lines.append(_line(*self.entries.popleft()))
        if lines:
            self.log.info("\n".join(lines))


def _line(
    at_s: float,
    client: tuple[str, int] | None,
    method: str,
    path: str,
    query: bytes,
    http_version: str,
    status: int,
    duration_s: float,
) -> str:
    when = datetime.fromtimestamp(at_s, UTC).strftime("%Y-%m-%dT%H:%M:%S.%f")[:-3] + "Z"
    who = f"{client[0]}:{client[1]}" if client else "-"
    target = f"{path}?{query.decode('latin-1')}" if query else path
    return f'{when} {who} "{method} {target} HTTP/{http_version}" {status} {1e3 * duration_s:.1f} ms'


def install() -> None:
    """Silence uvicorn's per-line access log and give `damper.access` a handler of its own that
    prints each line as it is (the lines carry their own time)."""
    uvicorn_access = logging.getLogger("uvicorn.access")
    uvicorn_access.handlers.clear()
    uvicorn_access.propagate = False
    ours = logging.getLogger(LOGGER)
    if not ours.handlers:
        handler = logging.StreamHandler(sys.stderr)
        handler.setFormatter(logging.Formatter("%(message)s"))
        ours.addHandler(handler)
        ours.setLevel(logging.INFO)
        ours.propagate = False
